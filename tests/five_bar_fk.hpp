// Forward kinematics of the five-bar from its two actuated angles (test
// code: trigonometry is allowed here), with element directions and their
// derivatives by 8th-order central finite differences in time.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <vector>

namespace five_bar_fk {

constexpr double lp = 0.15, la = 0.20, base = 0.10;

struct Pose {
  std::array<double, 2> xp1, xa1, xp2, xa2, E;
};

inline Pose pose(double q1, double q2) {
  Pose p;
  p.xp1 = {std::cos(q1), std::sin(q1)};
  p.xp2 = {std::cos(q2), std::sin(q2)};
  const std::array<double, 2> B1{-base + lp * p.xp1[0], lp * p.xp1[1]}, B2{base + lp * p.xp2[0], lp * p.xp2[1]};
  const double dx = B2[0] - B1[0], dy = B2[1] - B1[1], L = std::sqrt(dx * dx + dy * dy);
  const double h = std::sqrt(la * la - L * L / 4);
  p.E = {(B1[0] + B2[0]) / 2 - h * dy / L, (B1[1] + B2[1]) / 2 + h * dx / L};
  p.xa1 = {(p.E[0] - B1[0]) / la, (p.E[1] - B1[1]) / la};
  p.xa2 = {(p.E[0] - B2[0]) / la, (p.E[1] - B2[1]) / la};
  return p;
}

// Smooth actuated trajectory around a regular configuration.
inline double q1(double t) { return 1.9 + 0.15 * std::sin(2.0 * t) + 0.05 * std::cos(5.0 * t); }
inline double q2(double t) { return 1.24 - 0.12 * std::sin(3.0 * t + 0.4); }
inline double q1_dot(double t) { return 0.3 * std::cos(2.0 * t) - 0.25 * std::sin(5.0 * t); }
inline double q2_dot(double t) { return -0.36 * std::cos(3.0 * t + 0.4); }

// Flattened pose: p1.x, a1.x, p2.x, a2.x (3 each, z = 0), then E (3).
inline std::array<double, 15> flat(double t) {
  const Pose p = pose(q1(t), q2(t));
  return {p.xp1[0], p.xp1[1], 0, p.xa1[0], p.xa1[1], 0, p.xp2[0], p.xp2[1], 0, p.xa2[0], p.xa2[1], 0,
          p.E[0],   p.E[1],   0};
}

// d^order/dt^order of flat(t), 8th-order central differences.
inline std::array<double, 15> derivative(double t, int order, double h = 1e-3) {
  static const double c1[] = {4.0 / 5, -1.0 / 5, 4.0 / 105, -1.0 / 280};
  static const double c2[] = {8.0 / 5, -1.0 / 5, 8.0 / 315, -1.0 / 560};
  const double c0 = -205.0 / 72;
  std::array<double, 15> out{};
  const auto mid = flat(t);
  for (int i = 0; i < 15; ++i) out[i] = order == 2 ? c0 * mid[i] : 0;
  for (int k = 1; k <= 4; ++k) {
    const auto plus = flat(t + k * h), minus = flat(t - k * h);
    for (int i = 0; i < 15; ++i)
      out[i] += order == 1 ? c1[k - 1] * (plus[i] - minus[i]) : c2[k - 1] * (plus[i] + minus[i]);
  }
  for (int i = 0; i < 15; ++i) out[i] /= order == 1 ? h : h * h;
  return out;
}

}  // namespace five_bar_fk
