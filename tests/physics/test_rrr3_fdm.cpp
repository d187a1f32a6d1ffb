// The 3-RRR's forward dynamic model and second-order kinematics against the
// oracle (rrr3_model.hpp), which shares no code with the generator:
//  * fdm(s, sd, Gamma_ref) returns the platform acceleration (a, alpha) that
//    the oracle's inverse kinematics used to build the state, Gamma_ref from
//    the oracle's own reference idm; the out-of-plane components a_z,
//    alpha_x, alpha_y are written 0;
//  * accelerations(s, sd, xdd) returns the oracle's element accelerations;
//  * random torques survive Gamma -> fdm -> accelerations -> idm;
//  * with friction off and no torques, T + V is conserved (the robot lies
//    flat: gravity does no work, V = 0, so it coasts from an initial twist),
//    integrated two ways: in task space (p, phi, v, omega) through the
//    oracle's inverse kinematics, and as a simulator does, on (s, sd) with
//    accelerations(fdm(...)) (R integrated as 9 numbers by R_dot = [omega]x R);
//    with viscous friction and torques on, the energy change equals the work
//    of the torques minus the dissipated energy.
// The checks shared by every robot are in fdm_checks.hpp.
#include "fdm_checks.hpp"
#include "rrr3_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::rrr3;
namespace kk = kedyn::rrr3;
using fdm_checks::rel;
using fdm_checks::rk4;

static_assert(kk::n_xdd == 6, "spatial platform: xdd = (a, alpha)");

namespace {

KEDYN_FDM_KERNEL(Kernel, rrr3);

bool draw(std::mt19937& rng, const RRR3Params& p, RRR3State& st) { return random_state(rng, p, st); }

// The oracle's energy state from a kernel state (s, sd): absolute bar angles
// from the in-plane directions, rates (x × x_dot)_z, platform p, phi from R's
// 2×2 block, v, omega_z.
RRR3State oracle_state(const double* s, const double* sd) {
  RRR3State st;
  for (int k = 0; k < n_state; ++k) st.s[k] = s[k];
  for (int k = 0; k < n_rate; ++k) st.sd[k] = sd[k];
  for (int i = 0; i < 3; ++i) {
    const int op = off_p(i), oa = off_a(i);
    st.q[i] = std::atan2(s[op + 1], s[op]);
    st.psi[i] = std::atan2(s[oa + 1], s[oa]);
    st.qd[i] = s[op] * sd[op + 1] - s[op + 1] * sd[op];
    st.psid[i] = s[oa] * sd[oa + 1] - s[oa + 1] * sd[oa];
  }
  st.p = Vec2(s[off_pos], s[off_pos + 1]);
  st.v = Vec2(sd[off_pos], sd[off_pos + 1]);
  st.phi = std::atan2(s[off_R + 3], s[off_R + 0]);
  st.w = sd[off_omega + 2];
  return st;
}

double energy(const RRR3State& st, const RRR3Params& p) { return kinetic_energy(st, p) + potential_energy(st, p); }

}  // namespace

TEST_CASE("rrr3 fdm: the platform acceleration of consistent states, from the reference's torques",
          "[physics][rrr3][fdm]") {
  std::mt19937 rng(911);
  const RRR3Params cases[] = {RRR3Params{}, RRR3Params{}.without_friction().without_rotor(), perturbed_params(rng),
                              perturbed_params(rng)};
  double worst_xdd = 0;
  const fdm_checks::OracleFit fit = fdm_checks::fdm_against_oracle<Kernel, RRR3State>(
      rng, cases, 300, draw, [&](const RRR3State& st, const double* xdd) {
        // In-plane: a_x, a_y, alpha_z; the rest written 0.
        worst_xdd = std::max(worst_xdd, std::hypot(xdd[0] - st.a.x(), xdd[1] - st.a.y()) / (1.0 + st.a.norm()));
        worst_xdd = std::max(worst_xdd, rel(xdd[5], st.wd));
        CHECK(xdd[2] == 0.0);
        CHECK(xdd[3] == 0.0);
        CHECK(xdd[4] == 0.0);
      });
  std::printf("rrr3 fdm (%d states): |xdd - (a, alpha)| %.2e, |sdd - oracle| %.2e, reference idm round trip %.2e\n",
              fit.states, worst_xdd, fit.worst_sdd, fit.worst_round_trip);
  CHECK(worst_xdd < 1e-12);
  CHECK(fit.worst_sdd < 1e-12);
  CHECK(fit.worst_round_trip < 1e-12);
}

TEST_CASE("rrr3 fdm: random torques survive the round trip through the kernel's idm", "[physics][rrr3][fdm]") {
  std::mt19937 rng(912);
  const double scale = 2.0;  // N m
  const double worst = fdm_checks::kernel_round_trip<Kernel, RRR3State>(
      rng, RRR3Params{}, 300, scale, draw, [&](double* gamma) {
        for (int k = 0; k < n_actuators; ++k) gamma[k] = uniform(rng, -scale, scale);
      });
  std::printf("rrr3 fdm: Gamma -> xdd -> sdd -> Gamma %.2e\n", worst);
  CHECK(worst < 1e-13);
}

namespace {

constexpr double dt = 2e-4;
constexpr int steps = 500;  // 0.1 s: a few cm and ~0.1 rad from home, legs stay regular

// Home with an initial twist: gravity is out of the plane, so without one
// nothing would move.
const Vec2 p0(0.0, 0.0), v0(0.25, -0.15);
constexpr double phi0 = 0.0, w0 = 1.2;

}  // namespace

TEST_CASE("rrr3 fdm: coasting in task space conserves energy (friction off)", "[physics][rrr3][fdm][energy]") {
  const RRR3Params p = RRR3Params{}.without_friction();
  const kk::Params kp = kernel_params(p);
  const double zero[n_actuators] = {0.0, 0.0, 0.0};
  bool ok = true;
  // y = (p, phi, v, omega_z): a planar rotation is exactly an angle. The
  // oracle's inverse kinematics gives the kernel its state.
  auto f = [&](const std::array<double, 6>& y, std::array<double, 6>& dy) {
    RRR3State st;
    ok = ok && inverse_kinematics(Vec2(y[0], y[1]), Vec2(y[3], y[4]), Vec2::Zero(), y[2], y[5], 0.0, p, st);
    double xdd[kk::n_xdd] = {0, 0, 0, 0, 0, 0};
    ok = ok && kk::fdm(st.s.data(), st.sd.data(), zero, kp, xdd) == kk::Status::ok;
    dy = {y[3], y[4], y[5], xdd[0], xdd[1], xdd[5]};
  };
  std::array<double, 6> y = {p0.x(), p0.y(), phi0, v0.x(), v0.y(), w0};
  RRR3State st;
  REQUIRE(inverse_kinematics(p0, v0, Vec2::Zero(), phi0, w0, 0.0, p, st));
  const double e0 = energy(st, p);
  double worst = 0, t_max = 0, t_min = 1e300, min_cond = 1;
  for (int n = 0; n < steps && ok; ++n) {
    rk4(y, dt, f);
    REQUIRE(inverse_kinematics(Vec2(y[0], y[1]), Vec2(y[3], y[4]), Vec2::Zero(), y[2], y[5], 0.0, p, st));
    const double T = kinetic_energy(st, p);
    t_max = std::max(t_max, T);
    t_min = std::min(t_min, T);
    worst = std::max(worst, std::abs(energy(st, p) - e0));
    min_cond = std::min({min_cond, st.leg_cond[0], st.leg_cond[1], st.leg_cond[2], st.platform_cond});
  }
  REQUIRE(ok);
  std::printf("rrr3 coasting (task space): max |T+V - E0| %.2e J, T in [%.3e, %.3e] J, p moved to (%.4f, %.4f), "
              "phi %.4f, min cond %.3f\n",
              worst, t_min, t_max, y[0], y[1], y[2], min_cond);
  CHECK(t_max > 1e-3);
  CHECK(min_cond > 0.15);
  CHECK(std::hypot(y[0] - p0.x(), y[1] - p0.y()) > 0.01);  // it did move
  CHECK(worst < 1e-13 * t_max);
}

TEST_CASE("rrr3 fdm: a simulator integrating (s, sd) with accelerations(fdm) keeps energy and closures",
          "[physics][rrr3][fdm][energy]") {
  // y = (s, sd, W), as a simulator linking the kernel holds (s, sd); W, the
  // work of the torques minus the dissipated energy, integrated alongside.
  auto run = [](const RRR3Params& p, const double* gamma) {
    RRR3State st;
    REQUIRE(inverse_kinematics(p0, v0, Vec2::Zero(), phi0, w0, 0.0, p, st));
    return fdm_checks::simulate<Kernel>(
        p, gamma, st.s.data(), st.sd.data(), steps, dt,
        [](const double* s, const double* sd, double* ds) {
          // Bars' x and p: their rates; R: R_dot = [omega]x R.
          for (int i = 0; i < off_R; ++i) ds[i] = sd[i];
          const Vec3 w(sd[off_omega], sd[off_omega + 1], sd[off_omega + 2]);
          for (int c = 0; c < 3; ++c) {
            const Vec3 col(s[off_R + c], s[off_R + 3 + c], s[off_R + 6 + c]);
            const Vec3 dcol = w.cross(col);
            for (int r = 0; r < 3; ++r) ds[off_R + 3 * r + c] = dcol(r);
          }
        },
        [&](const double* s, const double* sd) {
          const RRR3State o = oracle_state(s, sd);
          return input_power(gamma, o) - dissipated_power(o, p);
        },
        [&](const double* s, const double* sd) {
          const RRR3State o = oracle_state(s, sd);
          return fdm_checks::TV{kinetic_energy(o, p), potential_energy(o, p)};
        });
  };
  const double zero[n_actuators] = {0.0, 0.0, 0.0};
  auto r = run(RRR3Params{}.without_friction(), zero);
  Vec2 pe(r.s[off_pos], r.s[off_pos + 1]);
  std::printf("rrr3 coasting (s, sd): max |T+V - E0| %.2e J, max T %.3e J, max residual %.2e, p -> (%.4f, %.4f)\n",
              r.worst_energy, r.t_max, r.worst_residual, pe.x(), pe.y());
  CHECK(r.t_max > 1e-3);
  CHECK(r.worst_energy < 1e-13 * r.t_max);
  CHECK(r.worst_residual < 1e-10);

  // Viscous friction (actuators, elbows, tips; Coulomb off) and constant
  // torques: energy change = work - dissipation.
  RRR3Params viscous = RRR3Params{}.without_friction();
  viscous.fv = RRR3Params{}.fv;
  viscous.fe = RRR3Params{}.fe;
  viscous.ft = RRR3Params{}.ft;
  const double torques[n_actuators] = {0.05, -0.03, 0.02};
  r = run(viscous, torques);
  pe = Vec2(r.s[off_pos], r.s[off_pos + 1]);
  std::printf("rrr3 driven, viscous: max |T+V - E0 - W| %.2e J, max T %.3e J, max residual %.2e, p -> (%.4f, %.4f)\n",
              r.worst_energy, r.t_max, r.worst_residual, pe.x(), pe.y());
  CHECK(r.t_max > 1e-3);
  CHECK(r.worst_energy < 1e-13 * r.t_max);
  CHECK(r.worst_residual < 1e-10);
}
