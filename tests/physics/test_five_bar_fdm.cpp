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
#include "kernel_access.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::five_bar;
namespace kk = kedyn::five_bar;

namespace {

using State = std::array<double, n_state>;

double rel(double a, double b) { return std::abs(a - b) / (1.0 + std::abs(b)); }

// The oracle's energy state from a kernel state (s, sd): angles and rates of
// the four links, E and its velocity from leg 1.
FiveBarState oracle_state(const State& s, const State& sd, const FiveBarParams& p) {
  FiveBarState st;
  st.s = s;
  st.sd = sd;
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
  double worst_xdd = 0, worst_sdd = 0, worst_round_trip = 0;
  for (const FiveBarParams& p : cases) {
    const kk::Params kp = kernel_params(p);
    double pa[n_params];
    p.to_array(pa);
    for (int n = 0; n < 300; ++n) {
      FiveBarState st;
      REQUIRE(random_state(rng, p, st));
      double gamma[2];
      REQUIRE(reference_idm_state(st, p, gamma) == 0);
      double xdd[3], xdd_c[3];
      REQUIRE(kk::fdm(st.s.data(), st.sd.data(), gamma, kp, xdd) == kk::Status::ok);
      REQUIRE(kedyn_five_bar_fdm(st.s.data(), st.sd.data(), gamma, pa, xdd_c) == 0);
      for (int k = 0; k < 3; ++k) CHECK(xdd_c[k] == xdd[k]);
      const double scale = 1.0 + st.Edd.norm();
      worst_xdd = std::max(worst_xdd, std::hypot(xdd[0] - st.Edd.x(), xdd[1] - st.Edd.y()) / scale);
      CHECK(xdd[2] == 0.0);

      double sdd[n_rate], sdd_c[n_rate];
      REQUIRE(kk::accelerations(st.s.data(), st.sd.data(), xdd, kp, sdd) == kk::Status::ok);
      REQUIRE(kedyn_five_bar_accelerations(st.s.data(), st.sd.data(), xdd, pa, sdd_c) == 0);
      for (int k = 0; k < n_rate; ++k) {
        CHECK(sdd_c[k] == sdd[k]);
        worst_sdd = std::max(worst_sdd, rel(sdd[k], st.sdd[k]));
      }
      // Back through the oracle's idm.
      double gamma2[2];
      REQUIRE(reference_idm(st.s.data(), st.sd.data(), sdd, p, gamma2) == 0);
      for (int k = 0; k < 2; ++k) worst_round_trip = std::max(worst_round_trip, rel(gamma2[k], gamma[k]));
    }
  }
  std::printf("five_bar fdm: |xdd - E_ddot| %.2e, |sdd - oracle| %.2e, reference idm round trip %.2e\n", worst_xdd,
              worst_sdd, worst_round_trip);
  CHECK(worst_xdd < 1e-11);
  CHECK(worst_sdd < 1e-11);
  CHECK(worst_round_trip < 1e-11);
}

TEST_CASE("fdm: random torques survive the round trip through the kernel's idm", "[physics][five_bar][fdm]") {
  std::mt19937 rng(612);
  std::uniform_real_distribution<double> torque(-2.0, 2.0);
  const FiveBarParams p{};
  const kk::Params kp = kernel_params(p);
  double worst = 0;
  for (int n = 0; n < 300; ++n) {
    FiveBarState st;
    REQUIRE(random_state(rng, p, st));
    const double gamma[2] = {torque(rng), torque(rng)};
    double xdd[3], sdd[n_rate], back[2];
    REQUIRE(kk::fdm(st.s.data(), st.sd.data(), gamma, kp, xdd) == kk::Status::ok);
    REQUIRE(kk::accelerations(st.s.data(), st.sd.data(), xdd, kp, sdd) == kk::Status::ok);
    REQUIRE(kk::idm(st.s.data(), st.sd.data(), sdd, kp, back) == kk::Status::ok);
    for (int k = 0; k < 2; ++k) worst = std::max(worst, std::abs(back[k] - gamma[k]) / 2.0);
  }
  std::printf("five_bar fdm: Gamma -> xdd -> sdd -> Gamma %.2e\n", worst);
  CHECK(worst < 1e-12);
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
  auto run = [](const FiveBarParams& p, const double gamma[2], double& worst_energy, double& worst_residual,
                double& t_max) {
    const kk::Params kp = kernel_params(p);
    constexpr int n_y = 2 * n_state + 1;
    bool ok = true;
    auto split = [](const std::array<double, n_y>& y, State& s, State& sd) {
      for (int i = 0; i < n_state; ++i) s[i] = y[i], sd[i] = y[n_state + i];
    };
    auto f = [&](const std::array<double, n_y>& y, std::array<double, n_y>& dy) {
      double xdd[3], sdd[n_rate];
      ok = ok && kk::fdm(y.data(), y.data() + n_state, gamma, kp, xdd) == kk::Status::ok;
      ok = ok && kk::accelerations(y.data(), y.data() + n_state, xdd, kp, sdd) == kk::Status::ok;
      for (int i = 0; i < n_state; ++i) {
        dy[i] = y[n_state + i];
        dy[n_state + i] = sdd[i];
      }
      State s, sd;
      split(y, s, sd);
      const FiveBarState o = oracle_state(s, sd, p);
      dy[n_y - 1] = input_power(gamma, o) - dissipated_power(o, p);
    };
    FiveBarState st;
    REQUIRE(inverse_kinematics(Vec2(0.02, 0.25), Vec2::Zero(), Vec2::Zero(), p, st));
    std::array<double, n_y> y{};
    for (int i = 0; i < n_state; ++i) y[i] = st.s[i], y[n_state + i] = st.sd[i];
    const double e0 = energy(st, p);
    worst_energy = worst_residual = t_max = 0;
    State s, sd;
    for (int n = 0; n < steps && ok; ++n) {
      rk4(y, dt, f);
      split(y, s, sd);
      const FiveBarState o = oracle_state(s, sd, p);
      t_max = std::max(t_max, kinetic_energy(o, p));
      worst_energy = std::max(worst_energy, std::abs(energy(o, p) - e0 - y[n_y - 1]));
      double res[kk::n_residuals];
      kk::check_state(s.data(), sd.data(), kp, res);
      for (double r : res) worst_residual = std::max(worst_residual, std::abs(r));
    }
    REQUIRE(ok);
  };
  const double zero[2] = {0.0, 0.0};
  double e, r, t;
  run(FiveBarParams{}.without_friction(), zero, e, r, t);
  std::printf("five_bar free fall (s, sd): max |T+V - E0| %.2e J, max T %.3e J, max closure residual %.2e\n", e, t, r);
  CHECK(t > 1e-3);
  CHECK(e < 1e-10 * t);
  CHECK(r < 1e-9);

  // Viscous friction and constant torques: energy change = work - dissipation.
  FiveBarParams viscous = FiveBarParams{}.without_friction();
  viscous.fv = 0.01;
  viscous.fp = 0.002;
  const double torques[2] = {0.05, -0.03};
  run(viscous, torques, e, r, t);
  std::printf("five_bar driven, viscous: max |T+V - E0 - W| %.2e J, max T %.3e J, max closure residual %.2e\n", e, t, r);
  CHECK(t > 1e-3);
  CHECK(e < 1e-10 * t);
  CHECK(r < 1e-9);
}
