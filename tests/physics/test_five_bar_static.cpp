// Closed-form special cases of the generated kernel:
//  * at rest (ṡ = s̈ = 0) Γ equals the virtual-work gravity torque
//    Γ = −Σ m_j J_Sjᵀ g (friction present but inactive: sign(0) = 0);
//  * one body: all masses and inertias zero except mE, Γ = −J_Eᵀ mE g at rest
//    and Γ = J_Eᵀ mE (Ë − g) in motion without friction, J_E: q̇ ↦ Ė.
#include "kernel_access.hpp"
#include "physics_checks.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::five_bar;

TEST_CASE("kernel at rest equals the virtual-work gravity torque", "[physics][five_bar][static]") {
  std::mt19937 rng(161803u);
  double worst = 0.0;
  int n = 0;
  for (int set = 0; set < 4; ++set) {
    const FiveBarParams p = set == 0 ? FiveBarParams{} : perturbed_params(rng, 0.3);
    for (int k = 0; k < 100; ++k) {
      FiveBarState st;
      REQUIRE(random_state(rng, p, st, 0.0, 0.0));
      double g[2];
      REQUIRE(kernel_idm(st, p, g) == 0);
      const Vec2 G = static_gravity_torque(st, p);
      const double gv[2] = {G(0), G(1)};
      worst = std::max(worst, rel_dev2(g, gv));
      ++n;
    }
  }
  FiveBarState home;
  REQUIRE(inverse_kinematics(Vec2(0.0, 0.25), Vec2::Zero(), Vec2::Zero(), FiveBarParams{}, home));
  double gh[2];
  REQUIRE(kernel_idm(home, FiveBarParams{}, gh) == 0);
  const Vec2 Gh = static_gravity_torque(home, FiveBarParams{});
  std::printf("[static] kernel vs virtual work: %d rest states, max rel dev %.3e; home: kernel (%.15f, %.15f), vw (%.15f, %.15f) N m\n",
              n, worst, gh[0], gh[1], Gh(0), Gh(1));
  CHECK(worst < 1e-10);
  CHECK(std::abs(gh[0] - Gh(0)) <= 1e-10 * std::abs(Gh(0)));
  CHECK(std::abs(gh[1] - Gh(1)) <= 1e-10 * std::abs(Gh(1)));
  CHECK(std::abs(gh[0] + gh[1]) < 1e-14);  // symmetric pose of a symmetric robot
}

TEST_CASE("kernel, single body (only mE): Γ = −J_Eᵀ mE g, and J_Eᵀ mE (Ë − g) in motion",
          "[physics][five_bar][single_body]") {
  std::mt19937 rng(1414u);
  double worst_static = 0.0, worst_dyn = 0.0;
  for (int set = 0; set < 3; ++set) {
    FiveBarParams p = set == 0 ? FiveBarParams{} : perturbed_params(rng, 0.3);
    p.mp = p.ma = p.Irot = 0.0;  // bar inertias m l²/12 vanish with the masses
    const FiveBarParams pf = p.without_friction();
    const Vec2 g(0.0, -p.g0);
    for (int k = 0; k < 100; ++k) {
      FiveBarState st;
      REQUIRE(random_state(rng, p, st, 0.0, 0.0));
      double G[2];
      REQUIRE(kernel_idm(st, p, G) == 0);  // friction on, inactive at rest
      const Vec2 Gs = -five_bar_jacobians(st, p).JE.transpose() * (p.mE * g);
      const double gs[2] = {Gs(0), Gs(1)};
      worst_static = std::max(worst_static, rel_dev2(G, gs));

      FiveBarState mv;
      REQUIRE(random_state(rng, pf, mv));
      double Gd[2];
      REQUIRE(kernel_idm(mv, pf, Gd) == 0);
      const Vec2 Gm = five_bar_jacobians(mv, pf).JE.transpose() * (pf.mE * (mv.Edd - g));
      const double gm[2] = {Gm(0), Gm(1)};
      worst_dyn = std::max(worst_dyn, rel_dev2(Gd, gm));
    }
  }
  std::printf("[single body] max rel dev: at rest %.3e, in motion (no friction) %.3e\n", worst_static, worst_dyn);
  CHECK(worst_static < 1e-10);
  CHECK(worst_dyn < 1e-10);
}
