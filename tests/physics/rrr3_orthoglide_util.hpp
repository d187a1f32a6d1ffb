// Small deterministic helpers shared by the oracles of the 3-RRR and the
// Orthoglide (rrr3_model.hpp, orthoglide_model.hpp). Oracle side only: no
// generator code. The five-bar oracle keeps its own copies (five_bar_model.hpp).
#pragma once

#include "finite_difference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace kedyn_physics {
namespace common {

inline constexpr double pi = 3.14159265358979323846;

inline double sign0(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

// Uniform in [lo, hi) from the raw mt19937 output (portable, unlike
// std::uniform_real_distribution whose algorithm is implementation-defined).
inline double uniform(std::mt19937& rng, double lo, double hi) {
  const std::uint64_t a = rng(), b = rng();
  const double u = static_cast<double>(((a << 32) | b) >> 11) * 0x1.0p-53;  // 53 random bits
  return lo + (hi - lo) * u;
}

// 8th-order central differences (finite_difference.hpp)
using kedyn_physics::central_diff8;
using kedyn_physics::diff8;

// ‖a − b‖∞ / ‖b‖∞ for n-vectors (b the reference); NaN-safe (NaN → +inf).
template <int N>
double rel_dev(const double* a, const double* b) {
  double d = 0.0, n = 0.0;
  for (int k = 0; k < N; ++k) {
    const double e = std::abs(a[k] - b[k]);
    d = (e == e && d == d) ? std::max(d, e) : HUGE_VAL;
    n = std::max(n, std::abs(b[k]));
  }
  const double r = d / (n > 0.0 ? n : 1.0);
  return (r == r) ? r : HUGE_VAL;
}

}  // namespace common
}  // namespace kedyn_physics
