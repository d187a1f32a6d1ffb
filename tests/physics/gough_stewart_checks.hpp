// Test machinery of the Gough–Stewart physics tests (power balance along a
// trajectory, relative deviations). Oracle side only: no generator code.
#pragma once

#include "gough_stewart_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <vector>

namespace kedyn_physics {
namespace gough_stewart {

// Samples per trajectory period, each with its own 8-point difference
// stencil (keeps each test well under 5 s, also in Debug builds with
// sanitizers, where Eigen is not inlined).
inline constexpr int power_samples = 100;

struct PowerStats {
  int samples = 0;
  int failed_states = 0;    // IK failures or non-ok status (must stay 0)
  double max_rel = 0.0;     // max_t |Σ Γ ḋ − dT/dt − dV/dt − P_diss| / largest term at t
  double max_abs = 0.0;     // max_t |residual| [W]
  double max_term = 0.0;    // max_t largest power term [W]
  double max_dT = 0.0, max_dV = 0.0, max_diss = 0.0;  // sizes of the terms [W]
};

// Samples of a trajectory: the state at t_k = period (k + ½) / n and its
// difference stencil t_k ± j h, j = 1..4 (8th-order central difference).
// The states depend on the trajectory only (the geometry is literal): all
// parameter cases share one set of samples.
struct PowerSamples {
  double h = 1e-3;
  std::vector<double> t;
  std::vector<GoughStewartState> x;
  std::vector<std::array<GoughStewartState, 8>> nb;  // t + h .. t + 4h, then t − h .. t − 4h
  std::vector<char> ok;
};

inline PowerSamples make_power_samples(const PoseTrajectory& traj, int samples = power_samples, double h = 1e-3) {
  PowerSamples smp;
  smp.h = h;
  smp.t.resize(samples);
  smp.x.resize(samples);
  smp.nb.resize(samples);
  smp.ok.assign(samples, 0);
  const double period = traj.period();
  for (int k = 0; k < samples; ++k) {
    const double t = period * (k + 0.5) / samples;
    smp.t[k] = t;
    bool ok = traj.state(t, smp.x[k]);
    for (int j = 1; j <= 4; ++j) {
      ok = ok && traj.state(t + j * h, smp.nb[k][j - 1], false);
      ok = ok && traj.state(t - j * h, smp.nb[k][4 + j - 1], false);
    }
    smp.ok[k] = ok ? 1 : 0;
  }
  return smp;
}

// idm(const GoughStewartState&, const GoughStewartParams&, double* gamma) -> int status.
// Σ Γ·rates − dT/dt − dV/dt − P_diss at every sample; T, V from the bodies.
template <class Idm>
PowerStats power_balance(const Idm& idm, const PowerSamples& smp, const GoughStewartParams& p) {
  PowerStats st;
  const double h = smp.h;
  for (std::size_t k = 0; k < smp.x.size(); ++k) {
    if (!smp.ok[k]) { ++st.failed_states; continue; }
    const GoughStewartState& x = smp.x[k];
    double gamma[n_actuators] = {};
    if (idm(x, p, gamma) != 0) { ++st.failed_states; continue; }
    double Tp[4], Tm[4], Vp[4], Vm[4];
    for (int j = 0; j < 4; ++j) {
      const Energies ep = energies(smp.nb[k][j], p), em = energies(smp.nb[k][4 + j], p);
      Tp[j] = ep.T; Vp[j] = ep.V;
      Tm[j] = em.T; Vm[j] = em.V;
    }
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

inline void print_power_stats(const char* label, const PowerStats& s) {
  std::printf("[gough_stewart power] %-48s samples=%d max_rel=%.3e max_abs=%.3e W  |dT/dt|<=%.3e |dV/dt|<=%.3e Pdiss<=%.3e\n",
              label, s.samples, s.max_rel, s.max_abs, s.max_dT, s.max_dV, s.max_diss);
}

// ‖a − b‖∞ / ‖b‖∞ for 6-vectors (b the reference); NaN-safe (NaN → +inf).
inline double rel_dev6(const double a[6], const double b[6]) {
  double d = 0.0, n = 0.0;
  for (int k = 0; k < 6; ++k) {
    d = std::max(d, std::abs(a[k] - b[k]));
    n = std::max(n, std::abs(b[k]));
  }
  const double r = d / (n > 0.0 ? n : 1.0);
  return (r == r) ? r : HUGE_VAL;
}

inline double rel_dev6(const double a[6], const Vec6& b) {
  double bb[6];
  for (int k = 0; k < 6; ++k) bb[k] = b(k);
  return rel_dev6(a, bb);
}

}  // namespace gough_stewart
}  // namespace kedyn_physics
