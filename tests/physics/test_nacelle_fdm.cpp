// Forward dynamics of the nacelle kernels (h4, quattro: one row each):
//  1. fdm(s, sd, Γ_oracle) returns the state's platform acceleration
//     (a, x_ddot); accelerations(s, sd, xdd) reproduces the oracle's sdd;
//     the oracle's idm on that sdd gives Γ back; C ABI equals C++ to the bit;
//  2. random efforts survive Γ → fdm → accelerations → idm → Γ in the kernel;
//  3. a simulation in the pose coordinates (p, ψ, v, ψ̇) by RK4 with fdm keeps
//     T + V − W constant (W: the efforts' work minus the friction losses,
//     integrated alongside), with friction off and on, constant torques.
#include "nacelle_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace kedyn_physics::nacelle;

namespace {
inline double rel(double a, double b) { return std::abs(a - b) / (1.0 + std::abs(b)); }
}  // namespace

TEMPLATE_TEST_CASE("nacelle fdm inverts the oracle's idm; accelerations reproduces sdd",
                   "[physics][nacelle][fdm]", KEDYN_NACELLE_ROBOTS) {
  using K = TestType;
  std::mt19937 rng(9901u);
  const Desc d0 = K::desc();
  const std::vector<Desc> sets = {d0, d0.without_friction(), d0.without_rotor(), perturbed(rng, d0),
                                  perturbed(rng, d0)};
  double worst_xdd = 0.0, worst_sdd = 0.0, worst_rt = 0.0;
  int n = 0, abi_differ = 0;
  for (const Desc& d : sets) {
    const typename K::KP kp = K::kparams(d);
    double pa[K::n_params];
    d.to_array(pa);
    for (int k = 0; k < 100; ++k) {
      State st;
      REQUIRE(random_state(rng, d, st, k % 4 ? 1.0 : 0.0, 10.0));
      double g[4];
      REQUIRE(reference_idm_state(st, d, g) == 0);
      double xdd[6], xdd_c[6];
      REQUIRE(K::fdm(st.s.data(), st.sd.data(), g, kp, xdd) == 0);
      REQUIRE(K::fdm_c(st.s.data(), st.sd.data(), g, pa, xdd_c) == 0);
      for (int c = 0; c < 6; ++c) {
        if (!(xdd[c] == xdd_c[c])) ++abi_differ;
        worst_xdd = std::max(worst_xdd, rel(xdd[c], st.sdd[off_p + c]));
      }
      double sdd[n_rate];
      REQUIRE(K::accelerations(st.s.data(), st.sd.data(), xdd, kp, sdd) == 0);
      for (int e = 0; e < n_rate; ++e) worst_sdd = std::max(worst_sdd, rel(sdd[e], st.sdd[e]));
      double g2[4];
      REQUIRE(reference_idm(st.s.data(), st.sd.data(), sdd, d, g2) == 0);
      for (int i = 0; i < 4; ++i) worst_rt = std::max(worst_rt, rel(g2[i], g[i]));
      ++n;
    }
  }
  std::printf("[nacelle %s fdm] %d states: |xdd - (a, x_ddot)| %.3e, accelerations vs oracle sdd %.3e, "
              "oracle idm round trip %.3e; C ABI differs on %d entries\n",
              K::name, n, worst_xdd, worst_sdd, worst_rt, abi_differ);
  CHECK(worst_xdd < 1e-11);
  CHECK(worst_sdd < 1e-11);
  CHECK(worst_rt < 1e-11);
  CHECK(abi_differ == 0);
}

TEMPLATE_TEST_CASE("nacelle fdm: random torques survive the round trip through the kernel's idm",
                   "[physics][nacelle][fdm]", KEDYN_NACELLE_ROBOTS) {
  using K = TestType;
  std::mt19937 rng(9902u);
  const Desc d = K::desc();
  const typename K::KP kp = K::kparams(d);
  const double scale = 5.0;
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    State st;
    REQUIRE(random_state(rng, d, st));
    double g[4], xdd[6], sdd[n_rate], back[4];
    for (double& x : g) x = uniform(rng, -scale, scale);
    REQUIRE(K::fdm(st.s.data(), st.sd.data(), g, kp, xdd) == 0);
    REQUIRE(K::accelerations(st.s.data(), st.sd.data(), xdd, kp, sdd) == 0);
    REQUIRE(K::idm_raw(st.s.data(), st.sd.data(), sdd, kp, back) == 0);
    for (int i = 0; i < 4; ++i) worst = std::max(worst, std::abs(back[i] - g[i]) / scale);
  }
  std::printf("[nacelle %s fdm] Gamma -> xdd -> sdd -> Gamma: max dev %.3e (relative to %.0f N m)\n", K::name, worst,
              scale);
  CHECK(worst < 1e-12);
}

TEMPLATE_TEST_CASE("nacelle fdm: a simulation keeps T + V - W constant", "[physics][nacelle][fdm][energy]",
                   KEDYN_NACELLE_ROBOTS) {
  using K = TestType;
  for (int friction = 0; friction < 2; ++friction) {
    // Viscous friction only: a Coulomb term's sign() switching along the
    // path would break RK4's smoothness (not the kernel's balance).
    Desc d = friction ? K::desc() : K::desc().without_friction();
    d.fc = d.fcn = 0.0;
    const typename K::KP kp = K::kparams(d);
    State h;
    REQUIRE(pose_state(d, d.home_p, d.home_psi, h));
    double gamma[4];
    REQUIRE(reference_idm_state(h, d, gamma) == 0);  // holds home at rest ...
    gamma[0] *= 0.9;                                  // ... not quite
    gamma[2] *= 1.05;
    // y = (p, ψ, v, ψ̇, W)
    using Y = std::array<double, 9>;
    bool ok = true;
    auto state_of = [&](const Y& y, State& st) {
      PoseMotion m;
      m.p = Vec3(y[0], y[1], y[2]);
      m.psi = y[3];
      m.v = Vec3(y[4], y[5], y[6]);
      m.psid = y[7];
      return inverse_kinematics(d, m, st);
    };
    auto f = [&](const Y& y, Y& dy) {
      State st;
      ok = ok && state_of(y, st);
      double xdd[6] = {};
      ok = ok && K::fdm(st.s.data(), st.sd.data(), gamma, kp, xdd) == 0;
      const Vec3 x = load3(st.s.data(), off_x);
      const double psidd = Vec3::UnitZ().dot(x.cross(Vec3(xdd[3], xdd[4], xdd[5])));
      dy = {y[4], y[5], y[6], y[7], xdd[0], xdd[1], xdd[2], psidd,
            input_power(gamma, st) - dissipated_power(d, st)};
    };
    auto rk4 = [&](Y& y, double dt) {
      Y k1, k2, k3, k4, t;
      f(y, k1);
      for (int i = 0; i < 9; ++i) t[i] = y[i] + 0.5 * dt * k1[i];
      f(t, k2);
      for (int i = 0; i < 9; ++i) t[i] = y[i] + 0.5 * dt * k2[i];
      f(t, k3);
      for (int i = 0; i < 9; ++i) t[i] = y[i] + dt * k3[i];
      f(t, k4);
      for (int i = 0; i < 9; ++i) y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    };
    Y y = {d.home_p.x(), d.home_p.y(), d.home_p.z(), d.home_psi, 0.05, -0.04, 0.03, 0.5, 0.0};
    State st;
    REQUIRE(state_of(y, st));
    const Energies e0 = energies(d, st);
    double worst = 0.0, t_max = 0.0, w_max = 0.0;
    const double dt = 2e-4;
    for (int n = 0; n < 500 && ok; ++n) {
      rk4(y, dt);
      REQUIRE(state_of(y, st));
      const Energies e = energies(d, st);
      t_max = std::max(t_max, e.T);
      w_max = std::max(w_max, std::abs(y[8]));
      worst = std::max(worst, std::abs(e.T + e.V - e0.T - e0.V - y[8]));
    }
    REQUIRE(ok);
    std::printf("[nacelle %s fdm] simulation 0.1 s, viscous friction %s: max |T + V - E0 - W| %.3e J (max T %.3e J, "
                "|W| %.3e J), pose moved to (%.4f, %.4f, %.4f, psi %.4f)\n",
                K::name, friction ? "on" : "off", worst, t_max, w_max, y[0], y[1], y[2], y[3]);
    CHECK(t_max > 1e-3);
    CHECK(worst < 1e-9 * std::max(t_max, w_max));
  }
}

// No inertia in some direction: a zero column of M, where the guard
// det(M)^2 >= 1e-18 prod |column|^2 would hold as 0 >= 0 without the
// floor the generator adds to its right-hand side (then status ok with NaN).
TEMPLATE_TEST_CASE("nacelle fdm: no inertia in some direction gives platform_singular and zeros",
                   "[physics][nacelle][fdm]", KEDYN_NACELLE_ROBOTS) {
  using K = TestType;
  std::mt19937 rng(9903u);
  Desc d = K::desc();
  State st;
  REQUIRE(random_state(rng, d, st));
  for (int only_tool = 0; only_tool < 2; ++only_tool) {
    Desc z = d;
    z.mp = z.ma = z.mpart = z.mc = z.mc2 = z.Irot = 0.0;
    z.It = only_tool ? 1e-4 : 0.0;  // M = 0, or M = diag(0, 0, 0, k² It)
    const double g[4] = {1.0, 2.0, 3.0, 4.0};
    double xdd[6];
    const int status = K::fdm(st.s.data(), st.sd.data(), g, K::kparams(z), xdd);
    INFO((only_tool ? "only the tool's inertia" : "no inertia at all") << ": status " << status << ", xdd[0] "
                                                                       << xdd[0]);
    CHECK(status == 2);
    for (double x : xdd) CHECK(x == 0.0);
  }
}
