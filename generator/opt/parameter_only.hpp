// Parameter-only values: a run-time parameter, a constant, or an operation
// of such values. prepare() computes them once (opt/hoist_parameters), and
// reassociation treats them as coefficients (opt/reassociate).
#pragma once

#include <vector>

#include "derive/layout.hpp"
#include "slp/slp.hpp"

namespace kedyn {

// Node x, given the answer for the nodes before it.
inline bool parameter_only(const Node& x, const Layout& layout, const std::vector<bool>& before) {
  if (x.op == Op::input) return layout.inputs()[x.input].array == InputArray::param;
  if (x.op == Op::constant) return true;
  return before[x.a] && (x.b < 0 || before[x.b]);
}

// Every node of p.
inline std::vector<bool> parameter_only_nodes(const Slp& p, const Layout& layout) {
  std::vector<bool> po;
  po.reserve(p.nodes.size());
  for (const Node& x : p.nodes) po.push_back(parameter_only(x, layout, po));
  return po;
}

}  // namespace kedyn
