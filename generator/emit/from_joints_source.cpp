#include "emit/from_joints_source.hpp"

#include <fmt/format.h>

#include "derive/derivation.hpp"
#include "emit/emit_cpp.hpp"
#include "emit/lu_source.hpp"

namespace kedyn {
namespace {

// Copies K (n_actuators x n_dof) into the square system A: A = K, or K^T K
// (and b = K^T rhs) when actuators outnumber the platform's freedoms.
std::string square_system(const FromJointsShape& s, const std::string& rhs, const std::string& indent) {
  const int k = s.n_actuators, r = s.n_dof;
  std::string out = fmt::format("{0}double A[{1}][{1}], b[{1}];\n", indent, r);
  if (k == r) {
    out += fmt::format("{0}for (int i = 0; i < {1}; ++i) {{\n"
                       "{0}  for (int c = 0; c < {1}; ++c) A[i][c] = K[i * {1} + c];\n"
                       "{0}  b[i] = {2}[i];\n"
                       "{0}}}\n",
                       indent, r, rhs);
    return out;
  }
  out += fmt::format("{0}// Gauss-Newton: K^T K x = -K^T rhs, the least-squares solution\n"
                     "{0}for (int i = 0; i < {1}; ++i) {{\n"
                     "{0}  for (int c = 0; c < {1}; ++c) {{\n"
                     "{0}    A[i][c] = 0.0;\n"
                     "{0}    for (int j = 0; j < {2}; ++j) A[i][c] += K[j * {1} + i] * K[j * {1} + c];\n"
                     "{0}  }}\n"
                     "{0}  b[i] = 0.0;\n"
                     "{0}  for (int j = 0; j < {2}; ++j) b[i] += K[j * {1} + i] * {3}[j];\n"
                     "{0}}}\n",
                     indent, r, k, rhs);
  return out;
}

const char* fail_all = "kd_fail_state(s, sd, sdd, Status::{})";

}  // namespace

FromJointsShape from_joints_shape(const Derivation& d, bool bake) {
  FromJointsShape s;
  s.n_actuators = static_cast<int>(d.layout.actuators().size());
  s.n_dof = static_cast<int>(d.rows.size());
  s.n_pose = d.layout.n_pose();
  if (!bake)
    for (const auto& p : d.model.parameters) s.params.push_back(p.name);
  return s;
}

std::string from_joints_helpers(int n_legs) {
  return fmt::format(
      "// from_joints' joint points: P, P_dot, P_ddot of each leg.\n"
      "constexpr int kd_n_joint_points = {};\n"
      "// from_joints' non-ok return: s, sd and sdd zeroed.\n"
      "inline Status kd_fail_state(double* s, double* sd, double* sdd, Status status) noexcept {{\n"
      "  return kd_fail(s, n_state, kd_fail(sd, n_rate, kd_fail(sdd, n_rate, status)));\n"
      "}}\n",
      9 * n_legs);
}

std::string from_joints_body(const FromJointsShape& s) {
  const int k = s.n_actuators, r = s.n_dof;
  auto fail = [](const char* status) { return fmt::format(fmt::runtime(fail_all), status); };
  std::string out;
  out += "  // --- every input finite, else invalid_input ---\n";
  out += "  double input_sum = 0.0;\n";
  out += "  for (int i = 0; i < n_joints; ++i) input_sum += q[i] + qd[i] + qdd[i];\n";
  if (!s.params.empty()) {
    std::string sum;
    for (const auto& p : s.params) sum += (sum.empty() ? "" : " + ") + ("p." + p);
    out += "  input_sum += " + sum + ";\n";
  }
  out += "  if (!(input_sum - input_sum == 0.0)) return " + fail("invalid_input") + ";\n";
  out += "  // --- each leg's joint point from its joint coordinate (cos, sin of the joint angles) ---\n";
  out += "  double joint_points[kd_n_joint_points];\n";
  out += "  const Status points = fj_joint_points(q, qd, qdd, p, joint_points);\n";
  out += "  if (points != Status::ok) return kd_fail_state(s, sd, sdd, points);\n";
  out += "  // --- Newton on the closures rho_i = (|B_i - P_i|^2 - l_i^2) / (2 l_i^2), from the pose held in s ---\n";
  out += "  double pose[n_pose];\n";
  out += "  fj_guess(s, p, pose);\n";
  out += "  double pose_sum = 0.0;\n";
  out += "  for (int i = 0; i < n_pose; ++i) pose_sum += pose[i];\n";
  out += "  if (!(pose_sum - pose_sum == 0.0)) return " + fail("invalid_input") + ";\n";
  out += fmt::format("  double K[{}], rho[{}];\n", k * r, k);
  out += "  for (iterations = 0;; ++iterations) {\n";
  out += "    fj_closure(pose, q, joint_points, p, K, rho);\n";
  out += "    double residual = 0.0;\n";
  out += "    for (int i = 0; i < n_joints; ++i)\n";
  out += "      if (!(std::fabs(rho[i]) <= residual)) residual = std::fabs(rho[i]);  // NaN propagates\n";
  out += "    if (residual < from_joints_tolerance) break;\n";
  out += "    if (iterations == from_joints_max_iterations || !(residual < 1e300)) return " + fail("not_converged") +
         ";\n";
  out += square_system(s, "rho", "    ");
  out += fmt::format("    double delta[{}];\n", r);
  out += "    if (!kd_lu_solve(A, b, delta)) return " + fail("platform_singular") + ";\n";
  out += "    fj_update(pose, delta, p, pose);\n";
  out += "  }\n";
  out += "  // --- rates: K X_dot + b_v = 0, then accelerations: K X_ddot + b_a = 0 (the closures differentiated) ---\n";
  out += fmt::format("  double b_rates[{}], xdot[{}], xddot[{}];\n", k, r, r);
  out += "  fj_velocity(pose, q, qd, joint_points, p, b_rates);\n";
  out += "  {\n" + square_system(s, "b_rates", "    ");
  out += "    if (!kd_lu_solve(A, b, xdot)) return " + fail("platform_singular") + ";\n  }\n";
  out += "  fj_acceleration(pose, q, qd, qdd, joint_points, xdot, p, b_rates);\n";
  out += "  {\n" + square_system(s, "b_rates", "    ");
  out += "    if (!kd_lu_solve(A, b, xddot)) return " + fail("platform_singular") + ";\n  }\n";
  out += "  // --- every element's state at the solution ---\n";
  out += "  return fj_finish(pose, q, joint_points, xdot, xddot, p, s, sd, sdd);\n";
  return out;
}

FromJointsOps from_joints_ops(const FromJointsShape& s, const std::vector<OpCount>& steps) {
  const int k = s.n_actuators, r = s.n_dof;
  OpCount square;  // the system's assembly
  if (k > r) {
    square.mul = r * r * k + r * k;
    square.add = r * r * k + r * k;
  }
  FromJointsOps o;
  OpCount check;  // max |rho_i| and the two tests
  check.cmp = k + 2;
  o.per_iteration = steps[2];
  o.per_iteration += check;
  o.per_iteration += square;
  o.per_iteration += lu_solve_ops(r);
  o.per_iteration += steps[3];
  OpCount finite;
  finite.add = 3 * k + static_cast<int>(s.params.size()) + s.n_pose + 2;
  finite.cmp = 2;
  o.total = finite;
  o.total += steps[0];
  o.total += steps[1];
  for (int i = 0; i < from_joints_max_iterations; ++i) o.total += o.per_iteration;
  o.total += steps[2];
  o.total += check;
  for (int step : {4, 5}) {
    o.total += steps[step];
    o.total += square;
    o.total += lu_solve_ops(r);
  }
  o.total += steps[6];
  return o;
}

}  // namespace kedyn
