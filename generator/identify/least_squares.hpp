// The least-squares estimate of the base parameters from stacked regressor
// rows (SPEC §11): ordinary, then weighted with one weight per actuator.
#pragma once

#include <cstddef>
#include <vector>

namespace kedyn {

// The stacked equations Γ = Yb β: equation i·n_actuators + a is actuator a
// of sample i (the rows of each sample's Yb in order).
struct Regression {
  size_t n_actuators = 0, n_base = 0;
  std::vector<double> phi;    // equations x n_base, row-major
  std::vector<double> gamma;  // one measured effort per equation
  size_t equations() const { return gamma.size(); }
  size_t samples() const { return n_actuators ? gamma.size() / n_actuators : 0; }
};

// Per actuator: the RMS of the torque residual Γ − Yb β, and that over the
// RMS of the measured Γ (0 when both are 0, infinite when only the latter is).
struct Residuals {
  std::vector<double> rms, rms_rel;
};

// Above this condition number the data does not separate the parameters.
inline constexpr double poor_condition = 1e6;

struct Fit {
  std::vector<double> estimate;  // β, in Yb's column order
  // Standard deviation of each estimate, from σ² (ΦᵀWΦ)⁻¹. Infinite for a
  // parameter in a direction the data does not determine at all (a zero
  // singular value); NaN when no degree of freedom is left for σ² (as many
  // equations as base parameters).
  std::vector<double> std;
  // Of the stacked Yb (unweighted) with its columns scaled to unit norm:
  // largest over smallest singular value (infinite when rank-deficient).
  double condition = 0;
  bool weighted = true;
  // Per actuator: the RMS residual of the ordinary fit, the weight's σ_k.
  std::vector<double> sigma;
  Residuals residuals;  // of the returned estimate on the fitted data
  // Base parameters the data cannot separate: those with weight (|v_j| >=
  // 0.1) in a right singular vector whose singular value is more than
  // poor_condition times below the largest. Empty when condition <= 1e6.
  std::vector<size_t> inseparable;
};

// Throws IdentifyError when there are fewer equations than base parameters
// (or none at all).
Fit fit_base_parameters(const Regression& r, bool weighted);

// The residuals of `beta` on `r` (the fitted data or a check set).
Residuals residuals(const Regression& r, const std::vector<double>& beta);

}  // namespace kedyn
