// What is specific to the generated 3-RRR kernel: the API shape of
// docs/kernel-api.md (sizes, layout offsets, Params fields and order,
// statuses), each parameter alone switched off, the power tests' trajectories
// and the singular states. The shared kernel-vs-reference comparison is
// table-driven (test_kernel_reference.cpp).
#include "rrr3_checks.hpp"
#include "rrr3_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <random>
#include <type_traits>

using namespace kedyn_physics::rrr3;
namespace kk = kedyn::rrr3;

static_assert(kk::n_state == 30, "rrr3 state: 6 directions x 3 + p (3) + R (9)");
static_assert(kk::n_rate == 24, "rrr3 rates: 6 directions x 3 + v (3) + omega (3)");
static_assert(kk::n_actuators == 3, "three actuated base revolutes");
static_assert(kk::n_params == 12, "twelve parameters in robots/rrr3.yaml");
static_assert(kk::layout::p1_x == off_p(0) && kk::layout::a1_x == off_a(0) &&
                  kk::layout::p2_x == off_p(1) && kk::layout::a2_x == off_a(1) &&
                  kk::layout::p3_x == off_p(2) && kk::layout::a3_x == off_a(2),
              "element offsets in file order");
static_assert(kk::layout::platform_p == off_pos && kk::layout::platform_R == off_R &&
                  kk::layout::platform_v == off_pos && kk::layout::platform_omega == off_omega,
              "platform offsets (docs/kernel-api.md)");
static_assert(static_cast<int>(kk::Status::ok) == 0 &&
                  static_cast<int>(kk::Status::leg_singular) == 1 &&
                  static_cast<int>(kk::Status::platform_singular) == 2,
              "Status values of docs/kernel-api.md");
static_assert(noexcept(kk::idm(nullptr, nullptr, nullptr, std::declval<const kk::Params&>(), nullptr)),
              "idm is noexcept");
static_assert(std::is_same<decltype(kedyn_rrr3_idm(nullptr, nullptr, nullptr, nullptr, nullptr)), int>::value,
              "C ABI returns int");

namespace {

struct Deviation {
  double cpp = 0.0, c_array = 0.0, c_null = -1.0, c_vs_cpp = 0.0;  // c_null < 0: not measured
  double max_gamma = 0.0;                                           // size of the torques [N m]
  int states = 0;
};

void compare_state(const RRR3State& st, const RRR3Params& p, bool defaults, Deviation& dev) {
  const kk::Params kp = kernel_params(p);
  double pa[n_params];
  p.to_array(pa);
  double ref[3], g_cpp[3], g_c[3];
  REQUIRE(reference_idm_state(st, p, ref) == 0);
  REQUIRE(kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g_cpp) == kk::Status::ok);
  REQUIRE(kedyn_rrr3_idm(st.s.data(), st.sd.data(), st.sdd.data(), pa, g_c) == 0);
  dev.cpp = std::max(dev.cpp, rel_dev3(g_cpp, ref));
  dev.c_array = std::max(dev.c_array, rel_dev3(g_c, ref));
  dev.c_vs_cpp = std::max(dev.c_vs_cpp, rel_dev3(g_c, g_cpp));
  dev.max_gamma = std::max({dev.max_gamma, std::abs(ref[0]), std::abs(ref[1]), std::abs(ref[2])});
  if (defaults) {
    double g_null[3];
    REQUIRE(kedyn_rrr3_idm(st.s.data(), st.sd.data(), st.sdd.data(), nullptr, g_null) == 0);
    dev.c_null = std::max(std::max(dev.c_null, 0.0), rel_dev3(g_null, ref));
  }
  ++dev.states;
}

void compare_on_random_states(std::mt19937& rng, const RRR3Params& p, int n, bool defaults, Deviation& dev,
                              double vmax = 1.0, double amax = 10.0) {
  for (int k = 0; k < n; ++k) {
    RRR3State st;
    REQUIRE(random_state(rng, p, st, vmax, amax));
    compare_state(st, p, defaults, dev);
  }
}

void report(const char* label, const Deviation& d) {
  char cnull[32] = "n/a";
  if (d.c_null >= 0.0) std::snprintf(cnull, sizeof cnull, "%.3e", d.c_null);
  std::printf("[rrr3 kernel-vs-ref] %-34s states=%d max|G|=%.3e, max rel dev vs reference: idm %.3e, "
              "C(params) %.3e, C(NULL) %s; C vs idm %.3e\n",
              label, d.states, d.max_gamma, d.cpp, d.c_array, cnull, d.c_vs_cpp);
}

}  // namespace

TEST_CASE("rrr3 kernel Params: defaults and field order of the robot file", "[physics][rrr3][api]") {
  const kk::Params kp{};
  const RRR3Params ref{};
  CHECK(kp.g0 == ref.g0);
  CHECK(kp.lp == ref.lp);
  CHECK(kp.la == ref.la);
  CHECK(kp.mp == ref.mp);
  CHECK(kp.ma == ref.ma);
  CHECK(kp.mP == ref.mP);
  CHECK(kp.IP == ref.IP);
  CHECK(kp.Irot == ref.Irot);
  CHECK(kp.fv == ref.fv);
  CHECK(kp.fc == ref.fc);
  CHECK(kp.fe == ref.fe);
  CHECK(kp.ft == ref.ft);
  static_assert(std::is_standard_layout<kk::Params>::value, "Params is a plain struct");
  static_assert(sizeof(kk::Params) == n_params * sizeof(double), "one double per parameter");
  CHECK(offsetof(kk::Params, g0) == 0 * sizeof(double));
  CHECK(offsetof(kk::Params, lp) == 1 * sizeof(double));
  CHECK(offsetof(kk::Params, la) == 2 * sizeof(double));
  CHECK(offsetof(kk::Params, mp) == 3 * sizeof(double));
  CHECK(offsetof(kk::Params, ma) == 4 * sizeof(double));
  CHECK(offsetof(kk::Params, mP) == 5 * sizeof(double));
  CHECK(offsetof(kk::Params, IP) == 6 * sizeof(double));
  CHECK(offsetof(kk::Params, Irot) == 7 * sizeof(double));
  CHECK(offsetof(kk::Params, fv) == 8 * sizeof(double));
  CHECK(offsetof(kk::Params, fc) == 9 * sizeof(double));
  CHECK(offsetof(kk::Params, fe) == 10 * sizeof(double));
  CHECK(offsetof(kk::Params, ft) == 11 * sizeof(double));
}

TEST_CASE("rrr3 kernel vs reference: each parameter alone switched off", "[physics][rrr3][kernel]") {
  // Zeroing one parameter at a time isolates the term it scales (a wrong
  // term cancelling against another would show here).
  std::mt19937 rng(606u);
  Deviation d;
  const char* names[n_params] = {"g0", "lp", "la", "mp", "ma", "mP", "IP", "Irot", "fv", "fc", "fe", "ft"};
  for (int k = 0; k < n_params; ++k) {
    if (k == 1 || k == 2) continue;  // lengths: the robot degenerates
    double a[n_params];
    RRR3Params{}.to_array(a);
    a[k] = 0.0;
    const RRR3Params p = RRR3Params::from_array(a);
    Deviation dk;
    compare_on_random_states(rng, p, 20, false, dk);
    INFO("parameter " << names[k] << " = 0");
    CHECK(dk.cpp < 1e-10);
    d.cpp = std::max(d.cpp, dk.cpp);
    d.c_array = std::max(d.c_array, dk.c_array);
    d.c_vs_cpp = std::max(d.c_vs_cpp, dk.c_vs_cpp);
    d.max_gamma = std::max(d.max_gamma, dk.max_gamma);
    d.states += dk.states;
  }
  report("one parameter zeroed (10 x 20)", d);
  CHECK(d.cpp < 1e-10);
}

TEST_CASE("rrr3 kernel vs reference: along the trajectories of the power tests", "[physics][rrr3][kernel]") {
  Deviation d;
  const PlatformTrajectory trajs[] = {PlatformTrajectory{}, PlatformTrajectory{}.scaled_speed(4.0)};
  for (const PlatformTrajectory& traj : trajs) {
    for (int k = 0; k < 100; ++k) {
      RRR3State st;
      REQUIRE(traj.state(traj.period() * (k + 0.5) / 100.0, RRR3Params{}, st));
      compare_state(st, RRR3Params{}, true, d);
    }
  }
  report("trajectories x1, x4", d);
  CHECK(d.cpp < 1e-10);
  CHECK(d.c_null < 1e-10);
}

TEST_CASE("rrr3 kernel at singular states: status and zero torques", "[physics][rrr3][status]") {
  const RRR3Params p{};
  const kk::Params kp{};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::mt19937 rng(1u);
  // Leg 2 stretched: x_a2 = x_p2, so κ2 = 0 exactly (leg singular, checked first).
  {
    RRR3State st;
    REQUIRE(random_state(rng, p, st));
    for (int c = 0; c < 3; ++c) st.s[off_a(1) + c] = st.s[off_p(1) + c];
    double g[3] = {nan, nan, nan}, gc[3] = {nan, nan, nan}, gr[3];
    REQUIRE(reference_idm_state(st, p, gr) == 1);
    CHECK(kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g) == kk::Status::leg_singular);
    CHECK((g[0] == 0.0 && g[1] == 0.0 && g[2] == 0.0));
    CHECK(kedyn_rrr3_idm(st.s.data(), st.sd.data(), st.sdd.data(), nullptr, gc) == 1);
    CHECK((gc[0] == 0.0 && gc[1] == 0.0 && gc[2] == 0.0));
  }
  // All distal bars radial (lines through the platform centre): parallel
  // singularity (no moment about z), legs regular.
  {
    RRR3State st;
    REQUIRE(random_state(rng, p, st));
    const Mat2 R = rot2(st.phi);
    for (int i = 0; i < 3; ++i) {
      const Vec2 ra = (R * attach(i)).normalized();
      const Vec2 rp = perp(ra);
      st.s[off_a(i)] = ra.x(); st.s[off_a(i) + 1] = ra.y();
      st.s[off_p(i)] = rp.x(); st.s[off_p(i) + 1] = rp.y();
    }
    double g[3] = {nan, nan, nan}, gc[3] = {nan, nan, nan}, gr[3];
    REQUIRE(reference_idm_state(st, p, gr) == 2);
    CHECK(kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g) == kk::Status::platform_singular);
    CHECK((g[0] == 0.0 && g[1] == 0.0 && g[2] == 0.0));
    CHECK(kedyn_rrr3_idm(st.s.data(), st.sd.data(), st.sdd.data(), nullptr, gc) == 2);
    CHECK((gc[0] == 0.0 && gc[1] == 0.0 && gc[2] == 0.0));
  }
}
