// from_joints' body (docs/kernel-api.md, "Front ends"): Newton's method on
// the legs' closures with a fixed iteration bound, then the velocity and
// acceleration equations, by calls to the internal steps of
// derive/from_joints.cpp and the kernel's LU. Its operation count is
// assembled from theirs.
#pragma once

#include <string>
#include <vector>

#include "report/op_count.hpp"

namespace kedyn {

inline constexpr int from_joints_max_iterations = 8;
inline constexpr double from_joints_tolerance = 1e-12;  // max_i |rho_i|, rho_i ~ (|w_i| - l_i) / l_i

struct FromJointsShape {
  int n_actuators = 0, n_dof = 0, n_pose = 0;
  std::vector<std::string> params;  // the Params members the finite check reads
};

struct Derivation;
FromJointsShape from_joints_shape(const Derivation& d, bool bake);

std::string from_joints_body(const FromJointsShape& shape);
// Its constants and helpers in the kernel's source (after kd_fail).
std::string from_joints_helpers(int n_legs);

// The internal steps' counts, in order: joint_points, guess, closure, update, velocity, acceleration, finish.
struct FromJointsOps {
  OpCount per_iteration, total;
};
FromJointsOps from_joints_ops(const FromJointsShape& shape, const std::vector<OpCount>& steps);

}  // namespace kedyn
