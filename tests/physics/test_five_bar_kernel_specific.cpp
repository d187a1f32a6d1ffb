// What is specific to the generated five-bar kernel: the API shape of
// docs/kernel-api.md (sizes, Params fields and order, statuses, plane rule)
// and its singular states. The shared kernel-vs-reference comparison is
// table-driven (test_kernel_reference.cpp).
#include "kernel_access.hpp"
#include "physics_checks.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <random>
#include <type_traits>

using namespace kedyn_physics::five_bar;
namespace kk = kedyn::five_bar;

static_assert(kk::n_state == 12, "five-bar state: 4 directions x 3");
static_assert(kk::n_rate == 12, "five-bar rates: 4 directions x 3");
static_assert(kk::n_actuators == 2, "two actuated base revolutes");
static_assert(kk::n_params == 10, "ten parameters in robots/five_bar.yaml");
static_assert(static_cast<int>(kk::Status::ok) == 0 &&
                  static_cast<int>(kk::Status::leg_singular) == 1 &&
                  static_cast<int>(kk::Status::platform_singular) == 2,
              "Status values of docs/kernel-api.md");
static_assert(noexcept(kk::idm(nullptr, nullptr, nullptr, std::declval<const kk::Params&>(), nullptr)),
              "idm is noexcept");
static_assert(std::is_same<decltype(kedyn_five_bar_idm(nullptr, nullptr, nullptr, nullptr, nullptr)), int>::value,
              "C ABI returns int");

TEST_CASE("kernel Params: defaults and field order of the robot file", "[physics][five_bar][api]") {
  const kk::Params kp{};
  const FiveBarParams ref{};
  CHECK(kp.g0 == ref.g0);
  CHECK(kp.lp == ref.lp);
  CHECK(kp.la == ref.la);
  CHECK(kp.mp == ref.mp);
  CHECK(kp.ma == ref.ma);
  CHECK(kp.mE == ref.mE);
  CHECK(kp.Irot == ref.Irot);
  CHECK(kp.fv == ref.fv);
  CHECK(kp.fc == ref.fc);
  CHECK(kp.fp == ref.fp);
  // File order = declaration order (standard layout: offsets increase).
  static_assert(std::is_standard_layout<kk::Params>::value, "Params is a plain struct");
  CHECK(offsetof(kk::Params, g0) < offsetof(kk::Params, lp));
  CHECK(offsetof(kk::Params, lp) < offsetof(kk::Params, la));
  CHECK(offsetof(kk::Params, la) < offsetof(kk::Params, mp));
  CHECK(offsetof(kk::Params, mp) < offsetof(kk::Params, ma));
  CHECK(offsetof(kk::Params, ma) < offsetof(kk::Params, mE));
  CHECK(offsetof(kk::Params, mE) < offsetof(kk::Params, Irot));
  CHECK(offsetof(kk::Params, Irot) < offsetof(kk::Params, fv));
  CHECK(offsetof(kk::Params, fv) < offsetof(kk::Params, fc));
  CHECK(offsetof(kk::Params, fc) < offsetof(kk::Params, fp));
}

TEST_CASE("kernel does not read the out-of-plane components (plane: z)", "[physics][five_bar][api]") {
  std::mt19937 rng(5u);
  const kk::Params kp{};
  int differ = 0;
  for (int k = 0; k < 100; ++k) {
    FiveBarState st;
    REQUIRE(random_state(rng, FiveBarParams{}, st));
    double g0[2], g1[2];
    REQUIRE(kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g0) == kk::Status::ok);
    FiveBarState junk = st;
    for (int e = 0; e < 4; ++e) {
      junk.s[3 * e + 2] = uniform(rng, -0.5, 0.5);
      junk.sd[3 * e + 2] = uniform(rng, -5.0, 5.0);
      junk.sdd[3 * e + 2] = uniform(rng, -50.0, 50.0);
    }
    REQUIRE(kk::idm(junk.s.data(), junk.sd.data(), junk.sdd.data(), kp, g1) == kk::Status::ok);
    if (!(g0[0] == g1[0] && g0[1] == g1[1])) ++differ;
  }
  CHECK(differ == 0);
}

TEST_CASE("kernel at singular states: status and zero torques", "[physics][five_bar][status]") {
  const FiveBarParams p{};
  const kk::Params kp{};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Leg 1 stretched: x_a1 = x_p1, so κ1 = 0 exactly (leg singular, checked first).
  {
    std::mt19937 rng(1u);
    FiveBarState st;
    REQUIRE(random_state(rng, p, st));
    const double u[2] = {0.5, std::sqrt(0.75)};
    st.s[0] = st.s[3] = u[0];
    st.s[1] = st.s[4] = u[1];
    double g[2] = {nan, nan}, gc[2] = {nan, nan};
    CHECK(kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g) == kk::Status::leg_singular);
    CHECK(g[0] == 0.0);
    CHECK(g[1] == 0.0);
    CHECK(kedyn_five_bar_idm(st.s.data(), st.sd.data(), st.sdd.data(), nullptr, gc) == 1);
    CHECK(gc[0] == 0.0);
    CHECK(gc[1] == 0.0);
  }
  // Both distal bars along +y from a common elbow above the origin: x_a1 = x_a2
  // (parallel singularity), legs regular.
  {
    FiveBarState st;
    const double ay = std::sqrt(p.lp * p.lp - 0.01);
    st.s = {0.1 / p.lp, ay / p.lp, 0, 0, 1, 0, -0.1 / p.lp, ay / p.lp, 0, 0, 1, 0};
    double g[2] = {nan, nan}, gc[2] = {nan, nan};
    CHECK(kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g) == kk::Status::platform_singular);
    CHECK(g[0] == 0.0);
    CHECK(g[1] == 0.0);
    CHECK(kedyn_five_bar_idm(st.s.data(), st.sd.data(), st.sdd.data(), nullptr, gc) == 2);
    CHECK(gc[0] == 0.0);
    CHECK(gc[1] == 0.0);
  }
}
