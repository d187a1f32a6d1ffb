// Closed-form special cases of the generated Gough–Stewart kernel:
//  * at rest (ṡ = s̈ = 0) Γ equals the virtual-work strut forces
//    Kᵀ Γ = −Σ m Jᵀ g (friction present but inactive: sign(0) = 0);
//  (at rest without gravity, Γ = 0: test_static.cpp, one row per robot);
//  * one body (massless struts, no rotor): Kᵀ Γ = (−mP g, 0) at rest and,
//    without friction, Kᵀ Γ = (mP (a − g), I_w α + ω × I_w ω) in motion,
//    I_w = R I Rᵀ with the full (non-diagonal) platform inertia;
//  * a strut-only case: the platform massless, Γ from Kane's equations.
#include "gough_stewart_checks.hpp"
#include "gough_stewart_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::gough_stewart;

TEST_CASE("gough_stewart kernel at rest equals the virtual-work strut forces", "[physics][gough_stewart][static]") {
  std::mt19937 rng(161803u);
  double worst = 0.0;
  int n = 0;
  for (int set = 0; set < 4; ++set) {
    const GoughStewartParams p = set == 0 ? GoughStewartParams{} : perturbed_params(rng, 0.3);
    for (int k = 0; k < 100; ++k) {
      GoughStewartState st;
      REQUIRE(random_state(rng, st, 0.0, 0.0, 0.0, 0.0));
      double g[6];
      REQUIRE(kernel_idm(st, p, g) == 0);
      worst = std::max(worst, rel_dev6(g, static_force(st.pose, p)));
      ++n;
    }
  }
  GoughStewartState home;
  PoseMotion hm;
  hm.p = Vec3(home_p[0], home_p[1], home_p[2]);
  REQUIRE(inverse_kinematics(hm, home));
  double gh[6];
  REQUIRE(kernel_idm(home, GoughStewartParams{}, gh) == 0);
  const Vec6 Gh = static_force(hm, GoughStewartParams{});
  std::printf("[gough_stewart static] kernel vs virtual work: %d rest states, max rel dev %.3e; home: kernel (%.12f, %.12f, %.12f, %.12f, %.12f, %.12f) N, vw (%.12f ...) N\n",
              n, worst, gh[0], gh[1], gh[2], gh[3], gh[4], gh[5], Gh(0));
  CHECK(worst < 1e-10);
  for (int k = 0; k < 6; ++k) CHECK(std::abs(gh[k] - Gh(k)) <= 1e-10 * std::abs(Gh(k)));
  // Symmetric home (the platform inertia plays no role at rest): the mirror
  // pairs (1,2), (3,6), (4,5) are exact in the file's literals; the three-fold
  // symmetry only to the literals' 12 digits.
  CHECK(std::abs(gh[1] - gh[0]) < 1e-13 * std::abs(gh[0]));
  CHECK(std::abs(gh[5] - gh[2]) < 1e-13 * std::abs(gh[0]));
  CHECK(std::abs(gh[4] - gh[3]) < 1e-13 * std::abs(gh[0]));
  for (int k = 1; k < 6; ++k) CHECK(std::abs(gh[k] - gh[0]) < 1e-10 * std::abs(gh[0]));
}

TEST_CASE("gough_stewart kernel, single body (platform only): Newton–Euler through Kᵀ",
          "[physics][gough_stewart][single_body]") {
  std::mt19937 rng(1414u);
  double worst_static = 0.0, worst_dyn = 0.0;
  for (int set = 0; set < 3; ++set) {
    GoughStewartParams p = set == 0 ? GoughStewartParams{} : perturbed_params(rng, 0.3);
    p.mcyl = p.mrod = p.Icyl = p.Irod = p.mrot = 0.0;
    const GoughStewartParams pf = p.without_friction();
    const Vec3 g(0.0, 0.0, -p.g0);
    for (int k = 0; k < 100; ++k) {
      GoughStewartState st;
      REQUIRE(random_state(rng, st, 0.0, 0.0, 0.0, 0.0));
      double G[6];
      REQUIRE(kernel_idm(st, p, G) == 0);  // friction on, inactive at rest
      const TwistJacobians J = twist_jacobians(st.pose, p);
      Vec6 W;
      W << -p.mP * g, Vec3::Zero();
      worst_static = std::max(worst_static, rel_dev6(G, Vec6(J.K.transpose().fullPivLu().solve(W))));

      GoughStewartState mv;
      REQUIRE(random_state(rng, mv));
      double Gd[6];
      REQUIRE(kernel_idm(mv, pf, Gd) == 0);
      const PoseMotion& m = mv.pose;
      const Mat3 Iw = m.R * pf.I_body() * m.R.transpose();
      Vec6 Wd;
      Wd << pf.mP * (m.a - g), Iw * m.al + m.w.cross(Iw * m.w);
      const TwistJacobians Jd = twist_jacobians(m, pf);
      worst_dyn = std::max(worst_dyn, rel_dev6(Gd, Vec6(Jd.K.transpose().fullPivLu().solve(Wd))));
    }
  }
  std::printf("[gough_stewart single body] max rel dev: at rest %.3e, in motion (no friction) %.3e\n", worst_static,
              worst_dyn);
  CHECK(worst_static < 1e-10);
  CHECK(worst_dyn < 1e-10);
}

TEST_CASE("gough_stewart kernel, struts only (massless platform): Kane's equations",
          "[physics][gough_stewart][single_body]") {
  std::mt19937 rng(2024u);
  double worst = 0.0;
  for (int set = 0; set < 3; ++set) {
    GoughStewartParams p = set == 0 ? GoughStewartParams{} : perturbed_params(rng, 0.3);
    p.mP = p.Ixx = p.Iyy = p.Izz = p.Ixy = p.Ixz = p.Iyz = 0.0;
    for (int k = 0; k < 100; ++k) {
      GoughStewartState st;
      REQUIRE(random_state(rng, st));
      double G[6];
      REQUIRE(kernel_idm(st, p, G) == 0);
      worst = std::max(worst, rel_dev6(G, kane_idm(st.pose, p)));
    }
  }
  std::printf("[gough_stewart struts only] kernel vs Kane: max rel dev %.3e\n", worst);
  CHECK(worst < 1e-10);
}
