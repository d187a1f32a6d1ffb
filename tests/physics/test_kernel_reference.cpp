// Every bundled kernel's idm (C++ API and C ABI) against the robot's own
// hand-written reference (tests/physics/<robot>_model.hpp), one row per robot
// (robot_table.hpp), on seeded random consistent states (moving and at rest):
// the file's parameters (also through the C ABI with NULL parameters),
// friction off, rotors off, perturbed sets (every factor in [0.7, 1.3]),
// perturbed sets with friction off, and large rates and accelerations. The C
// ABI (parameter array in file order) must equal the C++ entry point to the
// bit. A mutant (one inertia scaled in the kernel's parameters) must fail the
// same comparison: it can fail. Robot-specific checks (API shape, singular
// states, unread entries, ...) stay in test_<robot>_kernel_specific.cpp.
#include "robot_table.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace {

// ‖a − b‖∞ / ‖b‖∞ (b the reference); NaN-safe (NaN → +inf).
double rel_dev(const double* a, const double* b, int n) {
  double d = 0.0, m = 0.0;
  for (int k = 0; k < n; ++k) {
    const double e = std::abs(a[k] - b[k]);
    d = (e == e && d == d) ? std::max(d, e) : HUGE_VAL;
    m = std::max(m, std::abs(b[k]));
  }
  const double r = d / (m > 0.0 ? m : 1.0);
  return (r == r) ? r : HUGE_VAL;
}

struct Deviation {
  double cpp = 0.0, c_null = -1.0;  // c_null < 0: not measured
  int states = 0, abi_differ = 0, failed = 0;
};

// One state: kernel (C++), C ABI (array; NULL when with_null) vs reference.
template <class R>
void compare(const typename R::State& st, const typename R::Params& p, bool with_null, Deviation& d) {
  constexpr int n = R::n_actuators;
  double ref[n], gk[n], gc[n], gn[n];
  if (R::reference(st, p, nullptr, ref) != 0 || R::idm_k(st, p, gk) != 0 || R::idm_c(st, p, gc) != 0) {
    ++d.failed;
    return;
  }
  d.cpp = std::max(d.cpp, rel_dev(gk, ref, n));
  for (int i = 0; i < n; ++i)
    if (!(gk[i] == gc[i])) ++d.abi_differ;
  if (with_null) {
    if (R::idm_c_null(st, gn) != 0) {
      ++d.failed;
      return;
    }
    d.c_null = std::max({d.c_null, 0.0, rel_dev(gn, ref, n)});
  }
  ++d.states;
}

// n random states of p, every fifth at rest (or all with large rates: fast).
template <class R>
void compare_random(std::mt19937& rng, const typename R::Params& p, int n, bool with_null, bool fast,
                    Deviation& d) {
  for (int k = 0; k < n; ++k) {
    typename R::State st;
    const bool ok = fast ? R::draw_fast(rng, p, st) : R::draw(rng, p, st, k % 5 != 0);
    if (!ok) {
      ++d.failed;
      continue;
    }
    compare<R>(st, p, with_null, d);
  }
}

template <class R>
void check_dev(const char* label, const Deviation& d, int expected) {
  char cnull[32] = "n/a";
  if (d.c_null >= 0.0) std::snprintf(cnull, sizeof cnull, "%.3e", d.c_null);
  std::printf("[kernel-vs-ref] %-14s %-28s states=%d max rel dev idm %.3e, C(NULL) %s; C ABI differs on %d "
              "entries (bound %.0e)\n",
              R::name, label, d.states, d.cpp, cnull, d.abi_differ, R::ref_tol);
  INFO(R::name << ": " << label);
  CHECK(d.failed == 0);
  CHECK(d.states == expected);
  CHECK(d.cpp < R::ref_tol);
  CHECK(d.c_null < R::ref_tol);
  CHECK(d.abi_differ == 0);
}

template <class R>
void kernel_reference_row() {
  using Params = typename R::Params;
  {
    std::mt19937 rng(12345u);
    Deviation d;
    compare_random<R>(rng, Params{}, 300, true, false, d);
    check_dev<R>("file parameters", d, 300);
  }
  {
    std::mt19937 rng(2024u);
    Deviation d;
    compare_random<R>(rng, Params(Params{}.without_friction()), 50, false, false, d);
    compare_random<R>(rng, Params(Params{}.without_rotor()), 50, false, false, d);
    compare_random<R>(rng, Params(Params{}.without_friction().without_rotor()), 50, false, false, d);
    check_dev<R>("friction / rotors off", d, 150);
  }
  {
    std::mt19937 rng(777u);
    Deviation d;
    for (int set = 0; set < 10; ++set) compare_random<R>(rng, R::perturb(rng), 30, false, false, d);
    check_dev<R>("perturbed (10 sets)", d, 300);
  }
  {
    std::mt19937 rng(4242u);
    Deviation d;
    for (int set = 0; set < 10; ++set)
      compare_random<R>(rng, Params(R::perturb(rng).without_friction()), 30, false, false, d);
    check_dev<R>("perturbed, friction off", d, 300);
  }
  {
    std::mt19937 rng(31337u);
    Deviation d;
    compare_random<R>(rng, Params{}, 200, true, true, d);
    check_dev<R>("large rates and acc.", d, 200);
  }
}

// The kernel given one inertia ten times the oracle's: the comparison must fail.
template <class R>
void kernel_reference_mutant_row() {
  using Params = typename R::Params;
  std::mt19937 rng(12345u);
  const Params p{};
  double worst = 0.0;
  int n = 0;
  for (int k = 0; k < 50; ++k) {
    typename R::State st;
    REQUIRE(R::draw(rng, p, st, true));
    double ref[R::n_actuators], gm[R::n_actuators];
    REQUIRE(R::reference(st, p, nullptr, ref) == 0);
    REQUIRE(R::idm_k(st, R::scaled_inertia(p), gm) == 0);
    worst = std::max(worst, rel_dev(gm, ref, R::n_actuators));
    ++n;
  }
  std::printf("[kernel-vs-ref] %-14s mutant (one inertia x10): %d states, max rel dev %.3e (must exceed 1e-3)\n",
              R::name, n, worst);
  CHECK(worst > 1e-3);
}

}  // namespace

#define KEDYN_REFERENCE_ROW(R, NAME)                                                                         \
  TEST_CASE("kernel vs reference on random consistent states: " NAME, "[physics][kernel][" NAME "]") {     \
    kernel_reference_row<R>();                                                                               \
  }                                                                                                          \
  TEST_CASE("a mutant kernel fails the reference comparison: " NAME, "[physics][kernel][mutation][" NAME "]") { \
    kernel_reference_mutant_row<R>();                                                                        \
  }

KEDYN_TABLE_ROWS(KEDYN_REFERENCE_ROW)
