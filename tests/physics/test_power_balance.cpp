// Power balance of every bundled kernel along smooth trajectories, one row per
// robot (robot_table.hpp):
//   Σ Γ_k q̇_k (+ W·Ẋ) = d/dt (T + V) + P_diss,
// T, V from the bodies' positions and velocities (each robot's own oracle),
// d/dt by an 8th-order central difference, P_diss from the friction laws of
// the robot's file. Every named parameter set of the robot (friction, rotor
// inertia, gravity on and off, robot-specific ones, perturbed sets) at two
// speeds through the C++ entry point, the first set also through the C ABI;
// the nacelle robots also with an external wrench.
// Mutants (Γ of one actuator with the wrong sign, one inertia scaled in the
// kernel's parameters, for the nacelle its rotation reversed in the kernel's
// input) must fail the same check: it can fail.
#include "robot_table.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <string>

namespace {

constexpr double caught = 1e-3;  // a mutant's worst relative residual must exceed this

template <class R, class Idm>
void check_cases(const char* api, const Idm& idm, const std::vector<typename R::Case>& cases, std::size_t n,
                 double& worst) {
  for (std::size_t c = 0; c < std::min(n, cases.size()); ++c) {
    for (int k = 0; k < R::n_speeds; ++k) {
      const kedyn_physics::table::PowerResult s = R::power(idm, cases[c].p, k);
      char label[200];
      std::snprintf(label, sizeof label, "%s %s, %s, speed %s", R::name, api, cases[c].name.c_str(),
                    R::speed_name[k]);
      std::printf("[power] %-64s samples=%d max_rel=%.3e\n", label, s.samples, s.max_rel);
      INFO(label);
      CHECK(s.failed == 0);
      CHECK(s.samples == R::power_samples);
      CHECK(s.max_rel < R::power_tol);
      worst = std::max(worst, s.max_rel);
      if constexpr (R::has_wrench_power) {
        if (std::string(api) == "idm") {
          const kedyn_physics::table::PowerResult w = R::power_wrench(cases[c].p, k);
          std::printf("[power] %-64s with a wrench: samples=%d max_rel=%.3e\n", label, w.samples, w.max_rel);
          CHECK(w.failed == 0);
          CHECK(w.samples == R::power_samples);
          CHECK(w.max_rel < R::power_tol);
          worst = std::max(worst, w.max_rel);
        }
      }
    }
  }
}

template <class R>
void power_balance_row() {
  double worst = 0.0;
  const auto cases = R::power_cases();
  check_cases<R>("idm", R::idm_k, cases, cases.size(), worst);
  check_cases<R>("C ABI", R::idm_c, cases, 1, worst);
  check_cases<R>("idm", R::idm_k, R::perturbed_cases(), 99, worst);
  std::printf("[power] %s: worst relative residual %.3e (bound %.0e)\n", R::name, worst, R::power_tol);
}

template <class R>
void power_mutants_row() {
  using State = typename R::State;
  using Params = typename R::Params;
  const Params p = R::power_cases().front().p;
  const int k = R::n_speeds - 1;
  // Γ of the last actuator with the wrong sign.
  const auto sign = R::power(
      [](const State& x, const Params& q, double* g) {
        const int r = R::idm_k(x, q, g);
        g[R::n_actuators - 1] = -g[R::n_actuators - 1];
        return r;
      },
      p, k);
  // The kernel given one inertia ten times the oracle's.
  const auto inertia = R::power(
      [](const State& x, const Params& q, double* g) { return R::idm_k(x, R::scaled_inertia(q), g); }, p, k);
  std::printf("[power] %s mutants: -Gamma_%d %.3e, one inertia x10 %.3e (each must exceed %.0e)\n", R::name,
              R::n_actuators, sign.max_rel, inertia.max_rel, caught);
  CHECK(sign.max_rel > caught);
  CHECK(inertia.max_rel > caught);
  if constexpr (R::has_wrench_power) {
    const auto rot = R::power(
        [](const State& x, const Params& q, double* g) { return R::idm_k(R::state_mutant(x), q, g); }, p, k);
    std::printf("[power] %s mutant: nacelle rotation reversed %.3e\n", R::name, rot.max_rel);
    CHECK(rot.max_rel > caught);
  }
}

}  // namespace

#define KEDYN_POWER_ROW(R, NAME)                                                                            \
  TEST_CASE("power balance along smooth trajectories: " NAME, "[physics][power][" NAME "]") {             \
    power_balance_row<R>();                                                                                 \
  }                                                                                                         \
  TEST_CASE("mutants fail the power balance: " NAME, "[physics][power][mutation][" NAME "]") {            \
    power_mutants_row<R>();                                                                                 \
  }

KEDYN_TABLE_ROWS(KEDYN_POWER_ROW)
