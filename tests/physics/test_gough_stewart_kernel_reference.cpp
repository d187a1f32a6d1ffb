// The generated Gough–Stewart kernel (C++ API and C ABI) against the
// hand-written reference of the same method, on random consistent states
// (translated and rotated poses, random twists and accelerations) with
// default, perturbed and friction-free parameters; plus the API shape of
// docs/kernel-api.md (sizes, Params fields and order, statuses).
#include "gough_stewart_checks.hpp"
#include "gough_stewart_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <random>
#include <type_traits>

using namespace kedyn_physics::gough_stewart;
namespace kk = kedyn::gough_stewart;

static_assert(kk::n_state == 36, "6 x (x, d) + platform p + R");
static_assert(kk::n_rate == 30, "6 x (x_dot, d_dot) + platform v + omega");
static_assert(kk::n_actuators == 6, "six actuated struts");
static_assert(kk::n_params == 19, "nineteen parameters in robots/gough_stewart.yaml");
static_assert(static_cast<int>(kk::Status::ok) == 0 && static_cast<int>(kk::Status::leg_singular) == 1 &&
                  static_cast<int>(kk::Status::platform_singular) == 2,
              "Status values of docs/kernel-api.md");
static_assert(noexcept(kk::idm(nullptr, nullptr, nullptr, std::declval<const kk::Params&>(), nullptr)),
              "idm is noexcept");
static_assert(std::is_same<decltype(kedyn_gough_stewart_idm(nullptr, nullptr, nullptr, nullptr, nullptr)), int>::value,
              "C ABI returns int");

namespace {

struct Deviation {
  double cpp = 0.0, c_array = 0.0, c_null = -1.0, c_vs_cpp = 0.0;  // c_null < 0: not measured
  int states = 0;
};

void compare_on_random_states(std::mt19937& rng, const GoughStewartParams& p, int n, bool defaults, Deviation& dev,
                              double scale = 1.0) {
  const kk::Params kp = kernel_params(p);
  double pa[n_params];
  p.to_array(pa);
  for (int k = 0; k < n; ++k) {
    GoughStewartState st;
    REQUIRE(random_state(rng, st, 0.5 * scale, 1.0 * scale, 5.0 * scale * scale, 10.0 * scale * scale));
    double ref[6], g_cpp[6], g_c[6];
    REQUIRE(reference_idm_state(st, p, ref) == 0);
    REQUIRE(kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g_cpp) == kk::Status::ok);
    REQUIRE(kedyn_gough_stewart_idm(st.s.data(), st.sd.data(), st.sdd.data(), pa, g_c) == 0);
    dev.cpp = std::max(dev.cpp, rel_dev6(g_cpp, ref));
    dev.c_array = std::max(dev.c_array, rel_dev6(g_c, ref));
    dev.c_vs_cpp = std::max(dev.c_vs_cpp, rel_dev6(g_c, g_cpp));
    if (defaults) {
      double g_null[6];
      REQUIRE(kedyn_gough_stewart_idm(st.s.data(), st.sd.data(), st.sdd.data(), nullptr, g_null) == 0);
      dev.c_null = std::max(std::max(dev.c_null, 0.0), rel_dev6(g_null, ref));
    }
    ++dev.states;
  }
}

void report(const char* label, const Deviation& d) {
  char cnull[32] = "n/a";
  if (d.c_null >= 0.0) std::snprintf(cnull, sizeof cnull, "%.3e", d.c_null);
  std::printf("[gough_stewart kernel-vs-ref] %-38s states=%d max rel dev vs reference: idm %.3e, C(params) %.3e, C(NULL) %s; C vs idm %.3e\n",
              label, d.states, d.cpp, d.c_array, cnull, d.c_vs_cpp);
}

}  // namespace

TEST_CASE("gough_stewart kernel Params: defaults and field order of the robot file", "[physics][gough_stewart][api]") {
  const kk::Params kp{};
  const GoughStewartParams ref{};
  double a[n_params];
  ref.to_array(a);
  static_assert(std::is_standard_layout<kk::Params>::value, "Params is a plain struct");
  static_assert(sizeof(kk::Params) == n_params * sizeof(double), "one double per parameter");
  // File order: the k-th double of Params is the k-th parameter of the file.
  const double* fields = reinterpret_cast<const double*>(&kp);
  for (int k = 0; k < n_params; ++k) {
    INFO("parameter " << k);
    CHECK(fields[k] == a[k]);
  }
  CHECK(kp.g0 == ref.g0);
  CHECK(kp.mcyl == ref.mcyl);
  CHECK(kp.ccyl == ref.ccyl);
  CHECK(kp.Icyl == ref.Icyl);
  CHECK(kp.mrod == ref.mrod);
  CHECK(kp.crod == ref.crod);
  CHECK(kp.Irod == ref.Irod);
  CHECK(kp.mP == ref.mP);
  CHECK(kp.Ixx == ref.Ixx);
  CHECK(kp.Iyy == ref.Iyy);
  CHECK(kp.Izz == ref.Izz);
  CHECK(kp.Ixy == ref.Ixy);
  CHECK(kp.Ixz == ref.Ixz);
  CHECK(kp.Iyz == ref.Iyz);
  CHECK(kp.mrot == ref.mrot);
  CHECK(kp.fv == ref.fv);
  CHECK(kp.fc == ref.fc);
  CHECK(kp.fu == ref.fu);
  CHECK(kp.ft == ref.ft);
  CHECK(offsetof(kk::Params, g0) == 0 * sizeof(double));
  CHECK(offsetof(kk::Params, mP) == 7 * sizeof(double));
  CHECK(offsetof(kk::Params, Iyz) == 13 * sizeof(double));
  CHECK(offsetof(kk::Params, ft) == 18 * sizeof(double));
}

TEST_CASE("gough_stewart kernel vs reference: default parameters", "[physics][gough_stewart][kernel]") {
  std::mt19937 rng(12345u);
  Deviation d;
  compare_on_random_states(rng, GoughStewartParams{}, 300, true, d);
  report("defaults", d);
  CHECK(d.states == 300);
  CHECK(d.cpp < 1e-10);
  CHECK(d.c_array < 1e-10);
  CHECK(d.c_null < 1e-10);
  CHECK(d.c_vs_cpp < 1e-12);
}

TEST_CASE("gough_stewart kernel vs reference: randomly perturbed parameters", "[physics][gough_stewart][kernel]") {
  std::mt19937 rng(777u);
  Deviation d;
  for (int set = 0; set < 10; ++set) compare_on_random_states(rng, perturbed_params(rng, 0.3), 30, false, d);
  report("perturbed params (10 sets)", d);
  CHECK(d.states == 300);
  CHECK(d.cpp < 1e-10);
  CHECK(d.c_array < 1e-10);
  CHECK(d.c_vs_cpp < 1e-12);
}

TEST_CASE("gough_stewart kernel vs reference: random zero-friction parameters", "[physics][gough_stewart][kernel]") {
  std::mt19937 rng(4242u);
  Deviation d;
  for (int set = 0; set < 10; ++set)
    compare_on_random_states(rng, perturbed_params(rng, 0.3).without_friction(), 30, false, d);
  report("zero friction (10 sets)", d);
  CHECK(d.states == 300);
  CHECK(d.cpp < 1e-10);
  CHECK(d.c_array < 1e-10);
}

TEST_CASE("gough_stewart kernel vs reference: large rates and accelerations", "[physics][gough_stewart][kernel]") {
  std::mt19937 rng(31337u);
  Deviation d;
  compare_on_random_states(rng, GoughStewartParams{}, 200, true, d, 5.0);
  report("|v|<=2.5 m/s, |w|<=5 rad/s, x25 acc", d);
  CHECK(d.states == 200);
  CHECK(d.cpp < 1e-10);
  CHECK(d.c_array < 1e-10);
  CHECK(d.c_null < 1e-10);
  CHECK(d.c_vs_cpp < 1e-12);
}
