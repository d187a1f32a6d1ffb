// Closed-form special cases of the generated Orthoglide kernel:
//  * at rest (ṡ = s̈ = 0) Γ equals the virtual-work static force
//    Γ_i = −(mc + mb/2) u_i·g − [J⁻ᵀ (3 mb/2 + mP) g]_i, J: v ↦ ḋ (Jacobian
//    of the actuator rates); at home Γ = (0, 0, −(mc + 2 mb + mP) g0);
//  * one body (only the platform, no friction): Γ = J⁻ᵀ mP (a − g);
//  * massless bars and platform: Γ_i = (mc + mrot) d̈_i − mc u_i·g + fv ḋ_i + fc sign ḋ_i.
#include "orthoglide_checks.hpp"
#include "orthoglide_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::orthoglide;

TEST_CASE("orthoglide kernel at rest equals the virtual-work static force", "[physics][orthoglide][static]") {
  std::mt19937 rng(161803u);
  double worst = 0.0;
  int n = 0;
  for (int set = 0; set < 4; ++set) {
    const OrthoglideParams p = set == 0 ? OrthoglideParams{} : perturbed_params(rng, 0.3);
    for (int k = 0; k < 100; ++k) {
      OrthoglideState st;
      REQUIRE(random_state(rng, p, st, 0.0, 0.0));
      double g[3];
      REQUIRE(kernel_idm(st, p, g) == 0);  // friction on, inactive at rest
      const Vec3 G = static_force(st, p, file_gravity(p));
      const double gv[3] = {G(0), G(1), G(2)};
      worst = std::max(worst, rel_dev3(g, gv));
      ++n;
    }
  }
  const OrthoglideParams def{};
  OrthoglideState home;
  REQUIRE(inverse_kinematics(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), def, home));
  double gh[3];
  REQUIRE(kernel_idm(home, def, gh) == 0);
  const double closed3 = -(def.mc + 2.0 * def.mb + def.mP) * def.g0;
  std::printf("[orthoglide static] kernel vs virtual work: %d rest states, max rel dev %.3e; home: kernel "
              "(%.3e, %.3e, %.15f) N, closed form (0, 0, %.15f) N\n",
              n, worst, gh[0], gh[1], gh[2], closed3);
  CHECK(worst < 1e-10);
  CHECK(std::abs(gh[0]) < 1e-13);
  CHECK(std::abs(gh[1]) < 1e-13);
  CHECK(std::abs(gh[2] - closed3) <= 1e-12 * std::abs(closed3));
}

TEST_CASE("orthoglide kernel, single body (only the platform): Γ = J⁻ᵀ mP (a − g)",
          "[physics][orthoglide][single_body]") {
  std::mt19937 rng(1414u);
  double worst = 0.0;
  for (int set = 0; set < 3; ++set) {
    OrthoglideParams p = (set == 0 ? OrthoglideParams{} : perturbed_params(rng, 0.3)).without_friction();
    p.mc = p.mb = p.mrot = 0.0;
    for (int k = 0; k < 100; ++k) {
      OrthoglideState st;
      REQUIRE(random_state(rng, p, st));
      double G[3];
      REQUIRE(kernel_idm(st, p, G) == 0);
      const OrthoglideJacobians J = orthoglide_jacobians(st, p);
      const Vec3 Gc = J.J.transpose().inverse() * (p.mP * (st.a - file_gravity(p)));
      const double gc[3] = {Gc(0), Gc(1), Gc(2)};
      worst = std::max(worst, rel_dev3(G, gc));
    }
  }
  std::printf("[orthoglide single body] max rel dev vs J^-T mP (a - g): %.3e\n", worst);
  CHECK(worst < 1e-10);
}

TEST_CASE("orthoglide kernel, massless bars and platform: carriages and actuators only",
          "[physics][orthoglide][single_body]") {
  std::mt19937 rng(2236u);
  double worst = 0.0;
  for (int set = 0; set < 3; ++set) {
    OrthoglideParams p = set == 0 ? OrthoglideParams{} : perturbed_params(rng, 0.3);
    p.mb = p.mP = 0.0;
    p.fu = 0.0;
    for (int k = 0; k < 100; ++k) {
      OrthoglideState st;
      REQUIRE(random_state(rng, p, st));
      double G[3], Gc[3];
      REQUIRE(kernel_idm(st, p, G) == 0);
      for (int i = 0; i < 3; ++i)
        Gc[i] = (p.mc + p.mrot) * st.ddd[i] - p.mc * axis(i).dot(file_gravity(p)) + p.fv * st.dd[i] +
                p.fc * sign0(st.dd[i]);
      worst = std::max(worst, rel_dev3(G, Gc));
    }
  }
  std::printf("[orthoglide carriages only] max rel dev: %.3e\n", worst);
  CHECK(worst < 1e-10);
}
