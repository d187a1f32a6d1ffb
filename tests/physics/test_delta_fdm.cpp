// The Delta's forward dynamic model and second-order kinematics against the
// oracle (delta_model.hpp), which shares no code with the generator:
//  * fdm(s, sd, Gamma_ref) returns the platform acceleration a that the
//    oracle's inverse kinematics used to build the state, Gamma_ref from the
//    oracle's own reference idm;
//  * accelerations(s, sd, a) returns the oracle's element accelerations;
//  * random torques survive Gamma -> fdm -> accelerations -> idm;
//  * a free fall with friction off conserves T + V (energies from the
//    bodies), integrated two ways: in task space through the oracle's
//    inverse kinematics, and as a simulator does, on (s, sd) with
//    accelerations(fdm(...)); with viscous friction and torques on, the
//    energy change equals the work of the torques minus the dissipated energy.
// The checks shared by every robot are in fdm_checks.hpp.
#include "fdm_checks.hpp"
#include "delta_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::delta;
namespace kk = kedyn::delta;
using fdm_checks::rk4;

static_assert(kk::n_xdd == 3, "translating platform: xdd = a");

namespace {

KEDYN_FDM_KERNEL(Kernel, delta);

bool draw(std::mt19937& rng, const DeltaParams& p, DeltaState& st) { return random_state(rng, p, st); }

// The oracle's energy state from a kernel state (s, sd): arm angles from the
// arm directions x_p = cos q u + sin q w, rates q_dot = z . (x_p x x_p_dot),
// platform p, v.
DeltaState oracle_state(const double* s, const double* sd) {
  DeltaState st;
  for (int k = 0; k < n_state; ++k) st.s[k] = s[k];
  for (int k = 0; k < n_rate; ++k) st.sd[k] = sd[k];
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 xp = load3(s, 6 * i), xpd = load3(sd, 6 * i);
    st.q[i] = std::atan2(xp.dot(down_dir(i)), xp.dot(radial(i)));
    st.qd[i] = axis(i).dot(xp.cross(xpd));
  }
  st.p = load3(s, 18);
  st.v = load3(sd, 18);
  return st;
}

double energy(const DeltaState& st, const DeltaParams& p) {
  const Energies e = energies(st, p);
  return e.T + e.V;
}

}  // namespace

TEST_CASE("delta fdm: the platform acceleration of consistent states, from the reference's torques",
          "[physics][delta][fdm]") {
  std::mt19937 rng(711);
  const DeltaParams cases[] = {DeltaParams{}, DeltaParams{}.without_friction().without_rotor(),
                               perturbed_params(rng), perturbed_params(rng)};
  double worst_xdd = 0;
  const fdm_checks::OracleFit fit = fdm_checks::fdm_against_oracle<Kernel, DeltaState>(
      rng, cases, 300, draw, [&](const DeltaState& st, const double* xdd) {
        worst_xdd = std::max(worst_xdd, (Vec3(xdd[0], xdd[1], xdd[2]) - st.a).norm() / (1.0 + st.a.norm()));
      });
  std::printf("delta fdm (%d states): |xdd - a| %.2e, |sdd - oracle| %.2e, reference idm round trip %.2e\n",
              fit.states, worst_xdd, fit.worst_sdd, fit.worst_round_trip);
  CHECK(worst_xdd < 1e-12);
  CHECK(fit.worst_sdd < 1e-12);
  CHECK(fit.worst_round_trip < 1e-12);
}

TEST_CASE("delta fdm: random torques survive the round trip through the kernel's idm", "[physics][delta][fdm]") {
  std::mt19937 rng(712);
  const double scale = 5.0;  // N m
  const double worst = fdm_checks::kernel_round_trip<Kernel, DeltaState>(
      rng, DeltaParams{}, 300, scale, draw, [&](double* gamma) {
        for (int k = 0; k < n_actuators; ++k) gamma[k] = uniform(rng, -scale, scale);
      });
  std::printf("delta fdm: Gamma -> xdd -> sdd -> Gamma %.2e\n", worst);
  CHECK(worst < 1e-13);
}

namespace {

constexpr double dt = 2e-4;
constexpr int steps = 500;  // 0.1 s: the platform falls a few cm from home, legs stay regular

// Home, with a small initial velocity (velocity-dependent terms at work from the start).
const Vec3 p0(home_p[0], home_p[1], home_p[2]);
const Vec3 v0(0.05, -0.04, 0.03);

}  // namespace

TEST_CASE("delta fdm: free fall in task space conserves energy (friction off)", "[physics][delta][fdm][energy]") {
  const DeltaParams p = DeltaParams{}.without_friction();
  const kk::Params kp = kernel_params(p);
  const double zero[n_actuators] = {0.0, 0.0, 0.0};
  bool ok = true;
  // y = (p, v); the oracle's inverse kinematics gives the kernel its state.
  auto f = [&](const std::array<double, 6>& y, std::array<double, 6>& dy) {
    DeltaState st;
    ok = ok && inverse_kinematics(Vec3(y[0], y[1], y[2]), Vec3(y[3], y[4], y[5]), Vec3::Zero(), p, st);
    double xdd[kk::n_xdd] = {0, 0, 0};
    ok = ok && kk::fdm(st.s.data(), st.sd.data(), zero, kp, xdd) == kk::Status::ok;
    dy = {y[3], y[4], y[5], xdd[0], xdd[1], xdd[2]};
  };
  std::array<double, 6> y = {p0.x(), p0.y(), p0.z(), v0.x(), v0.y(), v0.z()};
  DeltaState st;
  REQUIRE(inverse_kinematics(p0, v0, Vec3::Zero(), p, st));
  const double e0 = energy(st, p);
  double worst = 0, t_max = 0, min_cond = 1;
  for (int n = 0; n < steps && ok; ++n) {
    rk4(y, dt, f);
    REQUIRE(inverse_kinematics(Vec3(y[0], y[1], y[2]), Vec3(y[3], y[4], y[5]), Vec3::Zero(), p, st));
    const Energies e = energies(st, p);
    t_max = std::max(t_max, e.T);
    worst = std::max(worst, std::abs(e.T + e.V - e0));
    min_cond = std::min({min_cond, st.leg_cond[0], st.leg_cond[1], st.leg_cond[2], st.platform_cond});
  }
  REQUIRE(ok);
  std::printf("delta free fall (task space): max |T+V - E0| %.2e J, max T %.3e J, p moved to (%.4f, %.4f, %.4f), "
              "min cond %.3f\n",
              worst, t_max, y[0], y[1], y[2], min_cond);
  CHECK(t_max > 1e-2);  // it did fall
  CHECK(min_cond > 0.1);
  CHECK(y[2] < p0.z() - 0.01);  // it fell by more than 1 cm
  CHECK(worst < 1e-11 * t_max);
}

TEST_CASE("delta fdm: a simulator integrating (s, sd) with accelerations(fdm) keeps energy and closures",
          "[physics][delta][fdm][energy]") {
  // y = (s, sd, W), as a simulator linking the kernel holds (s, sd); W, the
  // work of the torques minus the dissipated energy, integrated alongside.
  auto run = [](const DeltaParams& p, const double* gamma) {
    DeltaState st;
    REQUIRE(inverse_kinematics(p0, v0, Vec3::Zero(), p, st));
    return fdm_checks::simulate<Kernel>(
        p, gamma, st.s.data(), st.sd.data(), steps, dt, fdm_checks::same_layout_rates<Kernel>,
        [&](const double* s, const double* sd) {
          const DeltaState o = oracle_state(s, sd);
          return input_power(gamma, o) - dissipated_power(o, p);
        },
        [&](const double* s, const double* sd) {
          const Energies e = energies(oracle_state(s, sd), p);
          return fdm_checks::TV{e.T, e.V};
        });
  };
  const double zero[n_actuators] = {0.0, 0.0, 0.0};
  auto r = run(DeltaParams{}.without_friction(), zero);
  Vec3 pe = load3(r.s.data(), 18);
  std::printf("delta free fall (s, sd): max |T+V - E0| %.2e J, max T %.3e J, max residual %.2e, p -> (%.4f, %.4f, "
              "%.4f)\n",
              r.worst_energy, r.t_max, r.worst_residual, pe.x(), pe.y(), pe.z());
  CHECK(r.t_max > 1e-2);
  CHECK(r.worst_energy < 1e-11 * r.t_max);
  CHECK(r.worst_residual < 1e-10);
  CHECK(pe.z() < p0.z() - 0.01);  // it fell

  // Viscous friction (actuators and spherical joints, Coulomb off) and
  // constant torques: energy change = work - dissipation.
  DeltaParams viscous = DeltaParams{}.without_friction();
  viscous.fv = DeltaParams{}.fv;
  viscous.fs = DeltaParams{}.fs;
  const double torques[n_actuators] = {0.8, -0.5, 0.3};
  r = run(viscous, torques);
  pe = load3(r.s.data(), 18);
  std::printf("delta driven, viscous: max |T+V - E0 - W| %.2e J, max T %.3e J, max residual %.2e, p -> (%.4f, "
              "%.4f, %.4f)\n",
              r.worst_energy, r.t_max, r.worst_residual, pe.x(), pe.y(), pe.z());
  CHECK(r.t_max > 1e-2);
  CHECK(r.worst_energy < 1e-11 * r.t_max);
  CHECK(r.worst_residual < 1e-10);
}
