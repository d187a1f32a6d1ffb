// Test machinery of the nacelle physics tests (power balance along a
// trajectory, parameter sets whose trajectory stays regular). Oracle side
// only: no generator code.
#pragma once

#include "nacelle_model.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace kedyn_physics {
namespace nacelle {

// Every state of one period of L reachable and min_cond away from both singularities.
inline bool trajectory_regular(const Desc& d, const Lissajous4& L, double min_cond = 0.015) {
  for (int k = 0; k < 200; ++k) {
    State st;
    if (!L.state(d, L.period() * k / 200.0, st) || st.min_cond() < min_cond) return false;
  }
  return true;
}

// The file's parameters, friction off, friction and rotors off, and two
// perturbed sets (factors 0.75 .. 1.25) for which L stays regular.
inline std::vector<Desc> param_sets(std::mt19937& rng, const Desc& d, const Lissajous4& L) {
  std::vector<Desc> v = {d, d.without_friction(), d.without_friction().without_rotor()};
  while (v.size() < 5) {
    const Desc q = perturbed(rng, d, 0.25);
    if (trajectory_regular(q, L)) v.push_back(q);
  }
  return v;
}

struct Power {
  double max_rel = 0.0, max_term = 0.0, max_abs = 0.0, max_diss = 0.0;
  int samples = 0, failed = 0;
};

// max over n samples of one period of L of
//   |Γ·q̇ + W·Ẋ − dE/dt − P_friction| / max(|Γ·q̇ + W·Ẋ|, |dE/dt|, P_friction),
// E = T + V of the bodies (angles, rod end points), dE/dt by an 8th-order
// central difference (h = 1e-3 s). idm(st, gamma) -> status (0 = ok).
template <class Idm>
Power power_balance(const Desc& d, const Lissajous4& L, const Idm& idm, const double* w = nullptr, int n = 60) {
  Power pw;
  const double h = 1e-3;
  for (int k = 0; k < n; ++k) {
    const double t = L.period() * (k + 0.5) / n;
    State st;
    if (!L.state(d, t, st)) { ++pw.failed; continue; }
    double g[4];
    if (idm(st, g) != 0) { ++pw.failed; continue; }
    const double dE = central_diff8(
        [&](double tt) {
          State y;
          L.state(d, tt, y);
          const Energies e = energies(d, y);
          return e.T + e.V;
        },
        t, h);
    const double Pin = input_power(g, st) + (w ? wrench_power(w, st) : 0.0);
    const double Pd = dissipated_power(d, st);
    const double term = std::max({std::abs(Pin), std::abs(dE), Pd});
    const double res = std::abs(Pin - dE - Pd);
    pw.max_rel = (res == res) ? std::max(pw.max_rel, res / term) : HUGE_VAL;
    pw.max_abs = std::max(pw.max_abs, res);
    pw.max_term = std::max(pw.max_term, term);
    pw.max_diss = std::max(pw.max_diss, Pd);
    ++pw.samples;
  }
  return pw;
}

inline Lissajous4 scaled_speed(const Lissajous4& L, double k) {
  Lissajous4 l = L;
  for (double& w : l.w) w *= k;
  return l;
}

}  // namespace nacelle
}  // namespace kedyn_physics
