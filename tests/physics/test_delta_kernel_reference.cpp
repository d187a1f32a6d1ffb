// The generated Delta kernel (C++ API and C ABI) against the hand-written
// reference of the same method, on random consistent states with default,
// perturbed and friction-free parameters; plus the API shape of docs/kernel-api.md
// (sizes, Params fields and order, statuses).
#include "delta_checks.hpp"
#include "delta_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <random>
#include <type_traits>

using namespace kedyn_physics::delta;
namespace kk = kedyn::delta;

static_assert(kk::n_state == 21, "delta state: 6 directions x 3 + platform p");
static_assert(kk::n_rate == 21, "delta rates: 6 direction rates x 3 + platform v");
static_assert(kk::n_actuators == 3, "three actuated base revolutes");
static_assert(kk::n_params == 10, "ten parameters in robots/delta.yaml");
static_assert(static_cast<int>(kk::Status::ok) == 0 && static_cast<int>(kk::Status::leg_singular) == 1 &&
                  static_cast<int>(kk::Status::platform_singular) == 2,
              "Status values of docs/kernel-api.md");
static_assert(noexcept(kk::idm(nullptr, nullptr, nullptr, std::declval<const kk::Params&>(), nullptr)),
              "idm is noexcept");
static_assert(std::is_same<decltype(kedyn_delta_idm(nullptr, nullptr, nullptr, nullptr, nullptr)), int>::value,
              "C ABI returns int");

namespace {

struct Deviation {
  double cpp = 0.0, c_array = 0.0, c_null = -1.0, c_vs_cpp = 0.0;  // c_null < 0: not measured
  int states = 0;
};

void compare_on_random_states(std::mt19937& rng, const DeltaParams& p, int n, bool defaults, Deviation& dev,
                              double vmax = 1.0, double amax = 10.0) {
  const kk::Params kp = kernel_params(p);
  double pa[n_params];
  p.to_array(pa);
  for (int k = 0; k < n; ++k) {
    DeltaState st;
    REQUIRE(random_state(rng, p, st, vmax, amax));
    double ref[3], g_cpp[3], g_c[3];
    REQUIRE(reference_idm_state(st, p, ref) == 0);
    REQUIRE(kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g_cpp) == kk::Status::ok);
    REQUIRE(kedyn_delta_idm(st.s.data(), st.sd.data(), st.sdd.data(), pa, g_c) == 0);
    dev.cpp = std::max(dev.cpp, rel_dev3(g_cpp, ref));
    dev.c_array = std::max(dev.c_array, rel_dev3(g_c, ref));
    dev.c_vs_cpp = std::max(dev.c_vs_cpp, rel_dev3(g_c, g_cpp));
    if (defaults) {
      double g_null[3];
      REQUIRE(kedyn_delta_idm(st.s.data(), st.sd.data(), st.sdd.data(), nullptr, g_null) == 0);
      dev.c_null = std::max(std::max(dev.c_null, 0.0), rel_dev3(g_null, ref));
    }
    ++dev.states;
  }
}

void report(const char* label, const Deviation& d) {
  char cnull[32] = "n/a";
  if (d.c_null >= 0.0) std::snprintf(cnull, sizeof cnull, "%.3e", d.c_null);
  std::printf("[delta kernel-vs-ref] %-34s states=%d max rel dev vs reference: idm %.3e, C(params) %.3e, C(NULL) %s; C vs idm %.3e\n",
              label, d.states, d.cpp, d.c_array, cnull, d.c_vs_cpp);
}

}  // namespace

TEST_CASE("delta kernel Params: defaults and field order of the robot file", "[physics][delta][api]") {
  const kk::Params kp{};
  const DeltaParams ref{};
  CHECK(kp.g0 == ref.g0);
  CHECK(kp.lp == ref.lp);
  CHECK(kp.la == ref.la);
  CHECK(kp.mp == ref.mp);
  CHECK(kp.ma == ref.ma);
  CHECK(kp.mP == ref.mP);
  CHECK(kp.Irot == ref.Irot);
  CHECK(kp.fv == ref.fv);
  CHECK(kp.fc == ref.fc);
  CHECK(kp.fs == ref.fs);
  static_assert(std::is_standard_layout<kk::Params>::value, "Params is a plain struct");
  static_assert(sizeof(kk::Params) == n_params * sizeof(double), "one double per parameter");
  CHECK(offsetof(kk::Params, g0) == 0 * sizeof(double));
  CHECK(offsetof(kk::Params, lp) == 1 * sizeof(double));
  CHECK(offsetof(kk::Params, la) == 2 * sizeof(double));
  CHECK(offsetof(kk::Params, mp) == 3 * sizeof(double));
  CHECK(offsetof(kk::Params, ma) == 4 * sizeof(double));
  CHECK(offsetof(kk::Params, mP) == 5 * sizeof(double));
  CHECK(offsetof(kk::Params, Irot) == 6 * sizeof(double));
  CHECK(offsetof(kk::Params, fv) == 7 * sizeof(double));
  CHECK(offsetof(kk::Params, fc) == 8 * sizeof(double));
  CHECK(offsetof(kk::Params, fs) == 9 * sizeof(double));
}

TEST_CASE("delta kernel vs reference: default parameters", "[physics][delta][kernel]") {
  std::mt19937 rng(12345u);
  Deviation d;
  compare_on_random_states(rng, DeltaParams{}, 300, true, d);
  report("defaults", d);
  CHECK(d.states == 300);
  CHECK(d.cpp < 1e-10);
  CHECK(d.c_array < 1e-10);
  CHECK(d.c_null < 1e-10);
  CHECK(d.c_vs_cpp < 1e-12);
}

TEST_CASE("delta kernel vs reference: randomly perturbed parameters", "[physics][delta][kernel]") {
  std::mt19937 rng(777u);
  Deviation d;
  for (int set = 0; set < 10; ++set) compare_on_random_states(rng, perturbed_params(rng, 0.3), 30, false, d);
  report("perturbed params (10 sets)", d);
  CHECK(d.states == 300);
  CHECK(d.cpp < 1e-10);
  CHECK(d.c_array < 1e-10);
  CHECK(d.c_vs_cpp < 1e-12);
}

TEST_CASE("delta kernel vs reference: random zero-friction parameters", "[physics][delta][kernel]") {
  std::mt19937 rng(4242u);
  Deviation d;
  for (int set = 0; set < 10; ++set)
    compare_on_random_states(rng, perturbed_params(rng, 0.3).without_friction(), 30, false, d);
  report("zero friction (10 sets)", d);
  CHECK(d.states == 300);
  CHECK(d.cpp < 1e-10);
  CHECK(d.c_array < 1e-10);
}

TEST_CASE("delta kernel vs reference: large rates and accelerations", "[physics][delta][kernel]") {
  std::mt19937 rng(31337u);
  Deviation d;
  compare_on_random_states(rng, DeltaParams{}, 200, true, d, 5.0, 200.0);
  report("|v|<=5 m/s, |a|<=200 m/s^2", d);
  CHECK(d.states == 200);
  CHECK(d.cpp < 1e-10);
  CHECK(d.c_array < 1e-10);
  CHECK(d.c_null < 1e-10);
  CHECK(d.c_vs_cpp < 1e-12);
}
