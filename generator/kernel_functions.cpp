#include "kernel_functions.hpp"

#include <stdexcept>

namespace kedyn {

const std::vector<KernelFunctionSpec>& kernel_function_specs() {
  static const std::vector<KernelFunctionSpec> specs = {
      {"idm", Direction::inverse, {}, false, true, {"s", "sd", "sdd", "p", "gamma"},
       "// Inverse dynamic model: s[n_state], sd[n_rate], sdd[n_rate] in,\n"
       "// gamma[n_actuators] out.\n"},
      {"check_state", Direction::inverse, {}, true, false, {"s", "sd", "p", "residual"},
       "// How far a measured (s, sd) is from a consistent state: residual[n_residuals],\n"
       "// all zero for a consistent state (SI units; the list is above n_residuals).\n"},
      {"fdm", Direction::forward, {}, false, true, {"s", "sd", "gamma", "p", "xdd"},
       "// Forward dynamic model: the platform acceleration xdd[n_xdd] that the\n"
       "// efforts gamma[n_actuators] produce in the state (s, sd). The idm's\n"
       "// equations are affine in the accelerations, M xdd + b(gamma) = 0, M the\n"
       "// robot's inertia seen by the platform. leg_singular as in idm;\n"
       "// platform_singular when M with unit-norm columns has |det| below\n"
       "// platform_singular_threshold (no inertia in some direction). On a non-ok\n"
       "// status every xdd entry is 0. Components outside a plane are written 0.\n"},
      {"accelerations", Direction::accelerations, {}, false, true, {"s", "sd", "xdd", "p", "sdd"},
       "// Second-order kinematics: the accelerations sdd[n_rate] of every element\n"
       "// (rates layout; the platform's entries copy xdd) that the platform\n"
       "// acceleration xdd[n_xdd] imposes in the state (s, sd). After fdm it is what\n"
       "// a simulator integrates; from a task-space reference it gives the idm's\n"
       "// sdd. leg_singular as in idm, then every sdd entry is 0.\n"},
      {"idm_wrench", Direction::inverse, {true}, false, true, {"s", "sd", "sdd", "p", "wrench", "gamma"},
       "// idm with the wrench[n_wrench] that the environment applies to the platform\n"
       "// (a tool force, a payload): the efforts that produce the motion against it.\n"
       "// With a zero wrench it equals idm.\n"},
      {"fdm_wrench", Direction::forward, {true}, false, true, {"s", "sd", "gamma", "p", "wrench", "xdd"},
       "// fdm with the wrench[n_wrench] that the environment applies to the platform.\n"
       "// With a zero wrench it equals fdm.\n"},
      {"jacobian", Direction::jacobian, {}, false, true, {"s", "p", "J"},
       "// Jacobian J[n_actuators * n_dof], row-major, of the joint coordinates:\n"
       "// q_dot = J X_dot, X_dot the platform rates listed above n_dof. The idm's\n"
       "// A is J^T (virtual power: A Gamma + b = 0 is J^T Gamma = -b), so J loses\n"
       "// rank at a platform singularity. leg_singular as in idm, then every J\n"
       "// entry is 0.\n"},
      {"from_pose", Direction::from_pose, {}, false, true, {"pose", "twist", "accel", "p", "s", "sd", "sdd"},
       "// Planner front end: the element states s[n_state], sd[n_rate], sdd[n_rate]\n"
       "// of a platform pose[n_pose], twist[n_twist] and accel[n_twist] (the\n"
       "// platform's own entries of s, sd, sdd; a point platform's E and its\n"
       "// derivatives): each leg's inverse kinematics in closed form, in the working\n"
       "// mode of home: branches, then the rates and accelerations by projection.\n"
       "// unreachable when a leg cannot reach the pose, leg_singular as in idm; on a\n"
       "// non-ok status s, sd and sdd are 0.\n",
       3},
  };
  return specs;
}

std::string array_size(const std::string& arg) {
  if (arg == "s") return "n_state";
  if (arg == "sd" || arg == "sdd") return "n_rate";
  if (arg == "gamma") return "n_actuators";
  if (arg == "residual") return "n_residuals";
  if (arg == "xdd") return "n_xdd";
  if (arg == "wrench") return "n_wrench";
  if (arg == "J") return "n_actuators * n_dof";
  if (arg == "pose") return "n_pose";
  if (arg == "twist" || arg == "accel") return "n_twist";
  throw std::logic_error("array_size: unknown argument " + arg);
}

}  // namespace kedyn
