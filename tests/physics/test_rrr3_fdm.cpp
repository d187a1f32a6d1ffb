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
#include "rrr3_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::rrr3;
namespace kk = kedyn::rrr3;

static_assert(kk::n_xdd == 6, "spatial platform: xdd = (a, alpha)");

namespace {

double rel(double a, double b) { return std::abs(a - b) / (1.0 + std::abs(b)); }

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
  double worst_xdd = 0, worst_sdd = 0, worst_round_trip = 0;
  int states = 0;
  for (const RRR3Params& p : cases) {
    const kk::Params kp = kernel_params(p);
    double pa[n_params];
    p.to_array(pa);
    for (int n = 0; n < 300; ++n) {
      RRR3State st;
      REQUIRE(random_state(rng, p, st));
      double gamma[n_actuators];
      REQUIRE(reference_idm_state(st, p, gamma) == 0);
      double xdd[kk::n_xdd], xdd_c[kk::n_xdd];
      REQUIRE(kk::fdm(st.s.data(), st.sd.data(), gamma, kp, xdd) == kk::Status::ok);
      REQUIRE(kedyn_rrr3_fdm(st.s.data(), st.sd.data(), gamma, pa, xdd_c) == 0);
      for (int k = 0; k < kk::n_xdd; ++k) CHECK(xdd_c[k] == xdd[k]);
      // In-plane: a_x, a_y, alpha_z; the rest written 0.
      worst_xdd = std::max(worst_xdd, std::hypot(xdd[0] - st.a.x(), xdd[1] - st.a.y()) / (1.0 + st.a.norm()));
      worst_xdd = std::max(worst_xdd, rel(xdd[5], st.wd));
      CHECK(xdd[2] == 0.0);
      CHECK(xdd[3] == 0.0);
      CHECK(xdd[4] == 0.0);

      double sdd[n_rate], sdd_c[n_rate];
      REQUIRE(kk::accelerations(st.s.data(), st.sd.data(), xdd, kp, sdd) == kk::Status::ok);
      REQUIRE(kedyn_rrr3_accelerations(st.s.data(), st.sd.data(), xdd, pa, sdd_c) == 0);
      for (int k = 0; k < n_rate; ++k) {
        CHECK(sdd_c[k] == sdd[k]);
        worst_sdd = std::max(worst_sdd, rel(sdd[k], st.sdd[k]));
      }
      // Back through the oracle's idm.
      double gamma2[n_actuators];
      REQUIRE(reference_idm(st.s.data(), st.sd.data(), sdd, p, gamma2) == 0);
      for (int k = 0; k < n_actuators; ++k) worst_round_trip = std::max(worst_round_trip, rel(gamma2[k], gamma[k]));
      ++states;
    }
  }
  std::printf("rrr3 fdm (%d states): |xdd - (a, alpha)| %.2e, |sdd - oracle| %.2e, reference idm round trip %.2e\n",
              states, worst_xdd, worst_sdd, worst_round_trip);
  CHECK(worst_xdd < 1e-12);
  CHECK(worst_sdd < 1e-12);
  CHECK(worst_round_trip < 1e-12);
}

TEST_CASE("rrr3 fdm: random torques survive the round trip through the kernel's idm", "[physics][rrr3][fdm]") {
  std::mt19937 rng(912);
  const double scale = 2.0;  // N m
  const RRR3Params p{};
  const kk::Params kp = kernel_params(p);
  double worst = 0;
  for (int n = 0; n < 300; ++n) {
    RRR3State st;
    REQUIRE(random_state(rng, p, st));
    double gamma[n_actuators];
    for (double& g : gamma) g = uniform(rng, -scale, scale);
    double xdd[kk::n_xdd], sdd[n_rate], back[n_actuators];
    REQUIRE(kk::fdm(st.s.data(), st.sd.data(), gamma, kp, xdd) == kk::Status::ok);
    REQUIRE(kk::accelerations(st.s.data(), st.sd.data(), xdd, kp, sdd) == kk::Status::ok);
    REQUIRE(kk::idm(st.s.data(), st.sd.data(), sdd, kp, back) == kk::Status::ok);
    for (int k = 0; k < n_actuators; ++k) worst = std::max(worst, std::abs(back[k] - gamma[k]) / scale);
  }
  std::printf("rrr3 fdm: Gamma -> xdd -> sdd -> Gamma %.2e\n", worst);
  CHECK(worst < 1e-13);
}

namespace {

// One RK4 step of y' = f(y) on an array.
template <size_t N, class F>
void rk4(std::array<double, N>& y, double h, const F& f) {
  std::array<double, N> k1, k2, k3, k4, t;
  f(y, k1);
  for (size_t i = 0; i < N; ++i) t[i] = y[i] + 0.5 * h * k1[i];
  f(t, k2);
  for (size_t i = 0; i < N; ++i) t[i] = y[i] + 0.5 * h * k2[i];
  f(t, k3);
  for (size_t i = 0; i < N; ++i) t[i] = y[i] + h * k3[i];
  f(t, k4);
  for (size_t i = 0; i < N; ++i) y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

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
  auto run = [](const RRR3Params& p, const double* gamma, double& worst_energy, double& worst_residual,
                double& t_max, Vec2& p_end) {
    const kk::Params kp = kernel_params(p);
    constexpr int n_y = n_state + n_rate + 1;
    bool ok = true;
    auto f = [&](const std::array<double, n_y>& y, std::array<double, n_y>& dy) {
      const double* s = y.data();
      const double* sd = y.data() + n_state;
      double xdd[kk::n_xdd], sdd[n_rate];
      ok = ok && kk::fdm(s, sd, gamma, kp, xdd) == kk::Status::ok;
      ok = ok && kk::accelerations(s, sd, xdd, kp, sdd) == kk::Status::ok;
      // Bars' x and p: their rates; R: R_dot = [omega]x R.
      for (int i = 0; i < off_R; ++i) dy[i] = sd[i];
      const Vec3 w(sd[off_omega], sd[off_omega + 1], sd[off_omega + 2]);
      for (int c = 0; c < 3; ++c) {
        const Vec3 col(s[off_R + c], s[off_R + 3 + c], s[off_R + 6 + c]);
        const Vec3 dcol = w.cross(col);
        for (int r = 0; r < 3; ++r) dy[off_R + 3 * r + c] = dcol(r);
      }
      for (int i = 0; i < n_rate; ++i) dy[n_state + i] = sdd[i];
      const RRR3State o = oracle_state(s, sd);
      dy[n_y - 1] = input_power(gamma, o) - dissipated_power(o, p);
    };
    RRR3State st;
    REQUIRE(inverse_kinematics(p0, v0, Vec2::Zero(), phi0, w0, 0.0, p, st));
    std::array<double, n_y> y{};
    for (int i = 0; i < n_state; ++i) y[i] = st.s[i];
    for (int i = 0; i < n_rate; ++i) y[n_state + i] = st.sd[i];
    const double e0 = energy(oracle_state(y.data(), y.data() + n_state), p);
    worst_energy = worst_residual = t_max = 0;
    for (int n = 0; n < steps && ok; ++n) {
      rk4(y, dt, f);
      const RRR3State o = oracle_state(y.data(), y.data() + n_state);
      t_max = std::max(t_max, kinetic_energy(o, p));
      worst_energy = std::max(worst_energy, std::abs(energy(o, p) - e0 - y[n_y - 1]));
      double res[kk::n_residuals];
      kk::check_state(y.data(), y.data() + n_state, kp, res);
      for (double r : res) worst_residual = std::max(worst_residual, std::abs(r));
    }
    REQUIRE(ok);
    p_end = Vec2(y[off_pos], y[off_pos + 1]);
  };
  const double zero[n_actuators] = {0.0, 0.0, 0.0};
  double e, r, t;
  Vec2 pe;
  run(RRR3Params{}.without_friction(), zero, e, r, t, pe);
  std::printf("rrr3 coasting (s, sd): max |T+V - E0| %.2e J, max T %.3e J, max residual %.2e, p -> (%.4f, %.4f)\n", e,
              t, r, pe.x(), pe.y());
  CHECK(t > 1e-3);
  CHECK(e < 1e-13 * t);
  CHECK(r < 1e-10);

  // Viscous friction (actuators, elbows, tips; Coulomb off) and constant
  // torques: energy change = work - dissipation.
  RRR3Params viscous = RRR3Params{}.without_friction();
  viscous.fv = RRR3Params{}.fv;
  viscous.fe = RRR3Params{}.fe;
  viscous.ft = RRR3Params{}.ft;
  const double torques[n_actuators] = {0.05, -0.03, 0.02};
  run(viscous, torques, e, r, t, pe);
  std::printf("rrr3 driven, viscous: max |T+V - E0 - W| %.2e J, max T %.3e J, max residual %.2e, p -> (%.4f, %.4f)\n",
              e, t, r, pe.x(), pe.y());
  CHECK(t > 1e-3);
  CHECK(e < 1e-13 * t);
  CHECK(r < 1e-10);
}
