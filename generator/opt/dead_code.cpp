#include "opt/dead_code.hpp"

namespace kedyn {

std::vector<bool> live_nodes(const Slp& p) {
  std::vector<bool> live(p.nodes.size(), false);
  for (int o : p.outputs) live[o] = true;
  p.lu.for_each_node([&](int o) { live[o] = true; });
  for (const auto& g : p.guards) live[g.lhs] = live[g.rhs] = true;
  for (size_t i = p.nodes.size(); i-- > 0;) {
    if (!live[i]) continue;
    const Node& n = p.nodes[i];
    if (n.a >= 0) live[n.a] = true;
    if (n.b >= 0) live[n.b] = true;
  }
  return live;
}

Slp eliminate_dead_code(const Slp& p) {
  const std::vector<bool> live = live_nodes(p);
  std::vector<int> index(p.nodes.size(), -1);
  Slp out;
  for (size_t i = 0; i < p.nodes.size(); ++i) {
    if (!live[i]) continue;
    Node n = p.nodes[i];
    if (n.a >= 0) n.a = index[n.a];
    if (n.b >= 0) n.b = index[n.b];
    index[i] = static_cast<int>(out.nodes.size());
    out.nodes.push_back(n);
  }
  for (const auto& nv : p.names)
    if (live[nv.node]) out.names.push_back({nv.name, index[nv.node]});
  out.lu.n = p.lu.n;
  out.lu.m = p.lu.m;
  remap_statements(p, index, out);
  return out;
}

void remap_statements(const Slp& p, const std::vector<int>& index, Slp& out) {
  auto position = [&](int before_node) {
    for (size_t i = static_cast<size_t>(before_node); i < p.nodes.size(); ++i)
      if (index[i] >= 0) return index[i];
    return static_cast<int>(out.nodes.size());
  };
  for (auto g : p.guards) {
    g.lhs = index[g.lhs];
    g.rhs = index[g.rhs];
    g.before_node = position(g.before_node);
    out.guards.push_back(g);
  }
  for (int o : p.outputs) out.outputs.push_back(index[o]);
  out.lu = p.lu;
  out.lu.renumber([&](int o) { return index[o]; });
  out.lu.check_before = p.lu.fast() ? position(p.lu.check_before) : -1;
}

}  // namespace kedyn
