// What is specific to the generated Orthoglide kernel: the API shape of
// docs/kernel-api.md (sizes, layout offsets, Params fields and order,
// statuses), each parameter alone switched off, the power tests' trajectories
// and the singular states. The shared kernel-vs-reference comparison is
// table-driven (test_kernel_reference.cpp).
#include "orthoglide_checks.hpp"
#include "orthoglide_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <random>
#include <type_traits>

using namespace kedyn_physics::orthoglide;
namespace kk = kedyn::orthoglide;

static_assert(kk::n_state == 15, "orthoglide state: 3 x (d + x) + p");
static_assert(kk::n_rate == 15, "orthoglide rates: 3 x (d_dot + x_dot) + v");
static_assert(kk::n_actuators == 3, "three actuated sliders");
static_assert(kk::n_params == 9, "nine parameters in robots/orthoglide.yaml");
static_assert(kk::layout::s1_d == off_d(0) && kk::layout::b1_x == off_x(0) && kk::layout::s2_d == off_d(1) &&
                  kk::layout::b2_x == off_x(1) && kk::layout::s3_d == off_d(2) && kk::layout::b3_x == off_x(2) &&
                  kk::layout::platform_p == off_pos,
              "state offsets in file order");
static_assert(kk::layout::s1_d_dot == off_d(0) && kk::layout::b1_x_dot == off_x(0) &&
                  kk::layout::s2_d_dot == off_d(1) && kk::layout::b2_x_dot == off_x(1) &&
                  kk::layout::s3_d_dot == off_d(2) && kk::layout::b3_x_dot == off_x(2) &&
                  kk::layout::platform_v == off_pos,
              "rate offsets in file order");
static_assert(static_cast<int>(kk::Status::ok) == 0 &&
                  static_cast<int>(kk::Status::leg_singular) == 1 &&
                  static_cast<int>(kk::Status::platform_singular) == 2,
              "Status values of docs/kernel-api.md");
static_assert(noexcept(kk::idm(nullptr, nullptr, nullptr, std::declval<const kk::Params&>(), nullptr)),
              "idm is noexcept");
static_assert(std::is_same<decltype(kedyn_orthoglide_idm(nullptr, nullptr, nullptr, nullptr, nullptr)), int>::value,
              "C ABI returns int");

namespace {

struct Deviation {
  double cpp = 0.0, c_array = 0.0, c_null = -1.0, c_vs_cpp = 0.0;  // c_null < 0: not measured
  double max_gamma = 0.0;                                           // size of the forces [N]
  int states = 0;
};

void compare_state(const OrthoglideState& st, const OrthoglideParams& p, bool defaults, Deviation& dev) {
  const kk::Params kp = kernel_params(p);
  double pa[n_params];
  p.to_array(pa);
  double ref[3], g_cpp[3], g_c[3];
  REQUIRE(reference_idm_state(st, p, ref) == 0);
  REQUIRE(kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g_cpp) == kk::Status::ok);
  REQUIRE(kedyn_orthoglide_idm(st.s.data(), st.sd.data(), st.sdd.data(), pa, g_c) == 0);
  dev.cpp = std::max(dev.cpp, rel_dev3(g_cpp, ref));
  dev.c_array = std::max(dev.c_array, rel_dev3(g_c, ref));
  dev.c_vs_cpp = std::max(dev.c_vs_cpp, rel_dev3(g_c, g_cpp));
  dev.max_gamma = std::max({dev.max_gamma, std::abs(ref[0]), std::abs(ref[1]), std::abs(ref[2])});
  if (defaults) {
    double g_null[3];
    REQUIRE(kedyn_orthoglide_idm(st.s.data(), st.sd.data(), st.sdd.data(), nullptr, g_null) == 0);
    dev.c_null = std::max(std::max(dev.c_null, 0.0), rel_dev3(g_null, ref));
  }
  ++dev.states;
}

void compare_on_random_states(std::mt19937& rng, const OrthoglideParams& p, int n, bool defaults, Deviation& dev,
                              double vmax = 1.0, double amax = 10.0) {
  for (int k = 0; k < n; ++k) {
    OrthoglideState st;
    REQUIRE(random_state(rng, p, st, vmax, amax));
    compare_state(st, p, defaults, dev);
  }
}

void report(const char* label, const Deviation& d) {
  char cnull[32] = "n/a";
  if (d.c_null >= 0.0) std::snprintf(cnull, sizeof cnull, "%.3e", d.c_null);
  std::printf("[orthoglide kernel-vs-ref] %-34s states=%d max|G|=%.3e, max rel dev vs reference: idm %.3e, "
              "C(params) %.3e, C(NULL) %s; C vs idm %.3e\n",
              label, d.states, d.max_gamma, d.cpp, d.c_array, cnull, d.c_vs_cpp);
}

}  // namespace

TEST_CASE("orthoglide kernel Params: defaults and field order of the robot file", "[physics][orthoglide][api]") {
  const kk::Params kp{};
  const OrthoglideParams ref{};
  CHECK(kp.g0 == ref.g0);
  CHECK(kp.L == ref.L);
  CHECK(kp.mc == ref.mc);
  CHECK(kp.mb == ref.mb);
  CHECK(kp.mP == ref.mP);
  CHECK(kp.mrot == ref.mrot);
  CHECK(kp.fv == ref.fv);
  CHECK(kp.fc == ref.fc);
  CHECK(kp.fu == ref.fu);
  static_assert(std::is_standard_layout<kk::Params>::value, "Params is a plain struct");
  static_assert(sizeof(kk::Params) == n_params * sizeof(double), "one double per parameter");
  CHECK(offsetof(kk::Params, g0) == 0 * sizeof(double));
  CHECK(offsetof(kk::Params, L) == 1 * sizeof(double));
  CHECK(offsetof(kk::Params, mc) == 2 * sizeof(double));
  CHECK(offsetof(kk::Params, mb) == 3 * sizeof(double));
  CHECK(offsetof(kk::Params, mP) == 4 * sizeof(double));
  CHECK(offsetof(kk::Params, mrot) == 5 * sizeof(double));
  CHECK(offsetof(kk::Params, fv) == 6 * sizeof(double));
  CHECK(offsetof(kk::Params, fc) == 7 * sizeof(double));
  CHECK(offsetof(kk::Params, fu) == 8 * sizeof(double));
}

TEST_CASE("orthoglide kernel vs reference: each parameter alone switched off", "[physics][orthoglide][kernel]") {
  std::mt19937 rng(606u);
  Deviation d;
  const char* names[n_params] = {"g0", "L", "mc", "mb", "mP", "mrot", "fv", "fc", "fu"};
  for (int k = 0; k < n_params; ++k) {
    if (k == 1) continue;  // the bar length: the robot degenerates
    double a[n_params];
    OrthoglideParams{}.to_array(a);
    a[k] = 0.0;
    const OrthoglideParams p = OrthoglideParams::from_array(a);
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
  report("one parameter zeroed (8 x 20)", d);
  CHECK(d.cpp < 1e-10);
}

TEST_CASE("orthoglide kernel vs reference: along the trajectories of the power tests",
          "[physics][orthoglide][kernel]") {
  Deviation d;
  const PlatformTrajectory trajs[] = {PlatformTrajectory{}, PlatformTrajectory{}.scaled_speed(4.0)};
  for (const PlatformTrajectory& traj : trajs) {
    for (int k = 0; k < 100; ++k) {
      OrthoglideState st;
      REQUIRE(traj.state(traj.period() * (k + 0.5) / 100.0, OrthoglideParams{}, st));
      compare_state(st, OrthoglideParams{}, true, d);
    }
  }
  report("trajectories x1, x4", d);
  CHECK(d.cpp < 1e-10);
  CHECK(d.c_null < 1e-10);
}

TEST_CASE("orthoglide kernel at singular states: status and zero forces", "[physics][orthoglide][status]") {
  const OrthoglideParams p{};
  const kk::Params kp{};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::mt19937 rng(1u);
  // Bar 1 perpendicular to its axis: κ1 = 0 exactly (leg singular, checked first).
  {
    OrthoglideState st;
    REQUIRE(random_state(rng, p, st));
    st.s[off_x(0)] = 0.0; st.s[off_x(0) + 1] = 1.0; st.s[off_x(0) + 2] = 0.0;
    double g[3] = {nan, nan, nan}, gc[3] = {nan, nan, nan}, gr[3];
    REQUIRE(reference_idm_state(st, p, gr) == 1);
    CHECK(kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g) == kk::Status::leg_singular);
    CHECK((g[0] == 0.0 && g[1] == 0.0 && g[2] == 0.0));
    CHECK(kedyn_orthoglide_idm(st.s.data(), st.sd.data(), st.sdd.data(), nullptr, gc) == 1);
    CHECK((gc[0] == 0.0 && gc[1] == 0.0 && gc[2] == 0.0));
  }
  // Three coplanar bars (plane normal (0, 1, 1)), legs regular: parallel singularity.
  {
    OrthoglideState st;
    REQUIRE(random_state(rng, p, st));
    const double r2 = std::sqrt(0.5), r3 = std::sqrt(1.0 / 3.0);
    const double xs[3][3] = {{1.0, 0.0, 0.0}, {0.0, r2, -r2}, {r3, r3, -r3}};
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) st.s[off_x(i) + c] = xs[i][c];
    double g[3] = {nan, nan, nan}, gc[3] = {nan, nan, nan}, gr[3];
    REQUIRE(reference_idm_state(st, p, gr) == 2);
    CHECK(kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g) == kk::Status::platform_singular);
    CHECK((g[0] == 0.0 && g[1] == 0.0 && g[2] == 0.0));
    CHECK(kedyn_orthoglide_idm(st.s.data(), st.sd.data(), st.sdd.data(), nullptr, gc) == 2);
    CHECK((gc[0] == 0.0 && gc[1] == 0.0 && gc[2] == 0.0));
  }
}
