// Test machinery shared by the physics tests (power balance along a
// trajectory, relative deviations). Oracle side only: no generator code.
#pragma once

#include "five_bar_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kedyn_physics {
namespace five_bar {

// Samples per trajectory period (keeps each test well under 5 s even in
// Debug builds with sanitizers).
inline constexpr int power_samples = 250;

struct PowerStats {
  int samples = 0;
  int failed_states = 0;    // IK failures or non-ok status (must stay 0)
  double max_rel = 0.0;     // max_t |Σ Γ q̇ − dT/dt − dV/dt − P_diss| / largest term at t
  double max_abs = 0.0;     // max_t |residual| [W]
  double max_term = 0.0;    // max_t largest power term [W]
  double max_dT = 0.0, max_dV = 0.0, max_diss = 0.0;  // sizes of the terms [W]
};

// idm(const FiveBarState&, const FiveBarParams&, double gamma[2]) -> int status.
// Energies are differentiated along t by an 8th-order central difference.
template <class Idm>
PowerStats power_balance(const Idm& idm, const Lissajous& traj, const FiveBarParams& p,
                         int samples = power_samples, double h = 1e-3) {
  PowerStats st;
  const double period = 2.0 * 3.14159265358979323846 / std::min(traj.wx, traj.wy);
  for (int k = 0; k < samples; ++k) {
    const double t = period * (k + 0.5) / samples;
    FiveBarState x;
    if (!traj.state(t, p, x)) { ++st.failed_states; continue; }
    double gamma[2] = {0.0, 0.0};
    if (idm(x, p, gamma) != 0) { ++st.failed_states; continue; }
    // T and V on the difference stencil t ± j h, j = 1..4.
    double Tp[4], Tm[4], Vp[4], Vm[4];
    bool ok = true;
    for (int j = 1; j <= 4; ++j) {
      FiveBarState y;
      ok = ok && traj.state(t + j * h, p, y);
      Tp[j - 1] = kinetic_energy(y, p);
      Vp[j - 1] = potential_energy(y, p);
      ok = ok && traj.state(t - j * h, p, y);
      Tm[j - 1] = kinetic_energy(y, p);
      Vm[j - 1] = potential_energy(y, p);
    }
    if (!ok) { ++st.failed_states; continue; }
    const double Pin = input_power(gamma, x);
    const double dT = diff8(Tp, Tm, h);
    const double dV = diff8(Vp, Vm, h);
    const double dE = dT + dV;
    const double Pd = dissipated_power(x, p);
    const double res = Pin - dE - Pd;
    const double term = std::max({std::abs(Pin), std::abs(dT), std::abs(dV), Pd});
    ++st.samples;
    st.max_abs = std::max(st.max_abs, std::abs(res));
    st.max_term = std::max(st.max_term, term);
    st.max_dT = std::max(st.max_dT, std::abs(dT));
    st.max_dV = std::max(st.max_dV, std::abs(dV));
    st.max_diss = std::max(st.max_diss, Pd);
    if (!(std::abs(res) <= 1e300)) st.max_rel = HUGE_VAL;  // NaN or inf: fail
    else if (term > 0.0) st.max_rel = std::max(st.max_rel, std::abs(res) / term);
  }
  return st;
}

inline void print_power_stats(const char* label, const PowerStats& s) {
  std::printf("[power] %-44s samples=%d max_rel=%.3e max_abs=%.3e W  |dT/dt|<=%.3e |dV/dt|<=%.3e Pdiss<=%.3e\n",
              label, s.samples, s.max_rel, s.max_abs, s.max_dT, s.max_dV, s.max_diss);
}

// ‖a − b‖∞ / ‖b‖∞ for 2-vectors (b the reference); NaN-safe (NaN → +inf).
inline double rel_dev2(const double a[2], const double b[2]) {
  const double d = std::max(std::abs(a[0] - b[0]), std::abs(a[1] - b[1]));
  const double n = std::max(std::abs(b[0]), std::abs(b[1]));
  const double r = d / (n > 0.0 ? n : 1.0);
  return (r == r) ? r : HUGE_VAL;
}

}  // namespace five_bar
}  // namespace kedyn_physics
