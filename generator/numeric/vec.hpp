// Small fixed-size vector arithmetic on doubles for the generator's numeric
// checks (inverse kinematics at a pose, the home check, the plot).
#pragma once

#include <array>

namespace kedyn::numeric_vec {

using V = std::array<double, 3>;
inline V sub(V a, V b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline V add(V a, V b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline V scale(double s, V a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(V a, V b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline V cross(V a, V b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

}  // namespace kedyn::numeric_vec
