// The numeric twin of a generated kernel's from_joints (kedyn identify
// --joints): the loop that emit/from_joints_source.cpp writes as C++ text,
// step for step (the same finite checks, iteration bound, tolerance,
// Gauss-Newton normal equations when actuators outnumber n_dof, statuses and
// order of checks), with its internal steps fj_joint_points ... fj_finish run
// by the SLP interpreter on the programs the kernel was emitted from, and its
// LU by the kernel's twin (slp/lu_solve). It gives the compiled kernel's
// results, to rounding of the compiler's evaluation of the same operations
// (tests/test_from_joints_twin.cpp).
#pragma once

#include <vector>

#include "derive/layout.hpp"
#include "emit/from_joints_source.hpp"
#include "slp/interpret.hpp"
#include "slp/slp.hpp"

namespace kedyn {

struct Generated;

// Whether g has from_joints (and its fj_* steps). False when the robot has
// none: then g.omitted holds a "from_joints: ..." entry saying why, and
// neither FromJointsTwin nor from_joints_twin can be used on g.
bool from_joints_available(const Generated& g);

class FromJointsTwin {
 public:
  // The kernel's Status codes it returns.
  static constexpr int ok = 0, leg_singular = 1, platform_singular = 2, not_converged = 3, unreachable = 4,
                       invalid_input = 5;

  // Copies what it needs out of g: the seven fj_* programs, each with its
  // derivation's layout, from_joints' shape (emit/from_joints_source.hpp),
  // whether g is baked, and the parameters' defaults. It keeps no reference
  // to g (nor to its Model) after construction. Throws std::logic_error
  // unless from_joints_available(g).
  explicit FromJointsTwin(const Generated& g);

  // from_joints(q, qd, qdd, params, s, sd, sdd) as the kernel's C ABI runs it:
  // q, qd, qdd hold n_joints() entries; params is the C ABI's array (file
  // order; nullptr: the defaults; ignored by a baked kernel); s (n_state) is
  // the guess on entry and the state on exit, sd and sdd (n_rate) are
  // written. Returns the kernel's status; on a non-ok status s, sd and sdd
  // are zero. `iterations`, when given, is set like the C++ API's counted
  // overload: the Newton steps taken, and left untouched when the call fails
  // before Newton starts (invalid_input, or a failing fj_joint_points).
  // Not reentrant: it keeps scratch inputs (one twin per thread).
  int operator()(const double* q, const double* qd, const double* qdd, const double* params, double* s,
                 double* sd, double* sdd, int* iterations = nullptr);

  int n_joints() const { return shape_.n_actuators; }
  int n_dof() const { return shape_.n_dof; }
  int n_pose() const { return shape_.n_pose; }
  int n_state() const { return n_state_; }
  int n_rate() const { return n_rate_; }

 private:
  struct Step {
    Slp program;
    Layout layout;
    FiniteCheck plan;  // planned once: run() interprets the step every iteration
  };
  enum StepIndex { joint_points, guess, closure, update, velocity, acceleration, finish, n_steps };

  const Interpretation& run(StepIndex step);
  // A x = b of emit/from_joints_source.cpp's square_system: A = K, b = rhs,
  // or A = K^T K, b = K^T rhs (Gauss-Newton) when n_actuators > n_dof.
  void square_system(const double* rhs);
  int fail(double* s, double* sd, double* sdd, int status) const;

  FromJointsShape shape_;
  int n_state_ = 0, n_rate_ = 0, n_joint_points_ = 0;
  bool bake_ = false;
  std::vector<double> defaults_;  // the parameters' default values, file order
  std::vector<Step> steps_;       // in StepIndex order
  // scratch
  NumericInputs in_;
  Interpretation result_;
  std::vector<double> K_, rho_, A_, b_, b_rates_;
};

// One call of from_joints through a FromJointsTwin built for it (it copies
// g's fj_* programs each time: keep a FromJointsTwin for repeated calls).
// Returns the kernel's Status code (0 ok, 2 platform_singular,
// 3 not_converged, 4 unreachable, 5 invalid_input, or fj_finish's
// leg_singular 1); s in/out (the guess on entry), sd, sdd out, all zero on
// failure; iterations optional, as FromJointsTwin::operator(). Throws
// std::logic_error unless from_joints_available(g).
int from_joints_twin(const Generated& g, const double* q, const double* qd, const double* qdd, const double* params,
                     double* s, double* sd, double* sdd, int* iterations = nullptr);

}  // namespace kedyn
