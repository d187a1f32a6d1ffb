#include "slp/finite_check.hpp"
#include <algorithm>

namespace kedyn {
namespace {

// The inputs the up-front test reads: every input node, of a prepared
// program's members only prepare()'s sum of the parameters (the members may
// overflow where the Params function's inline values would too).
bool tested_input(const Slp& p, const Node& n) {
  return n.op == Op::input && (!p.is_prepared_input(n) || n.input - p.prepared_base == p.finite_member);
}

// Backwards from `roots` along the edges that carry a non-finite value:
// the roots (no constants, once each), then the inputs that reach none.
std::vector<int> carried_terms(const Slp& p, const std::vector<int>& roots, const std::vector<int>& inputs) {
  std::vector<char> carries(p.nodes.size(), 0);
  for (int o : roots) carries[o] = 1;
  for (size_t k = p.nodes.size(); k-- > 0;) {
    if (!carries[k]) continue;
    const Node& n = p.nodes[k];
    switch (n.op) {
      case Op::add: case Op::sub: case Op::mul:
        carries[n.a] = carries[n.b] = 1;
        break;
      case Op::div:  // the numerator only: x / inf = 0
        carries[n.a] = 1;
        break;
      case Op::neg: case Op::sqrt: case Op::cos: case Op::sin:
        carries[n.a] = 1;
        break;
      case Op::sign: case Op::safe_div: case Op::input: case Op::constant:
        break;
    }
  }
  std::vector<int> terms;
  for (int o : roots)
    if (p.nodes[o].op != Op::constant && std::find(terms.begin(), terms.end(), o) == terms.end()) terms.push_back(o);
  for (int i : inputs)
    // prepare()'s sum of the parameters feeds no result: needed unless they reach one
    if (p.is_prepared_input(p.nodes[i]) ? !p.parameters_carried : !carries[i]) terms.push_back(i);
  return terms;
}

}  // namespace

FiniteCheck plan_finite_check(const Slp& p) {
  FiniteCheck c;
  if (!p.finite_inputs) return c;
  for (size_t i = 0; i < p.nodes.size(); ++i)
    if (tested_input(p, p.nodes[i])) c.all_inputs.push_back(static_cast<int>(i));
  c.mode = FiniteCheck::Mode::inputs;
  c.terms = c.all_inputs;
  if (p.outputs.empty() || (p.lu.n > 0 && !p.lu.fast())) return c;
  std::vector<int> terms = carried_terms(p, p.outputs, c.all_inputs);
  if (terms.size() >= c.all_inputs.size()) return c;
  c.mode = FiniteCheck::Mode::results;
  c.terms = std::move(terms);
  if (p.lu.fast()) {
    std::vector<int> entries = p.lu.A;
    entries.insert(entries.end(), p.lu.b.begin(), p.lu.b.end());
    c.fallback_terms = carried_terms(p, entries, c.all_inputs);
  }
  return c;
}

}  // namespace kedyn
