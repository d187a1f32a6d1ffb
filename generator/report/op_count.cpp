#include "report/op_count.hpp"

#include <algorithm>

#include "emit/lu_source.hpp"

namespace kedyn {

OpCount& OpCount::operator+=(const OpCount& o) {
  add += o.add;
  mul += o.mul;
  div += o.div;
  sqrt += o.sqrt;
  fn += o.fn;
  cmp += o.cmp;
  trig += o.trig;
  return *this;
}

OpReport count_ops(const Slp& p) {
  OpReport r;
  for (const Node& n : p.nodes) {
    OpCount& c = r.stages[static_cast<int>(n.stage)];
    switch (n.op) {
      case Op::add: case Op::sub: ++c.add; break;
      case Op::mul: ++c.mul; break;
      case Op::div: ++c.div; break;
      case Op::sqrt: ++c.sqrt; break;
      case Op::sign: ++c.fn; break;
      case Op::safe_div: ++c.div; ++c.cmp; break;
      case Op::cos: case Op::sin: ++c.trig; break;
      case Op::input: case Op::constant: case Op::neg: break;
    }
  }
  for (const auto& g : p.guards) ++r.stages[static_cast<int>(p.nodes[g.lhs].stage)].cmp;
  if (p.finite_inputs) {
    // n - 1 additions sum the n inputs, one subtraction and one comparison test the sum (v - v == 0)
    // (a prepared program sums its other inputs and one member, prepare()'s sum of the parameters)
    const int n = static_cast<int>(std::count_if(p.nodes.begin(), p.nodes.end(), [&p](const Node& node) {
      return node.op == Op::input && (!p.is_prepared_input(node) || node.input - p.prepared_base == p.finite_member);
    }));
    if (n > 0) {
      r.stages[static_cast<int>(Stage::kinematics)].add += n;
      ++r.stages[static_cast<int>(Stage::kinematics)].cmp;
    }
  }
  // The pivoted LU runs only as the fast path's fallback; its bound check is one comparison per multiplier.
  if (p.lu.fast()) r.stages[static_cast<int>(Stage::solve)].cmp += static_cast<int>(p.lu.multipliers.size());
  else if (p.lu.n > 0) r.stages[static_cast<int>(Stage::solve)] += lu_solve_ops(p.lu.n, p.lu.m);
  for (const auto& s : r.stages) r.total += s;
  return r;
}

}  // namespace kedyn
