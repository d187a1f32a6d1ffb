// The five-bar's forward dynamic model and second-order kinematics against
// the oracle, which shares no code with the generator:
//  * fdm(s, sd, Gamma_ref) returns the platform acceleration E_ddot that the
//    oracle's inverse kinematics used to build the state, Gamma_ref from the
//    oracle's own reference idm;
//  * accelerations(s, sd, E_ddot) returns the oracle's element accelerations;
//  * a free fall with friction off conserves T + V (energies from the
//    bodies), integrated two ways: in task space through the oracle's
//    inverse kinematics, and as a simulator does, on (s, sd) with
//    accelerations(fdm(...)); with friction and torques on, the energy
//    change equals the work of the torques minus the dissipated energy.
// The checks shared by every robot are in fdm_checks.hpp.
#include "fdm_checks.hpp"
#include "kernel_access.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::five_bar;
namespace kk = kedyn::five_bar;
using fdm_checks::rk4;

namespace {

KEDYN_FDM_KERNEL(Kernel, five_bar);

bool draw(std::mt19937& rng, const FiveBarParams& p, FiveBarState& st) { return random_state(rng, p, st); }

// The oracle's energy state from a kernel state (s, sd): angles and rates of
// the four links, E and its velocity from leg 1.
FiveBarState oracle_state(const double* s, const double* sd, const FiveBarParams& p) {
  FiveBarState st;
  for (int k = 0; k < n_state; ++k) st.s[k] = s[k], st.sd[k] = sd[k];
  const Vec2 P(base_x[0], base_y[0]);
  Vec2 E = P, Ed = Vec2::Zero();
  for (int i = 0; i < 2; ++i) {
    const int op = 6 * i, oa = 6 * i + 3;
    st.q[i] = std::atan2(s[op + 1], s[op]);
    st.phi[i] = std::atan2(s[oa + 1], s[oa]);
    st.qd[i] = s[op] * sd[op + 1] - s[op + 1] * sd[op];
    st.phid[i] = s[oa] * sd[oa + 1] - s[oa + 1] * sd[oa];
  }
  E += p.lp * Vec2(s[0], s[1]) + p.la * Vec2(s[3], s[4]);
  Ed += p.lp * Vec2(sd[0], sd[1]) + p.la * Vec2(sd[3], sd[4]);
  st.E = E;
  st.Ed = Ed;
  return st;
}

double energy(const FiveBarState& st, const FiveBarParams& p) { return kinetic_energy(st, p) + potential_energy(st, p); }

}  // namespace

TEST_CASE("fdm: the platform acceleration of consistent states, from the reference's torques", "[physics][five_bar][fdm]") {
  std::mt19937 rng(611);
  const FiveBarParams cases[] = {FiveBarParams{}, FiveBarParams{}.without_friction().without_rotor(),
                                 perturbed_params(rng), perturbed_params(rng)};
  double worst_xdd = 0;
  const fdm_checks::OracleFit fit = fdm_checks::fdm_against_oracle<Kernel, FiveBarState>(
      rng, cases, 300, draw, [&](const FiveBarState& st, const double* xdd) {
        const double scale = 1.0 + st.Edd.norm();
        worst_xdd = std::max(worst_xdd, std::hypot(xdd[0] - st.Edd.x(), xdd[1] - st.Edd.y()) / scale);
        CHECK(xdd[2] == 0.0);
      });
  std::printf("five_bar fdm: |xdd - E_ddot| %.2e, |sdd - oracle| %.2e, reference idm round trip %.2e\n", worst_xdd,
              fit.worst_sdd, fit.worst_round_trip);
  CHECK(worst_xdd < 1e-11);
  CHECK(fit.worst_sdd < 1e-11);
  CHECK(fit.worst_round_trip < 1e-11);
}

TEST_CASE("fdm: random torques survive the round trip through the kernel's idm", "[physics][five_bar][fdm]") {
  std::mt19937 rng(612);
  std::uniform_real_distribution<double> torque(-2.0, 2.0);
  const double worst = fdm_checks::kernel_round_trip<Kernel, FiveBarState>(
      rng, FiveBarParams{}, 300, 2.0, draw, [&](double* gamma) {
        gamma[0] = torque(rng);
        gamma[1] = torque(rng);
      });
  std::printf("five_bar fdm: Gamma -> xdd -> sdd -> Gamma %.2e\n", worst);
  CHECK(worst < 1e-12);
}

namespace {

constexpr double dt = 2e-4;
constexpr int steps = 500;  // 0.1 s: E falls a few cm, legs stay regular

}  // namespace

TEST_CASE("fdm: free fall in task space conserves energy (friction off)", "[physics][five_bar][fdm][energy]") {
  const FiveBarParams p = FiveBarParams{}.without_friction();
  const kk::Params kp = kernel_params(p);
  const double zero[2] = {0.0, 0.0};
  bool ok = true;
  // y = (E, E_dot); the oracle's inverse kinematics gives the kernel its state.
  auto f = [&](const std::array<double, 4>& y, std::array<double, 4>& dy) {
    FiveBarState st;
    ok = ok && inverse_kinematics(Vec2(y[0], y[1]), Vec2(y[2], y[3]), Vec2::Zero(), p, st);
    double xdd[3] = {0, 0, 0};
    ok = ok && kk::fdm(st.s.data(), st.sd.data(), zero, kp, xdd) == kk::Status::ok;
    dy = {y[2], y[3], xdd[0], xdd[1]};
  };
  std::array<double, 4> y = {0.02, 0.25, 0.0, 0.0};
  FiveBarState st;
  REQUIRE(inverse_kinematics(Vec2(y[0], y[1]), Vec2::Zero(), Vec2::Zero(), p, st));
  const double e0 = energy(st, p);
  double worst = 0, t_max = 0;
  for (int n = 0; n < steps && ok; ++n) {
    rk4(y, dt, f);
    REQUIRE(inverse_kinematics(Vec2(y[0], y[1]), Vec2(y[2], y[3]), Vec2::Zero(), p, st));
    const double T = kinetic_energy(st, p);
    t_max = std::max(t_max, T);
    worst = std::max(worst, std::abs(energy(st, p) - e0));
  }
  REQUIRE(ok);
  std::printf("five_bar free fall (task space): max |T+V - E0| %.2e J, max T %.3e J, E moved to (%.4f, %.4f)\n", worst,
              t_max, y[0], y[1]);
  CHECK(t_max > 1e-3);  // it did fall
  CHECK(worst < 1e-10 * t_max);
}

TEST_CASE("fdm: a simulator integrating (s, sd) with accelerations(fdm) keeps energy and closures", "[physics][five_bar][fdm][energy]") {
  // y = (s, sd, W), as a simulator linking the kernel holds (s, sd); W, the
  // work of the torques minus the dissipated energy, integrated alongside.
  auto run = [](const FiveBarParams& p, const double gamma[2]) {
    FiveBarState st;
    REQUIRE(inverse_kinematics(Vec2(0.02, 0.25), Vec2::Zero(), Vec2::Zero(), p, st));
    return fdm_checks::simulate<Kernel>(
        p, gamma, st.s.data(), st.sd.data(), steps, dt, fdm_checks::same_layout_rates<Kernel>,
        [&](const double* s, const double* sd) {
          const FiveBarState o = oracle_state(s, sd, p);
          return input_power(gamma, o) - dissipated_power(o, p);
        },
        [&](const double* s, const double* sd) {
          const FiveBarState o = oracle_state(s, sd, p);
          return fdm_checks::TV{kinetic_energy(o, p), potential_energy(o, p)};
        });
  };
  const double zero[2] = {0.0, 0.0};
  auto r = run(FiveBarParams{}.without_friction(), zero);
  std::printf("five_bar free fall (s, sd): max |T+V - E0| %.2e J, max T %.3e J, max closure residual %.2e\n",
              r.worst_energy, r.t_max, r.worst_residual);
  CHECK(r.t_max > 1e-3);
  CHECK(r.worst_energy < 1e-10 * r.t_max);
  CHECK(r.worst_residual < 1e-9);

  // Viscous friction and constant torques: energy change = work - dissipation.
  FiveBarParams viscous = FiveBarParams{}.without_friction();
  viscous.fv = 0.01;
  viscous.fp = 0.002;
  const double torques[2] = {0.05, -0.03};
  r = run(viscous, torques);
  std::printf("five_bar driven, viscous: max |T+V - E0 - W| %.2e J, max T %.3e J, max closure residual %.2e\n",
              r.worst_energy, r.t_max, r.worst_residual);
  CHECK(r.t_max > 1e-3);
  CHECK(r.worst_energy < 1e-10 * r.t_max);
  CHECK(r.worst_residual < 1e-9);
}
