// Closed-form special cases of the generated Delta kernel:
//  * at rest (ṡ = s̈ = 0) Γ equals the virtual-work gravity torque
//    Γ = −Σ m_j J_Sjᵀ g (friction present but inactive: sign(0) = 0);
//  (at rest without gravity, Γ = 0: test_static.cpp, one row per robot);
//  * one body (only the platform mass): Γ = −Jᵀ mP g at rest and
//    Γ = Jᵀ mP (a − g) in motion without friction, J: q̇ ↦ v.
#include "delta_checks.hpp"
#include "delta_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::delta;

TEST_CASE("delta kernel at rest equals the virtual-work gravity torque", "[physics][delta][static]") {
  std::mt19937 rng(161803u);
  double worst = 0.0;
  int n = 0;
  for (int set = 0; set < 4; ++set) {
    const DeltaParams p = set == 0 ? DeltaParams{} : perturbed_params(rng, 0.3);
    for (int k = 0; k < 100; ++k) {
      DeltaState st;
      REQUIRE(random_state(rng, p, st, 0.0, 0.0));
      double g[3];
      REQUIRE(kernel_idm(st, p, g) == 0);
      worst = std::max(worst, rel_dev3(g, static_gravity_torque(st, p)));
      ++n;
    }
  }
  DeltaState home;
  REQUIRE(inverse_kinematics(Vec3(home_p[0], home_p[1], home_p[2]), Vec3::Zero(), Vec3::Zero(), DeltaParams{}, home));
  double gh[3];
  REQUIRE(kernel_idm(home, DeltaParams{}, gh) == 0);
  const Vec3 Gh = static_gravity_torque(home, DeltaParams{});
  std::printf("[delta static] kernel vs virtual work: %d rest states, max rel dev %.3e; home: kernel (%.15f, %.15f, %.15f), vw (%.15f, %.15f, %.15f) N m\n",
              n, worst, gh[0], gh[1], gh[2], Gh(0), Gh(1), Gh(2));
  CHECK(worst < 1e-10);
  for (int k = 0; k < 3; ++k) CHECK(std::abs(gh[k] - Gh(k)) <= 1e-10 * std::abs(Gh(k)));
  // Three-fold symmetric robot at the symmetric pose: equal torques.
  CHECK(std::abs(gh[0] - gh[1]) < 1e-13 * std::abs(gh[0]));
  CHECK(std::abs(gh[0] - gh[2]) < 1e-13 * std::abs(gh[0]));
}

TEST_CASE("delta kernel, single body (only mP): Γ = −Jᵀ mP g, and Jᵀ mP (a − g) in motion",
          "[physics][delta][single_body]") {
  std::mt19937 rng(1414u);
  double worst_static = 0.0, worst_dyn = 0.0;
  for (int set = 0; set < 3; ++set) {
    DeltaParams p = set == 0 ? DeltaParams{} : perturbed_params(rng, 0.3);
    p.mp = p.ma = p.Irot = 0.0;  // bar inertias m l²/12 vanish with the masses
    const DeltaParams pf = p.without_friction();
    const Vec3 g(0.0, 0.0, -p.g0);
    for (int k = 0; k < 100; ++k) {
      DeltaState st;
      REQUIRE(random_state(rng, p, st, 0.0, 0.0));
      double G[3];
      REQUIRE(kernel_idm(st, p, G) == 0);  // friction on, inactive at rest
      worst_static = std::max(worst_static, rel_dev3(G, Vec3(-delta_jacobians(st, p).J.transpose() * (p.mP * g))));

      DeltaState mv;
      REQUIRE(random_state(rng, pf, mv));
      double Gd[3];
      REQUIRE(kernel_idm(mv, pf, Gd) == 0);
      worst_dyn = std::max(worst_dyn, rel_dev3(Gd, Vec3(delta_jacobians(mv, pf).J.transpose() * (pf.mP * (mv.a - g)))));
    }
  }
  std::printf("[delta single body] max rel dev: at rest %.3e, in motion (no friction) %.3e\n", worst_static, worst_dyn);
  CHECK(worst_static < 1e-10);
  CHECK(worst_dyn < 1e-10);
}
