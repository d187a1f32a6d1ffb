#include "slp/interpret.hpp"

#include "derive/derivation.hpp"
#include "slp/finite_check.hpp"
#include "slp/lu_solve.hpp"

#include <cmath>
#include <limits>

namespace kedyn {

const std::vector<double>& NumericInputs::array(InputArray a) const {
  switch (a) {
    case InputArray::s: return s;
    case InputArray::sd: return sd;
    case InputArray::sdd: return sdd;
    case InputArray::param: return params;
    case InputArray::gamma: return gamma;
    case InputArray::xdd: return xdd;
    case InputArray::wrench: return wrench;
    case InputArray::pose: return pose;
    case InputArray::twist: return twist;
    case InputArray::accel: return accel;
    case InputArray::q: return q;
    case InputArray::qd: return qd;
    case InputArray::qdd: return qdd;
    case InputArray::joint_points: return joint_points;
    case InputArray::delta: return delta;
    case InputArray::xdot: return xdot;
    case InputArray::xddot: return xddot;
  }
  return params;
}

Interpretation interpret(const Slp& p, const Layout& layout, const NumericInputs& in) {
  return interpret(p, layout, in, plan_finite_check(p));
}

Interpretation interpret(const Slp& p, const Layout& layout, const NumericInputs& in, const FiniteCheck& plan) {
  Interpretation r;
  r.values.assign(p.nodes.size(), 0.0);
  size_t g = 0;
  auto pivoted_lu = [&]() {
    std::vector<double> A, b;
    for (int o : p.lu.A) A.push_back(r.values[o]);
    for (int o : p.lu.b) b.push_back(r.values[o]);
    r.gamma.assign(p.lu.n * p.lu.m, 0.0);
    if (r.status == 0 && !lu_solve(p.lu.n, p.lu.m, A, b, platform_singular_threshold, r.gamma)) {
      r.status = 2;
      r.gamma.assign(p.lu.n * p.lu.m, 0.0);
    }
    if (r.status == 0 && p.lu.mapped())
      for (int i = 0; i < p.lu.n; ++i)
        for (int j = 0; j < p.lu.m; ++j) {
          double& x = r.gamma[i * p.lu.m + j];
          x = r.values[p.lu.scale[i]] * x + r.values[p.lu.offset[i * p.lu.m + j]];
        }
  };
  if (p.finite_inputs)
    for (const Node& n : p.nodes)
      if (n.op == Op::input) {
        const Input& input = layout.inputs()[n.input];
        if (!std::isfinite(in.array(input.array).at(input.index))) r.status = 5;
      }
  for (size_t i = 0; i <= p.nodes.size(); ++i) {
    if (p.lu.fast() && p.lu.check_before == static_cast<int>(i) && r.status == 0) {
      bool bounded = true;
      for (int l : p.lu.multipliers) bounded = bounded && std::fabs(r.values[l]) <= lu_multiplier_bound;
      if (!bounded) {  // the fixed row order is not good enough here
        const bool tested = plan.mode == FiniteCheck::Mode::results;
        if (tested)
          for (int e : plan.fallback_terms)
            if (!std::isfinite(r.values[e])) r.status = 5;
        pivoted_lu();
        if (tested && r.status == 0)
          for (double v : r.gamma)
            if (!std::isfinite(v)) r.status = 5;
        if (r.status != 0) r.gamma.assign(r.gamma.size(), 0.0);
        return r;
      }
    }
    for (; g < p.guards.size() && p.guards[g].before_node == static_cast<int>(i); ++g)
      if (r.status == 0 && !(r.values[p.guards[g].lhs] >= r.values[p.guards[g].rhs])) r.status = p.guards[g].status;
    if (i == p.nodes.size()) break;
    const Node& n = p.nodes[i];
    const double a = n.a >= 0 ? r.values[n.a] : 0, b = n.b >= 0 ? r.values[n.b] : 0;
    double v = 0;
    switch (n.op) {
      case Op::input: {
        const Input& input = layout.inputs()[n.input];
        v = in.array(input.array).at(input.index);
        break;
      }
      case Op::constant: v = n.value; break;
      case Op::add: v = a + b; break;
      case Op::sub: v = a - b; break;
      case Op::mul: v = a * b; break;
      case Op::div: v = a / b; break;
      case Op::neg: v = -a; break;
      case Op::sqrt: v = std::sqrt(a); break;
      case Op::sign: v = (a > 0) - (a < 0); break;
      case Op::safe_div: v = b != 0 ? a / b : 0; break;
      case Op::cos: v = std::cos(a); break;
      case Op::sin: v = std::sin(a); break;
    }
    r.values[i] = v;
  }
  // The kernel's test of its results (slp/finite_check.hpp): a result that
  // is not finite, from finite inputs (an overflow), is invalid_input too.
  if (r.status == 0 && plan.mode == FiniteCheck::Mode::results)
    for (int o : p.outputs)
      if (!std::isfinite(r.values[o])) r.status = 5;
  for (int o : p.outputs) r.gamma.push_back(r.status == 0 ? r.values[o] : 0.0);
  if (p.lu.n > 0 && !p.lu.fast()) pivoted_lu();
  if (r.status != 0) r.gamma.assign(r.gamma.size(), 0.0);
  return r;
}

double named_value(const Slp& p, const Interpretation& r, const std::string& name) {
  for (const auto& nv : p.names)
    if (nv.name == name) return r.values[nv.node];
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace kedyn
