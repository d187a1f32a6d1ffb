// A reference interpreter of the SLP: the value of every node for numeric
// inputs, with the kernel's status semantics. Serves `kedyn check` and the
// tests that passes preserve values (it is not used by emitted kernels).
#pragma once

#include <vector>

#include "derive/layout.hpp"
#include "slp/finite_check.hpp"
#include "slp/slp.hpp"

namespace kedyn {

struct NumericInputs {
  std::vector<double> s, sd, sdd, params;  // params in file order
  std::vector<double> gamma, xdd;          // fdm and accelerations() inputs
  std::vector<double> wrench;              // idm_wrench and fdm_wrench
  std::vector<double> pose, twist, accel;  // from_pose
  std::vector<double> q, qd, qdd, joint_points, delta, xdot, xddot;  // from_joints' steps
  const std::vector<double>& array(InputArray a) const;
};

struct Interpretation {
  int status = 0;              // 0 ok, 1 leg_singular, 2 platform_singular, 4 unreachable, 5 invalid_input
  std::vector<double> values;  // per node (NaN after a failed guard is possible, never reported)
  std::vector<double> gamma;  // the outputs; an LU solve's x is n x m, row-major
};

Interpretation interpret(const Slp& p, const Layout& layout, const NumericInputs& in);
// The same with p's finite check planned once (plan_finite_check(p)), for a
// caller that interprets p on many inputs.
Interpretation interpret(const Slp& p, const Layout& layout, const NumericInputs& in, const FiniteCheck& plan);

// Value of a named intermediate, or NaN if the program has no such name.
double named_value(const Slp& p, const Interpretation& r, const std::string& name);

}  // namespace kedyn
