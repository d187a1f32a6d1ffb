#include "report/op_count.hpp"

#include <algorithm>

#include "emit/lu_source.hpp"
#include "slp/finite_check.hpp"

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
  // The finite check (slp/finite_check.hpp): n terms cost n - 1 additions,
  // one subtraction and one comparison (v - v == 0): every input read, or the
  // results and the inputs that reach none of them.
  const FiniteCheck check = plan_finite_check(p);
  if (!check.terms.empty()) {
    r.stages[static_cast<int>(Stage::kinematics)].add += static_cast<int>(check.terms.size());
    ++r.stages[static_cast<int>(Stage::kinematics)].cmp;
  }
  // The pivoted LU runs only as the fast path's fallback; its bound check is one comparison per multiplier.
  if (p.lu.fast()) r.stages[static_cast<int>(Stage::solve)].cmp += static_cast<int>(p.lu.multipliers.size());
  else if (p.lu.n > 0) {
    r.stages[static_cast<int>(Stage::solve)] += lu_solve_ops(p.lu.n, p.lu.m);
    if (p.lu.mapped()) {  // the output map: one product and one sum per entry
      r.stages[static_cast<int>(Stage::solve)].mul += p.lu.n * p.lu.m;
      r.stages[static_cast<int>(Stage::solve)].add += p.lu.n * p.lu.m;
    }
  }
  for (const auto& s : r.stages) r.total += s;
  return r;
}

}  // namespace kedyn
