// Static cases of the nacelle kernels (h4, quattro: one row each), against an
// independent statics computation that uses no dynamics at all:
//   Γ_i = ∂V/∂q_i = (J_fd⁻ᵀ ∇_X V_fd)_i,
// V the potential energy of the oracle's bodies (angles, rod end points), its
// gradient along the pose coordinates X = (p, ψ) and the joint Jacobian
// J_fd = ∂q/∂X both by 8th-order central differences of the oracle's inverse
// kinematics. At rest (ṡ = s̈ = 0) with friction on (inactive: sign(0) = 0),
// perturbed parameters, and one-body cases (only the parts, only the links,
// only the forearms have mass); at home the four torques are equal. (Without
// gravity Γ = 0: test_static.cpp, one row per robot.)
#include "nacelle_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace kedyn_physics::nacelle;

namespace {
constexpr double tol = 1e-8;  // relative; the differences are good to ~1e-10
}

TEMPLATE_TEST_CASE("nacelle kernel at rest equals the potential-energy statics", "[physics][nacelle][static]",
                   KEDYN_NACELLE_ROBOTS) {
  using K = TestType;
  std::mt19937 rng(8801u);
  const Desc d0 = K::desc();
  auto only = [&](int which) {
    Desc d = d0;
    d.mp = which == 0 ? d.mp : 0.0;
    d.ma = which == 1 ? d.ma : 0.0;
    d.mpart = which == 2 ? d.mpart : 0.0;
    d.mc = which == 3 ? d.mc : 0.0;
    d.mc2 = which == 3 ? d.mc2 : 0.0;
    return d;
  };
  const std::vector<std::pair<const char*, Desc>> sets = {
      {"file parameters", d0},      {"perturbed 1", perturbed(rng, d0)}, {"perturbed 2", perturbed(rng, d0)},
      {"only the arms", only(0)},   {"only the forearms", only(1)},       {"only the parts", only(2)},
      {"only the links", only(3)}};
  double worst_all = 0.0;
  for (const auto& [label, d] : sets) {
    double worst = 0.0;
    for (int k = 0; k < 30; ++k) {
      State st;
      REQUIRE(random_state(rng, d, st, 0.0, 0.0));
      Mat4 Jfd;
      Vec4 gV;
      REQUIRE(fd_statics(d, st, 1e-4, Jfd, gV));
      const Vec4 G = Jfd.transpose().partialPivLu().solve(gV);
      const double gfd[4] = {G(0), G(1), G(2), G(3)};
      double gk[4];
      REQUIRE(K::idm(st, d, gk) == 0);
      worst = std::max(worst, rel_dev(gk, gfd, 4));
    }
    std::printf("[nacelle %s static] %-18s kernel at rest vs dV/dq: max rel dev %.3e\n", K::name, label, worst);
    worst_all = std::max(worst_all, worst);
  }
  CHECK(worst_all <= tol);

  State home;
  REQUIRE(pose_state(d0, d0.home_p, d0.home_psi, home));
  double gh[4];
  REQUIRE(K::idm(home, d0, gh) == 0);
  std::printf("[nacelle %s static] home: Gamma = (%.15f, %.15f, %.15f, %.15f) N m\n", K::name, gh[0], gh[1], gh[2],
              gh[3]);
  for (int i = 1; i < 4; ++i) CHECK(std::abs(gh[i] - gh[0]) <= 1e-13 * std::abs(gh[0]));
  CHECK(gh[0] < 0.0);  // the arms are held up against gravity: q > 0 lowers them
}

