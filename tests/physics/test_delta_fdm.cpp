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
#include "delta_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::delta;
namespace kk = kedyn::delta;

static_assert(kk::n_xdd == 3, "translating platform: xdd = a");

namespace {

using State = std::array<double, n_state>;

double rel(double a, double b) { return std::abs(a - b) / (1.0 + std::abs(b)); }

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
  double worst_xdd = 0, worst_sdd = 0, worst_round_trip = 0;
  int states = 0;
  for (const DeltaParams& p : cases) {
    const kk::Params kp = kernel_params(p);
    double pa[n_params];
    p.to_array(pa);
    for (int n = 0; n < 300; ++n) {
      DeltaState st;
      REQUIRE(random_state(rng, p, st));
      double gamma[n_actuators];
      REQUIRE(reference_idm_state(st, p, gamma) == 0);
      double xdd[kk::n_xdd], xdd_c[kk::n_xdd];
      REQUIRE(kk::fdm(st.s.data(), st.sd.data(), gamma, kp, xdd) == kk::Status::ok);
      REQUIRE(kedyn_delta_fdm(st.s.data(), st.sd.data(), gamma, pa, xdd_c) == 0);
      for (int k = 0; k < kk::n_xdd; ++k) CHECK(xdd_c[k] == xdd[k]);
      worst_xdd = std::max(worst_xdd, (Vec3(xdd[0], xdd[1], xdd[2]) - st.a).norm() / (1.0 + st.a.norm()));

      double sdd[n_rate], sdd_c[n_rate];
      REQUIRE(kk::accelerations(st.s.data(), st.sd.data(), xdd, kp, sdd) == kk::Status::ok);
      REQUIRE(kedyn_delta_accelerations(st.s.data(), st.sd.data(), xdd, pa, sdd_c) == 0);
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
  std::printf("delta fdm (%d states): |xdd - a| %.2e, |sdd - oracle| %.2e, reference idm round trip %.2e\n", states,
              worst_xdd, worst_sdd, worst_round_trip);
  CHECK(worst_xdd < 1e-12);
  CHECK(worst_sdd < 1e-12);
  CHECK(worst_round_trip < 1e-12);
}

TEST_CASE("delta fdm: random torques survive the round trip through the kernel's idm", "[physics][delta][fdm]") {
  std::mt19937 rng(712);
  const double scale = 5.0;  // N m
  const DeltaParams p{};
  const kk::Params kp = kernel_params(p);
  double worst = 0;
  for (int n = 0; n < 300; ++n) {
    DeltaState st;
    REQUIRE(random_state(rng, p, st));
    double gamma[n_actuators];
    for (double& g : gamma) g = uniform(rng, -scale, scale);
    double xdd[kk::n_xdd], sdd[n_rate], back[n_actuators];
    REQUIRE(kk::fdm(st.s.data(), st.sd.data(), gamma, kp, xdd) == kk::Status::ok);
    REQUIRE(kk::accelerations(st.s.data(), st.sd.data(), xdd, kp, sdd) == kk::Status::ok);
    REQUIRE(kk::idm(st.s.data(), st.sd.data(), sdd, kp, back) == kk::Status::ok);
    for (int k = 0; k < n_actuators; ++k) worst = std::max(worst, std::abs(back[k] - gamma[k]) / scale);
  }
  std::printf("delta fdm: Gamma -> xdd -> sdd -> Gamma %.2e\n", worst);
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
  auto run = [](const DeltaParams& p, const double* gamma, double& worst_energy, double& worst_residual,
                double& t_max, Vec3& p_end) {
    const kk::Params kp = kernel_params(p);
    constexpr int n_y = n_state + n_rate + 1;
    bool ok = true;
    auto f = [&](const std::array<double, n_y>& y, std::array<double, n_y>& dy) {
      const double* s = y.data();
      const double* sd = y.data() + n_state;
      double xdd[kk::n_xdd], sdd[n_rate];
      ok = ok && kk::fdm(s, sd, gamma, kp, xdd) == kk::Status::ok;
      ok = ok && kk::accelerations(s, sd, xdd, kp, sdd) == kk::Status::ok;
      for (int i = 0; i < n_state; ++i) dy[i] = sd[i];  // s and sd share the layout
      for (int i = 0; i < n_rate; ++i) dy[n_state + i] = sdd[i];
      const DeltaState o = oracle_state(s, sd);
      dy[n_y - 1] = input_power(gamma, o) - dissipated_power(o, p);
    };
    DeltaState st;
    REQUIRE(inverse_kinematics(p0, v0, Vec3::Zero(), p, st));
    std::array<double, n_y> y{};
    for (int i = 0; i < n_state; ++i) y[i] = st.s[i];
    for (int i = 0; i < n_rate; ++i) y[n_state + i] = st.sd[i];
    const double e0 = energy(oracle_state(y.data(), y.data() + n_state), p);
    worst_energy = worst_residual = t_max = 0;
    for (int n = 0; n < steps && ok; ++n) {
      rk4(y, dt, f);
      const DeltaState o = oracle_state(y.data(), y.data() + n_state);
      const Energies e = energies(o, p);
      t_max = std::max(t_max, e.T);
      worst_energy = std::max(worst_energy, std::abs(e.T + e.V - e0 - y[n_y - 1]));
      double res[kk::n_residuals];
      kk::check_state(y.data(), y.data() + n_state, kp, res);
      for (double r : res) worst_residual = std::max(worst_residual, std::abs(r));
    }
    REQUIRE(ok);
    p_end = load3(y.data(), 18);
  };
  const double zero[n_actuators] = {0.0, 0.0, 0.0};
  double e, r, t;
  Vec3 pe;
  run(DeltaParams{}.without_friction(), zero, e, r, t, pe);
  std::printf("delta free fall (s, sd): max |T+V - E0| %.2e J, max T %.3e J, max residual %.2e, p -> (%.4f, %.4f, "
              "%.4f)\n",
              e, t, r, pe.x(), pe.y(), pe.z());
  CHECK(t > 1e-2);
  CHECK(e < 1e-11 * t);
  CHECK(r < 1e-10);
  CHECK(pe.z() < p0.z() - 0.01);  // it fell

  // Viscous friction (actuators and spherical joints, Coulomb off) and
  // constant torques: energy change = work - dissipation.
  DeltaParams viscous = DeltaParams{}.without_friction();
  viscous.fv = DeltaParams{}.fv;
  viscous.fs = DeltaParams{}.fs;
  const double torques[n_actuators] = {0.8, -0.5, 0.3};
  run(viscous, torques, e, r, t, pe);
  std::printf("delta driven, viscous: max |T+V - E0 - W| %.2e J, max T %.3e J, max residual %.2e, p -> (%.4f, "
              "%.4f, %.4f)\n",
              e, t, r, pe.x(), pe.y(), pe.z());
  CHECK(t > 1e-2);
  CHECK(e < 1e-11 * t);
  CHECK(r < 1e-10);
}
