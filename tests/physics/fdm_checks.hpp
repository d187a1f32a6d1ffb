// The forward-dynamics checks every robot's test_<robot>_fdm.cpp runs, written
// once. Test side only: the oracle and the generated kernel's public API, no
// generator code.
//
// A robot's test names its kernel with KEDYN_FDM_KERNEL(Kernel, robot) and
// hands in, as lambdas, what differs per robot: drawing a consistent oracle
// state, comparing xdd with the oracle's platform acceleration, the rates of
// the state numbers, the power and the energies. The oracle's kernel_params,
// reference_idm_state and reference_idm are found by argument-dependent lookup
// in the robot's kedyn_physics namespace (from its Params and State types).
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <random>

// The generated kernel of one robot (kedyn::ROBOT and its C ABI) as a type,
// for the templates below.
#define KEDYN_FDM_KERNEL(NAME, ROBOT)                                                                              \
  struct NAME {                                                                                                    \
    using Params = kedyn::ROBOT::Params;                                                                           \
    using Status = kedyn::ROBOT::Status;                                                                           \
    static constexpr int n_state = kedyn::ROBOT::n_state, n_rate = kedyn::ROBOT::n_rate;                          \
    static constexpr int n_actuators = kedyn::ROBOT::n_actuators, n_params = kedyn::ROBOT::n_params;              \
    static constexpr int n_xdd = kedyn::ROBOT::n_xdd, n_residuals = kedyn::ROBOT::n_residuals;                    \
    template <class... A>                                                                                          \
    static Status fdm(A... a) { return kedyn::ROBOT::fdm(a...); }                                                  \
    template <class... A>                                                                                          \
    static Status accelerations(A... a) { return kedyn::ROBOT::accelerations(a...); }                              \
    template <class... A>                                                                                          \
    static Status idm(A... a) { return kedyn::ROBOT::idm(a...); }                                                  \
    template <class... A>                                                                                          \
    static void check_state(A... a) { kedyn::ROBOT::check_state(a...); }                                           \
    template <class... A>                                                                                          \
    static int fdm_c(A... a) { return kedyn_##ROBOT##_fdm(a...); }                                                 \
    template <class... A>                                                                                          \
    static int accelerations_c(A... a) { return kedyn_##ROBOT##_accelerations(a...); }                             \
  }

namespace fdm_checks {

inline double rel(double a, double b) { return std::abs(a - b) / (1.0 + std::abs(b)); }

// One RK4 step of y' = f(y) on an array.
template <size_t N, class F>
void rk4(std::array<double, N>& y, double h, const F& f) {
  std::array<double, N> k1, k2, k3, k4, t;
  f(y, k1);
  for (size_t i = 0; i < N; ++i) t[i] = y[i] + 0.5 * h * k1[i];
  f(t, k2);
  for (size_t i = 0; i < N; ++i) t[i] = y[i] + 0.5 * h * k2[i];
  f(t, k3);
  for (size_t i = 0; i < N; ++i) t[i] = y[i] + h * k3[i];
  f(t, k4);
  for (size_t i = 0; i < N; ++i) y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

struct OracleFit {
  double worst_sdd = 0, worst_round_trip = 0;  // relative, as rel()
  int states = 0;
};

// fdm(s, sd, Gamma_ref) on per_case consistent states of every parameter set,
// Gamma_ref from the oracle's reference idm: the C++ and C entry points agree
// to the bit; on_xdd(st, xdd) compares xdd with the oracle's platform
// acceleration (the robot's own measure and checks); accelerations(s, sd, xdd)
// against the oracle's sdd, C++ and C again to the bit; then sdd back through
// the oracle's idm gives Gamma_ref again. draw(rng, p, st) -> bool draws st.
template <class K, class State, class P, size_t N, class Draw, class OnXdd>
OracleFit fdm_against_oracle(std::mt19937& rng, const P (&cases)[N], int per_case, const Draw& draw,
                             const OnXdd& on_xdd) {
  OracleFit fit;
  for (const P& p : cases) {
    const typename K::Params kp = kernel_params(p);
    double pa[K::n_params];
    p.to_array(pa);
    for (int n = 0; n < per_case; ++n) {
      State st;
      REQUIRE(draw(rng, p, st));
      double gamma[K::n_actuators];
      REQUIRE(reference_idm_state(st, p, gamma) == 0);
      double xdd[K::n_xdd], xdd_c[K::n_xdd];
      REQUIRE(K::fdm(st.s.data(), st.sd.data(), gamma, kp, xdd) == K::Status::ok);
      REQUIRE(K::fdm_c(st.s.data(), st.sd.data(), gamma, pa, xdd_c) == 0);
      for (int k = 0; k < K::n_xdd; ++k) CHECK(xdd_c[k] == xdd[k]);
      on_xdd(st, xdd);

      double sdd[K::n_rate], sdd_c[K::n_rate];
      REQUIRE(K::accelerations(st.s.data(), st.sd.data(), xdd, kp, sdd) == K::Status::ok);
      REQUIRE(K::accelerations_c(st.s.data(), st.sd.data(), xdd, pa, sdd_c) == 0);
      for (int k = 0; k < K::n_rate; ++k) {
        CHECK(sdd_c[k] == sdd[k]);
        fit.worst_sdd = std::max(fit.worst_sdd, rel(sdd[k], st.sdd[k]));
      }
      // Back through the oracle's idm.
      double gamma2[K::n_actuators];
      REQUIRE(reference_idm(st.s.data(), st.sd.data(), sdd, p, gamma2) == 0);
      for (int k = 0; k < K::n_actuators; ++k)
        fit.worst_round_trip = std::max(fit.worst_round_trip, rel(gamma2[k], gamma[k]));
      ++fit.states;
    }
  }
  return fit;
}

// Random efforts Gamma -> fdm -> accelerations -> idm -> Gamma on n
// consistent states of p: the largest |Gamma_back - Gamma| / scale. Per
// state, draw(rng, p, st) then efforts(gamma) fills gamma[n_actuators].
template <class K, class State, class P, class Draw, class Efforts>
double kernel_round_trip(std::mt19937& rng, const P& p, int n, double scale, const Draw& draw,
                         const Efforts& efforts) {
  const typename K::Params kp = kernel_params(p);
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    State st;
    REQUIRE(draw(rng, p, st));
    double gamma[K::n_actuators];
    efforts(gamma);
    double xdd[K::n_xdd], sdd[K::n_rate], back[K::n_actuators];
    REQUIRE(K::fdm(st.s.data(), st.sd.data(), gamma, kp, xdd) == K::Status::ok);
    REQUIRE(K::accelerations(st.s.data(), st.sd.data(), xdd, kp, sdd) == K::Status::ok);
    REQUIRE(K::idm(st.s.data(), st.sd.data(), sdd, kp, back) == K::Status::ok);
    for (int k = 0; k < K::n_actuators; ++k) worst = std::max(worst, std::abs(back[k] - gamma[k]) / scale);
  }
  return worst;
}

// Kinetic and potential energy of a state [J].
struct TV {
  double T, V;
};

template <class K>
struct Run {
  double worst_energy = 0;    // max |T + V - E0 - W| [J]
  double worst_residual = 0;  // max |check_state residual|
  double t_max = 0;           // max T [J]
  std::array<double, K::n_state> s{};  // the final s
};

// The rates of the state numbers when s and sd share the layout.
template <class K>
void same_layout_rates(const double*, const double* sd, double* ds) {
  static_assert(K::n_state == K::n_rate, "s and sd share the layout");
  for (int i = 0; i < K::n_state; ++i) ds[i] = sd[i];
}

// y = (s, sd, W) integrated as a simulator linking the kernel holds (s, sd),
// by RK4 with sdd = accelerations(fdm(s, sd, gamma)), from the consistent
// state (s0, sd0), steps steps of dt (stops early at a non-ok status: then it
// fails). W, the work of the efforts minus the dissipated energy, is
// integrated alongside. The robot gives rates(s, sd, ds) (ds[n_state], the
// time derivative of s), power(s, sd) (input minus dissipated power [W]) and
// energy(s, sd) -> TV (from the oracle). After every step: T, T + V - E0 - W
// and check_state.
template <class K, class P, class Rates, class Power, class Energy>
Run<K> simulate(const P& p, const double* gamma, const double* s0, const double* sd0, int steps, double dt,
                const Rates& rates, const Power& power, const Energy& energy) {
  const typename K::Params kp = kernel_params(p);
  constexpr int n_y = K::n_state + K::n_rate + 1;
  bool ok = true;
  auto f = [&](const std::array<double, n_y>& y, std::array<double, n_y>& dy) {
    const double* s = y.data();
    const double* sd = y.data() + K::n_state;
    double xdd[K::n_xdd], sdd[K::n_rate];
    ok = ok && K::fdm(s, sd, gamma, kp, xdd) == K::Status::ok;
    ok = ok && K::accelerations(s, sd, xdd, kp, sdd) == K::Status::ok;
    rates(s, sd, dy.data());
    for (int i = 0; i < K::n_rate; ++i) dy[K::n_state + i] = sdd[i];
    dy[n_y - 1] = power(s, sd);
  };
  std::array<double, n_y> y{};
  for (int i = 0; i < K::n_state; ++i) y[i] = s0[i];
  for (int i = 0; i < K::n_rate; ++i) y[K::n_state + i] = sd0[i];
  const TV tv0 = energy(y.data(), y.data() + K::n_state);
  const double e0 = tv0.T + tv0.V;
  Run<K> run;
  for (int n = 0; n < steps && ok; ++n) {
    rk4(y, dt, f);
    const TV tv = energy(y.data(), y.data() + K::n_state);
    run.t_max = std::max(run.t_max, tv.T);
    run.worst_energy = std::max(run.worst_energy, std::abs(tv.T + tv.V - e0 - y[n_y - 1]));
    double res[K::n_residuals];
    K::check_state(y.data(), y.data() + K::n_state, kp, res);
    for (double r : res) run.worst_residual = std::max(run.worst_residual, std::abs(r));
  }
  REQUIRE(ok);
  for (int i = 0; i < K::n_state; ++i) run.s[i] = y[i];
  return run;
}

}  // namespace fdm_checks
