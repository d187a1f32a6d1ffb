// 8th-order central differences, shared by the physics oracles (the
// statics by virtual work, the spin against its rotation, the closures'
// rates): f'(t) = sum_k c_k (f(t + k h) - f(t - k h)) / h, k = 1..4, with
// an error of O(h^8).
#pragma once

namespace kedyn_physics {

inline constexpr double central_diff8_weights[4] = {4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0};

// From samples f(t + k h) and f(t - k h), k = 1..4.
inline double diff8(const double f_plus[4], const double f_minus[4], double h) {
  double d = 0.0;
  for (int k = 0; k < 4; ++k) d += central_diff8_weights[k] * (f_plus[k] - f_minus[k]);
  return d / h;
}

// Of a scalar function f at t.
template <class F>
double central_diff8(const F& f, double t, double h) {
  double fp[4], fm[4];
  for (int k = 1; k <= 4; ++k) {
    fp[k - 1] = f(t + k * h);
    fm[k - 1] = f(t - k * h);
  }
  return diff8(fp, fm, h);
}

}  // namespace kedyn_physics
