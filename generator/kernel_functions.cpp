#include "kernel_functions.hpp"

#include <stdexcept>

namespace kedyn {

const std::vector<KernelFunctionSpec>& kernel_function_specs() {
  static const std::vector<KernelFunctionSpec> specs = {
      {"idm", Direction::inverse, {}, false, true, {"s", "sd", "sdd", "p", "gamma"},
       "// Inverse dynamic model: s[n_state], sd[n_rate], sdd[n_rate] in,\n"
       "// gamma[n_actuators] out.\n",
       1, false, false, ""},
      {"check_state", Direction::inverse, {}, true, false, {"s", "sd", "p", "residual"},
       "// How far a measured (s, sd) is from a consistent state: residual[n_residuals],\n"
       "// all zero for a consistent state (SI units; the list is above n_residuals).\n",
       1, false, false, ""},
      {"fdm", Direction::forward, {}, false, true, {"s", "sd", "gamma", "p", "xdd"},
       "// Forward dynamic model: the platform acceleration xdd[n_xdd] that the\n"
       "// efforts gamma[n_actuators] produce in the state (s, sd). The idm's\n"
       "// equations are affine in the accelerations, M xdd + b(gamma) = 0, M the\n"
       "// robot's inertia seen by the platform. leg_singular as in idm;\n"
       "// platform_singular when M with unit-norm columns has |det| below\n"
       "// platform_singular_threshold (no inertia in some direction). On a non-ok\n"
       "// status every xdd entry is 0. Components outside a plane are written 0.\n",
       1, false, false, ""},
      {"accelerations", Direction::accelerations, {}, false, true, {"s", "sd", "xdd", "p", "sdd"},
       "// Second-order kinematics: the accelerations sdd[n_rate] of every element\n"
       "// (rates layout; the platform's entries copy xdd) that the platform\n"
       "// acceleration xdd[n_xdd] imposes in the state (s, sd). After fdm it is what\n"
       "// a simulator integrates; from a task-space reference it gives the idm's\n"
       "// sdd. leg_singular as in idm, then every sdd entry is 0.\n",
       1, false, false, ""},
      {"idm_wrench", Direction::inverse, {true}, false, true, {"s", "sd", "sdd", "p", "wrench", "gamma"},
       "// idm with the wrench[n_wrench] that the environment applies to the platform\n"
       "// (a tool force, a payload): the efforts that produce the motion against it.\n"
       "// With a zero wrench it equals idm.\n",
       1, false, false, ""},
      {"fdm_wrench", Direction::forward, {true}, false, true, {"s", "sd", "gamma", "p", "wrench", "xdd"},
       "// fdm with the wrench[n_wrench] that the environment applies to the platform.\n"
       "// With a zero wrench it equals fdm.\n",
       1, false, false, ""},
      {"jacobian", Direction::jacobian, {}, false, true, {"s", "p", "J"},
       "// Jacobian J[n_actuators * n_dof], row-major, of the joint coordinates:\n"
       "// q_dot = J X_dot, X_dot the platform rates listed above n_dof. The idm's\n"
       "// A is J^T (virtual power: A Gamma + b = 0 is J^T Gamma = -b), so J loses\n"
       "// rank at a platform singularity. leg_singular as in idm, then every J\n"
       "// entry is 0.\n",
       1, false, false, ""},
      {"from_pose", Direction::from_pose, {}, false, true, {"pose", "twist", "accel", "p", "s", "sd", "sdd"},
       "// Planner front end: the element states s[n_state], sd[n_rate], sdd[n_rate]\n"
       "// of a platform pose[n_pose], twist[n_twist] and accel[n_twist] (the\n"
       "// platform's own entries of s, sd, sdd; a point platform's E and its\n"
       "// derivatives): each leg's inverse kinematics in closed form, in the working\n"
       "// mode of home: branches, then the rates and accelerations by projection.\n"
       "// unreachable when a leg cannot reach the pose, leg_singular as in idm; on a\n"
       "// non-ok status s, sd and sdd are 0.\n",
       3, false, false, ""},
      // from_joints' internal steps (derive/from_joints.cpp), then from_joints itself.
      {"fj_joint_points", Direction::fj_joint_points, {}, false, true, {"q", "qd", "qdd", "p", "joint_points"}, "",
       1, true, false, "from_joints"},
      {"fj_guess", Direction::fj_guess, {}, false, false, {"s", "p", "guess"}, "", 1, true, false, "from_joints"},
      {"fj_closure", Direction::fj_closure, {}, false, false, {"pose", "q", "joint_points", "p", "K", "rho"}, "",
       2, true, false, "from_joints"},
      {"fj_update", Direction::fj_update, {}, false, false, {"pose", "delta", "p", "pose_next"}, "", 1, true, false,
       "from_joints"},
      {"fj_velocity", Direction::fj_velocity, {}, false, false, {"pose", "q", "qd", "joint_points", "p", "b"}, "", 1,
       true, false, "from_joints"},
      {"fj_acceleration", Direction::fj_acceleration, {}, false, false,
       {"pose", "q", "qd", "qdd", "joint_points", "xdot", "p", "b"}, "", 1, true, false, "from_joints"},
      {"fj_finish", Direction::fj_finish, {}, false, true, {"pose", "q", "joint_points", "xdot", "xddot", "p", "s", "sd", "sdd"},
       "", 3, true, false, "from_joints"},
      {"from_joints", Direction::fj_finish, {}, false, true, {"q", "qd", "qdd", "p", "s", "sd", "sdd"},
       "// Encoder front end: the element states s[n_state], sd[n_rate], sdd[n_rate]\n"
       "// of the joint coordinates q[n_joints] and their rates qd, qdd (a revolute\n"
       "// actuator's angle from its zero: direction, a slider's travel, a strut's\n"
       "// length). s holds on entry a nearby state: Newton's method on the legs'\n"
       "// closures starts from its pose, for at most from_joints_max_iterations\n"
       "// steps, then the rates and accelerations solve the closures' velocity and\n"
       "// acceleration equations. not_converged when the closures' relative\n"
       "// residual is not below from_joints_tolerance, platform_singular when\n"
       "// their Jacobian is singular, invalid_input for a non-finite q, qd, qdd,\n"
       "// parameter or guess; on a non-ok status s, sd and sdd are 0. It evaluates\n"
       "// cos and sin of the revolute joint angles, once per call.\n",
       3, false, true, "from_joints"},
      // Identification (docs/identification.md).
      {"dynamic_parameters", Direction::dynamic_parameters, {false, true}, false, true, {"p", "pi"},
       "// The dynamic parameters pi[n_dynamic] (listed above) at the parameters p:\n"
       "// the values regressor()'s Y multiplies, Y pi = idm's gamma. invalid_input\n"
       "// for a non-finite parameter, then every pi entry is 0.\n",
       1, false, false, ""},
      {"regressor", Direction::inverse, {false, true}, false, true, {"s", "sd", "sdd", "p", "Y"},
       "// Regressor of the dynamic parameters: Y[n_actuators * n_dynamic], row-major\n"
       "// (row = actuator, column = pi's entry), with gamma = Y pi wherever idm is ok;\n"
       "// the geometry is p's (p's inertial and friction entries are not read). The\n"
       "// same status as idm; on a non-ok status every Y entry is 0.\n",
       1, false, false, ""},
      {"regressor_base", Direction::inverse, {false, true}, false, true, {"s", "sd", "sdd", "p", "Yb"},
       "// Regressor of the base parameters: Yb[n_actuators * n_base], row-major, with\n"
       "// gamma = Yb beta, beta the base parameters listed above (combinations of pi\n"
       "// at the file's geometry). Its columns are those of Y for the kept\n"
       "// parameters. The same status as idm; on a non-ok status every Yb entry is 0.\n",
       1, false, false, "regressor_base", true},
  };
  return specs;
}

const KernelFunction* base_function(const std::vector<KernelFunction>& functions) {
  for (const auto& f : functions)
    if (f.base) return &f;
  return nullptr;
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
  if (arg == "q" || arg == "qd" || arg == "qdd" || arg == "rho" || arg == "b") return "n_actuators";
  if (arg == "joint_points") return "kd_n_joint_points";
  if (arg == "K") return "n_actuators * n_dof";
  if (arg == "delta" || arg == "xdot" || arg == "xddot") return "n_dof";
  if (arg == "guess" || arg == "pose_next") return "n_pose";
  if (arg == "pi") return "n_dynamic";
  if (arg == "Y") return "n_actuators * n_dynamic";
  if (arg == "Yb") return "n_actuators * n_base";
  throw std::logic_error("array_size: unknown argument " + arg);
}

}  // namespace kedyn
