// Test machinery of the Orthoglide physics tests (power balance along a
// trajectory). Oracle side only: no generator code.
#pragma once

#include "orthoglide_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kedyn_physics {
namespace orthoglide {

// Samples per trajectory period (keeps each test well under 5 s).
inline constexpr int power_samples = 250;

struct PowerStats {
  int samples = 0;
  int failed_states = 0;    // IK failures or non-ok status (must stay 0)
  double max_rel = 0.0;     // max_t |Σ Γ ḋ − dT/dt − dV/dt − P_diss| / largest term at t
  double max_abs = 0.0;     // max_t |residual| [W]
  double max_term = 0.0;    // max_t largest power term [W]
  double max_dT = 0.0, max_dV = 0.0, max_diss = 0.0;  // sizes of the terms [W]
};

// idm(const OrthoglideState&, const OrthoglideParams&, double gamma[3]) -> int status.
// V uses the gravity vector g (default: the file's).
// Energies are differentiated along t by an 8th-order central difference.
template <class Idm>
PowerStats power_balance(const Idm& idm, const PlatformTrajectory& traj, const OrthoglideParams& p,
                         const Vec3& g, int samples = power_samples, double h = 1e-3) {
  PowerStats st;
  const double period = traj.period();
  for (int k = 0; k < samples; ++k) {
    const double t = period * (k + 0.5) / samples;
    OrthoglideState x;
    if (!traj.state(t, p, x)) { ++st.failed_states; continue; }
    double gamma[3] = {0.0, 0.0, 0.0};
    if (idm(x, p, gamma) != 0) { ++st.failed_states; continue; }
    double Tp[4], Tm[4], Vp[4], Vm[4];
    bool ok = true;
    for (int j = 1; j <= 4; ++j) {
      OrthoglideState y;
      ok = ok && traj.state(t + j * h, p, y);
      Tp[j - 1] = kinetic_energy(y, p);
      Vp[j - 1] = potential_energy(y, p, g);
      ok = ok && traj.state(t - j * h, p, y);
      Tm[j - 1] = kinetic_energy(y, p);
      Vm[j - 1] = potential_energy(y, p, g);
    }
    if (!ok) { ++st.failed_states; continue; }
    const double Pin = input_power(gamma, x);
    const double dT = diff8(Tp, Tm, h);
    const double dV = diff8(Vp, Vm, h);
    const double Pd = dissipated_power(x, p);
    const double res = Pin - dT - dV - Pd;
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

template <class Idm>
PowerStats power_balance(const Idm& idm, const PlatformTrajectory& traj, const OrthoglideParams& p) {
  return power_balance(idm, traj, p, file_gravity(p));
}

inline void print_power_stats(const char* label, const PowerStats& s) {
  std::printf("[orthoglide power] %-50s samples=%d max_rel=%.3e max_abs=%.3e W  |dT/dt|<=%.3e |dV/dt|<=%.3e Pdiss<=%.3e\n",
              label, s.samples, s.max_rel, s.max_abs, s.max_dT, s.max_dV, s.max_diss);
}

inline double rel_dev3(const double a[3], const double b[3]) { return common::rel_dev<3>(a, b); }

}  // namespace orthoglide
}  // namespace kedyn_physics
