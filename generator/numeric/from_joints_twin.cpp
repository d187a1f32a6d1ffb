#include "numeric/from_joints_twin.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "derive/derivation.hpp"
#include "pipeline.hpp"
#include "slp/lu_solve.hpp"

namespace kedyn {

bool from_joints_available(const Generated& g) {
  return std::any_of(g.functions.begin(), g.functions.end(),
                     [](const KernelFunction& f) { return f.spec->name == "from_joints"; });
}

namespace {

const char* const step_names[] = {"fj_joint_points", "fj_guess",        "fj_closure", "fj_update",
                                  "fj_velocity",     "fj_acceleration", "fj_finish"};

}  // namespace

FromJointsTwin::FromJointsTwin(const Generated& g) {
  if (!from_joints_available(g)) {
    std::string why = "the kernel has no from_joints";
    for (const auto& o : g.omitted)
      if (o.rfind("from_joints:", 0) == 0) why = o;
    throw std::logic_error("FromJointsTwin: " + why);
  }
  const KernelFunction& composite = g.function("from_joints");
  const Derivation& d = *composite.derivation;
  bake_ = g.emit.bake;
  shape_ = from_joints_shape(d, bake_);  // the emitter's own description of the loop's arrays
  n_state_ = d.layout.n_state();
  n_rate_ = d.layout.n_rate();
  n_joint_points_ = 9 * static_cast<int>(d.model.legs.size());  // kd_n_joint_points
  for (const auto& p : d.model.parameters) defaults_.push_back(p.value);
  const int k = shape_.n_actuators, r = shape_.n_dof;
  // What each step writes, in the order of its output arrays (Interpretation::gamma).
  const size_t sizes[] = {static_cast<size_t>(n_joint_points_), static_cast<size_t>(shape_.n_pose),
                          static_cast<size_t>(k * r + k),       static_cast<size_t>(shape_.n_pose),
                          static_cast<size_t>(k),               static_cast<size_t>(k),
                          static_cast<size_t>(n_state_ + 2 * n_rate_)};
  for (int i = 0; i < n_steps; ++i) {
    const KernelFunction& f = g.function(step_names[i]);
    if (f.program.lu.n != 0 || f.program.outputs.size() != sizes[i])
      throw std::logic_error(std::string("FromJointsTwin: ") + step_names[i] + " has " +
                             std::to_string(f.program.outputs.size()) + " outputs, not " + std::to_string(sizes[i]));
    steps_.push_back({f.program, f.derivation->layout, plan_finite_check(f.program)});
  }
  in_.q.resize(k);
  in_.qd.resize(k);
  in_.qdd.resize(k);
  in_.params = defaults_;
  in_.s.resize(n_state_);
  in_.delta.resize(r);
  in_.xdot.resize(r);
  in_.xddot.resize(r);
  K_.resize(k * r);
  rho_.resize(k);
  b_rates_.resize(k);
  A_.resize(r * r);
  b_.resize(r);
}

const Interpretation& FromJointsTwin::run(StepIndex step) {
  result_ = interpret(steps_[step].program, steps_[step].layout, in_, steps_[step].plan);
  return result_;
}

void FromJointsTwin::square_system(const double* rhs) {
  const int k = shape_.n_actuators, r = shape_.n_dof;
  if (k == r) {
    for (int i = 0; i < r; ++i) {
      for (int c = 0; c < r; ++c) A_[i * r + c] = K_[i * r + c];
      b_[i] = rhs[i];
    }
    return;
  }
  // Gauss-Newton: K^T K x = -K^T rhs, summed in the kernel's order
  for (int i = 0; i < r; ++i) {
    for (int c = 0; c < r; ++c) {
      double& a = A_[i * r + c];
      a = 0.0;
      for (int j = 0; j < k; ++j) a += K_[j * r + i] * K_[j * r + c];
    }
    b_[i] = 0.0;
    for (int j = 0; j < k; ++j) b_[i] += K_[j * r + i] * rhs[j];
  }
}

// kd_fail_state: s, sd and sdd zeroed.
int FromJointsTwin::fail(double* s, double* sd, double* sdd, int status) const {
  std::fill(s, s + n_state_, 0.0);
  std::fill(sd, sd + n_rate_, 0.0);
  std::fill(sdd, sdd + n_rate_, 0.0);
  return status;
}

int FromJointsTwin::operator()(const double* q, const double* qd, const double* qdd, const double* params,
                               double* s, double* sd, double* sdd, int* iterations) {
  const int k = shape_.n_actuators, r = shape_.n_dof;
  // the C ABI's Params: the array, or the defaults; a baked kernel reads none
  if (params != nullptr && !bake_) std::copy(params, params + defaults_.size(), in_.params.begin());
  else in_.params = defaults_;
  // --- every input finite, else invalid_input ---
  double input_sum = 0.0;
  for (int i = 0; i < k; ++i) input_sum += q[i] + qd[i] + qdd[i];
  if (!shape_.params.empty()) {
    double sum = in_.params[0];  // p.a + p.b + ...: left to right, then added
    for (size_t i = 1; i < in_.params.size(); ++i) sum += in_.params[i];
    input_sum += sum;
  }
  if (!(input_sum - input_sum == 0.0)) return fail(s, sd, sdd, invalid_input);
  // --- each leg's joint point from its joint coordinate ---
  std::copy(q, q + k, in_.q.begin());
  std::copy(qd, qd + k, in_.qd.begin());
  std::copy(qdd, qdd + k, in_.qdd.begin());
  {
    const Interpretation& points = run(joint_points);
    if (points.status != ok) return fail(s, sd, sdd, points.status);
    in_.joint_points = points.gamma;
  }
  // --- Newton on the closures, from the pose held in s ---
  std::copy(s, s + n_state_, in_.s.begin());
  in_.pose = run(guess).gamma;
  double pose_sum = 0.0;
  for (int i = 0; i < shape_.n_pose; ++i) pose_sum += in_.pose[i];
  if (!(pose_sum - pose_sum == 0.0)) return fail(s, sd, sdd, invalid_input);
  for (int it = 0;; ++it) {
    if (iterations) *iterations = it;
    const Interpretation& c = run(closure);
    std::copy(c.gamma.begin(), c.gamma.begin() + k * r, K_.begin());
    std::copy(c.gamma.begin() + k * r, c.gamma.end(), rho_.begin());
    double residual = 0.0;
    for (int i = 0; i < k; ++i)
      if (!(std::fabs(rho_[i]) <= residual)) residual = std::fabs(rho_[i]);  // NaN propagates
    if (residual < from_joints_tolerance) break;
    if (it == from_joints_max_iterations || !(residual < 1e300)) return fail(s, sd, sdd, not_converged);
    square_system(rho_.data());
    if (!lu_solve(r, A_, b_, platform_singular_threshold, in_.delta)) return fail(s, sd, sdd, platform_singular);
    in_.pose = run(update).gamma;
  }
  // --- rates: K X_dot + b_v = 0, then accelerations: K X_ddot + b_a = 0 ---
  {
    const Interpretation& v = run(velocity);
    std::copy(v.gamma.begin(), v.gamma.end(), b_rates_.begin());
  }
  square_system(b_rates_.data());
  if (!lu_solve(r, A_, b_, platform_singular_threshold, in_.xdot)) return fail(s, sd, sdd, platform_singular);
  {
    const Interpretation& a = run(acceleration);
    std::copy(a.gamma.begin(), a.gamma.end(), b_rates_.begin());
  }
  square_system(b_rates_.data());
  if (!lu_solve(r, A_, b_, platform_singular_threshold, in_.xddot)) return fail(s, sd, sdd, platform_singular);
  // --- every element's state at the solution ---
  const Interpretation& f = run(finish);
  if (f.status != ok) return fail(s, sd, sdd, f.status);
  std::copy(f.gamma.begin(), f.gamma.begin() + n_state_, s);
  std::copy(f.gamma.begin() + n_state_, f.gamma.begin() + n_state_ + n_rate_, sd);
  std::copy(f.gamma.begin() + n_state_ + n_rate_, f.gamma.end(), sdd);
  return ok;
}

int from_joints_twin(const Generated& g, const double* q, const double* qd, const double* qdd, const double* params,
                     double* s, double* sd, double* sdd, int* iterations) {
  FromJointsTwin twin(g);
  return twin(q, qd, qdd, params, s, sd, sdd, iterations);
}

}  // namespace kedyn
