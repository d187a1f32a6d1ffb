// Closed-form special cases of the generated 3-RRR kernel:
//  * at rest (ṡ = s̈ = 0) Γ equals the virtual-work static torque
//    Γ = −Jq⁻ᵀ Σ J_Sᵀ m g, which is 0 for the file's gravity (0, 0, −g0)
//    normal to the plane (friction present but inactive: sign(0) = 0);
//  * one body (only the platform has mass and inertia, no friction):
//    Γ = Jq⁻ᵀ (mP a, IP α), Jq: Ẋ = (v, φ̇) ↦ q̇ (Jacobian of the actuator rates);
//  * massless links, actuators only: Γ_i = Irot q̈_i + fv q̇_i + fc sign q̇_i.
#include "rrr3_checks.hpp"
#include "rrr3_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::rrr3;

TEST_CASE("rrr3 kernel at rest equals the virtual-work static torque (zero: gravity normal to the plane)",
          "[physics][rrr3][static]") {
  std::mt19937 rng(161803u);
  double worst = 0.0, worst_vw = 0.0;
  int n = 0;
  for (int set = 0; set < 4; ++set) {
    const RRR3Params p = set == 0 ? RRR3Params{} : perturbed_params(rng, 0.3);
    for (int k = 0; k < 100; ++k) {
      RRR3State st;
      REQUIRE(random_state(rng, p, st, 0.0, 0.0));
      double g[3];
      REQUIRE(kernel_idm(st, p, g) == 0);
      const Vec3 G = static_torque(st, p, file_gravity(p));
      worst = std::max({worst, std::abs(g[0] - G(0)), std::abs(g[1] - G(1)), std::abs(g[2] - G(2))});
      worst_vw = std::max(worst_vw, G.cwiseAbs().maxCoeff());
      ++n;
    }
  }
  RRR3State home;
  REQUIRE(inverse_kinematics(Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), 0.0, 0.0, 0.0, RRR3Params{}, home));
  double gh[3];
  REQUIRE(kernel_idm(home, RRR3Params{}, gh) == 0);
  std::printf("[rrr3 static] kernel at rest: %d states, max |Γ_kernel − Γ_vw| %.3e N m (|Γ_vw| <= %.3e); "
              "home: kernel (%.3e, %.3e, %.3e) N m\n",
              n, worst, worst_vw, gh[0], gh[1], gh[2]);
  CHECK(worst_vw == 0.0);
  CHECK(worst < 1e-15);
  CHECK(std::max({std::abs(gh[0]), std::abs(gh[1]), std::abs(gh[2])}) < 1e-15);
}

TEST_CASE("rrr3 kernel, single body (only the platform): Γ = Jq⁻ᵀ (mP a, IP α)",
          "[physics][rrr3][single_body]") {
  std::mt19937 rng(1414u);
  double worst = 0.0, worst_rest = 0.0;
  for (int set = 0; set < 3; ++set) {
    RRR3Params p = (set == 0 ? RRR3Params{} : perturbed_params(rng, 0.3)).without_friction().without_rotor();
    p.mp = p.ma = 0.0;  // bar inertias m l²/12 vanish with the masses
    for (int k = 0; k < 100; ++k) {
      RRR3State st;
      REQUIRE(random_state(rng, p, st));
      double G[3];
      REQUIRE(kernel_idm(st, p, G) == 0);
      const RRR3Jacobians J = rrr3_jacobians(st, p);
      const Vec3 W(p.mP * st.a.x(), p.mP * st.a.y(), p.IP * st.wd);
      const Vec3 Gc = J.Jq.transpose().inverse() * W;
      const double gc[3] = {Gc(0), Gc(1), Gc(2)};
      worst = std::max(worst, rel_dev3(G, gc));

      // Same body in uniform motion (v, ω ≠ 0, a = α = 0): Γ = 0 (no velocity
      // term for a planar rigid body in the coordinates (x, y, φ)).
      RRR3State mv;
      REQUIRE(inverse_kinematics(st.p, st.v, Vec2::Zero(), st.phi, st.w, 0.0, p, mv));
      double Gm[3];
      REQUIRE(kernel_idm(mv, p, Gm) == 0);
      worst_rest = std::max({worst_rest, std::abs(Gm[0]), std::abs(Gm[1]), std::abs(Gm[2])});
    }
  }
  std::printf("[rrr3 single body] max rel dev vs Jq^-T (mP a, IP alpha): %.3e; uniform motion: max |Γ| %.3e N m\n",
              worst, worst_rest);
  CHECK(worst < 1e-10);
  CHECK(worst_rest < 1e-12);
}

TEST_CASE("rrr3 kernel, massless links: Γ_i = Irot q̈_i + fv q̇_i + fc sign q̇_i", "[physics][rrr3][single_body]") {
  std::mt19937 rng(2236u);
  double worst = 0.0;
  for (int set = 0; set < 3; ++set) {
    RRR3Params p = set == 0 ? RRR3Params{} : perturbed_params(rng, 0.3);
    p.mp = p.ma = p.mP = p.IP = 0.0;
    p.fe = p.ft = 0.0;
    for (int k = 0; k < 100; ++k) {
      RRR3State st;
      REQUIRE(random_state(rng, p, st));
      double G[3], Gc[3];
      REQUIRE(kernel_idm(st, p, G) == 0);
      for (int i = 0; i < 3; ++i) Gc[i] = p.Irot * st.qdd[i] + p.fv * st.qd[i] + p.fc * sign0(st.qd[i]);
      worst = std::max(worst, rel_dev3(G, Gc));
    }
  }
  std::printf("[rrr3 actuators only] max rel dev: %.3e\n", worst);
  CHECK(worst < 1e-10);
}
