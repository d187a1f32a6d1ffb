// Power balance of the generated nacelle kernels (h4, quattro: one row each)
// along smooth trajectories of the pose (p, ψ) around home:
//   Σ Γ_i q̇_i (+ W·Ẋ) = d/dt (T + V) + P_friction,
// T, V and P_friction from the oracle's bodies (angles, rod end points), the
// derivative by 8th-order central differences; friction on and off, rotors
// off, perturbed parameters, two speeds, with and without an external wrench.
// Mutants (a torque with the wrong sign, the nacelle's rotation reversed in
// the kernel's input, the wrong tool ratio or tool inertia) must fail it.
#include "nacelle_checks.hpp"
#include "nacelle_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::nacelle;

namespace {
constexpr double tol = 1e-8;      // relative to the largest power term
constexpr double caught = 1e-3;   // a mutant's residual must exceed this
}

TEMPLATE_TEST_CASE("nacelle kernel: power balance along smooth trajectories", "[physics][nacelle][power]",
                   KEDYN_NACELLE_ROBOTS) {
  using K = TestType;
  std::mt19937 rng(6601u);
  const Lissajous4 L;
  const auto sets = param_sets(rng, K::desc(), L);
  const char* labels[] = {"file parameters", "friction off", "friction and rotors off", "perturbed 1", "perturbed 2"};
  double worst = 0.0;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const Desc& d = sets[k];
    for (double speed : {1.0, 2.5}) {
      const Lissajous4 Ls = scaled_speed(L, speed);
      const Power pw = power_balance(d, Ls, [&](const State& st, double* g) { return K::idm(st, d, g); });
      const double W[4] = {4.0, -3.0, 6.0, 0.5};
      const Power pww = power_balance(d, Ls, [&](const State& st, double* g) { return K::idm_wrench(st, d, W, g); }, W);
      std::printf("[nacelle %s power] %-24s speed x%.1f: %d samples, max rel %.3e (abs %.3e W, largest term %.3e W, "
                  "friction <= %.3e W); with a wrench %.3e\n",
                  K::name, labels[k], speed, pw.samples, pw.max_rel, pw.max_abs, pw.max_term, pw.max_diss,
                  pww.max_rel);
      CHECK(pw.failed == 0);
      CHECK(pww.failed == 0);
      CHECK(pw.max_rel <= tol);
      CHECK(pww.max_rel <= tol);
      worst = std::max({worst, pw.max_rel, pww.max_rel});
    }
  }
  std::printf("[nacelle %s power] worst relative residual %.3e\n", K::name, worst);
}

TEMPLATE_TEST_CASE("nacelle kernel: mutants fail the power balance", "[physics][nacelle][power][mutation]",
                   KEDYN_NACELLE_ROBOTS) {
  using K = TestType;
  const Lissajous4 L = scaled_speed(Lissajous4{}, 2.0);
  const Desc d = K::desc();
  // Γ_4 with the wrong sign.
  const Power sign = power_balance(d, L, [&](const State& st, double* g) {
    const int r = K::idm(st, d, g);
    g[3] = -g[3];
    return r;
  });
  // The kernel fed the nacelle's rotation reversed (ẋ, ẍ negated).
  const Power rot = power_balance(d, L, [&](const State& st, double* g) {
    State m = st;
    for (int c = 0; c < 3; ++c) {
      m.sd[off_x + c] = -m.sd[off_x + c];
      m.sdd[off_x + c] = -m.sdd[off_x + c];
    }
    return K::idm(m, d, g);
  });
  // The kernel given a ten times larger tool inertia than the oracle's bodies.
  const Power tool = power_balance(d, L, [&](const State& st, double* g) {
    Desc m = d;
    m.It *= 10.0;
    return K::idm(st, m, g);
  });
  std::printf("[nacelle %s power] mutants: -Gamma_4 %.3e, nacelle rotation reversed %.3e, It x10 %.3e "
              "(each must exceed %.0e)\n",
              K::name, sign.max_rel, rot.max_rel, tool.max_rel, caught);
  CHECK(sign.max_rel > caught);
  CHECK(rot.max_rel > caught);
  CHECK(tool.max_rel > caught);
}
