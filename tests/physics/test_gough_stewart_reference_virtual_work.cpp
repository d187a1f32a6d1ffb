// Proves the Gough–Stewart oracle before it judges the kernel (part 2): the
// hand-written reference of the paper's method (redundant element basis,
// projection on x, 6×6 LU) agrees with Kane's equations in the platform twist
// (Jacobians of every body, Γ = K⁻ᵀ Q), statically and dynamically. Links
// only Eigen and Catch2.
#include "gough_stewart_checks.hpp"
#include "gough_stewart_model.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::gough_stewart;

namespace {

int ref_idm(const GoughStewartState& x, const GoughStewartParams& p, double gamma[6]) {
  return reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, gamma);
}

}  // namespace

TEST_CASE("gough_stewart reference vs virtual work: static strut forces at rest",
          "[physics][gough_stewart][static]") {
  std::mt19937 rng(7u);
  double worst = 0.0;
  for (int pset = 0; pset < 3; ++pset) {
    const GoughStewartParams p = pset == 0 ? GoughStewartParams{} : perturbed_params(rng, 0.3);
    for (int n = 0; n < 100; ++n) {
      GoughStewartState st;
      REQUIRE(random_state(rng, st, 0.0, 0.0, 0.0, 0.0));
      for (double v : st.sd) REQUIRE(v == 0.0);
      for (double v : st.sdd) REQUIRE(v == 0.0);
      double gamma[6];
      REQUIRE(ref_idm(st, p, gamma) == 0);
      worst = std::max(worst, rel_dev6(gamma, static_force(st.pose, p)));
    }
  }
  GoughStewartState home;
  PoseMotion hm;
  hm.p = Vec3(home_p[0], home_p[1], home_p[2]);
  REQUIRE(inverse_kinematics(hm, home));
  double gh[6];
  REQUIRE(ref_idm(home, GoughStewartParams{}, gh) == 0);
  const Vec6 Gh = static_force(hm, GoughStewartParams{});
  std::printf("[gough_stewart static] ref vs virtual work: max rel dev %.3e; home: ref (%.12f, %.12f, %.12f, %.12f, %.12f, %.12f) N, vw %.12f N\n",
              worst, gh[0], gh[1], gh[2], gh[3], gh[4], gh[5], Gh(0));
  CHECK(worst < 1e-12);
  // Symmetric home (the platform inertia plays no role at rest): the mirror
  // pairs (1,2), (3,6), (4,5) are exact in the file's literals; the three-fold
  // symmetry only to the literals' 12 digits.
  CHECK(std::abs(gh[1] - gh[0]) < 1e-13 * std::abs(gh[0]));
  CHECK(std::abs(gh[5] - gh[2]) < 1e-13 * std::abs(gh[0]));
  CHECK(std::abs(gh[4] - gh[3]) < 1e-13 * std::abs(gh[0]));
  for (int k = 1; k < 6; ++k) CHECK(std::abs(gh[k] - gh[0]) < 1e-10 * std::abs(gh[0]));
}

TEST_CASE("gough_stewart reference vs virtual work: full dynamics on random states",
          "[physics][gough_stewart][dynamics]") {
  std::mt19937 rng(99u);
  double worst = 0.0;
  for (int pset = 0; pset < 4; ++pset) {
    GoughStewartParams p = pset == 0 ? GoughStewartParams{} : perturbed_params(rng, 0.3);
    if (pset == 3) p = p.without_friction();
    for (int n = 0; n < 100; ++n) {
      GoughStewartState st;
      REQUIRE(random_state(rng, st));
      double gamma[6];
      REQUIRE(ref_idm(st, p, gamma) == 0);
      worst = std::max(worst, rel_dev6(gamma, kane_idm(st.pose, p)));
    }
  }
  std::printf("[gough_stewart dynamics] ref vs Kane (twist coordinates): max rel dev %.3e over 400 states\n", worst);
  CHECK(worst < 1e-11);
}
