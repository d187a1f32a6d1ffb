#include "opt/hoist_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "emit/emit_cpp.hpp"
#include "opt/dead_code.hpp"
#include "opt/parameter_only.hpp"
#include "report/op_count.hpp"
#include "slp/finite_check.hpp"

namespace kedyn {
namespace {

// A constant as part of an identifier: 2, 12, 0p25, m3 (never first).
std::string constant_text(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1000) return (v < 0 ? "m" : "") + std::to_string(static_cast<int>(std::fabs(v)));
  std::string s;
  for (char c : cpp_double(v)) s += c == '.' ? 'p' : c == '-' ? 'm' : c == '+' ? '_' : c;
  return s;
}

// The prepare() program, shared by every prepared function: its nodes are
// copies of hoisted nodes (identical copies once), its outputs the members.
class PrepareBuilder {
 public:
  int copy(const Node& n) {
    const auto key = std::make_tuple(static_cast<int>(n.op), n.a, n.b, n.input, n.value);
    auto it = table_.find(key);
    if (it != table_.end()) return it->second;
    prepare.nodes.push_back(n);
    const int id = static_cast<int>(prepare.nodes.size()) - 1;
    table_.emplace(key, id);
    return id;
  }
  int add(int a, int b, Stage stage) {
    Node n;
    n.op = Op::add;
    n.a = a;
    n.b = b;
    n.stage = stage;
    return copy(n);
  }
  Slp prepare;
  std::map<int, int> member_of;  // prepare() node -> member
  std::set<std::string> taken;   // member names

 private:
  std::map<std::tuple<int, int, int, int, double>, int> table_;
};

class Hoister {
 public:
  Hoister(const Layout& layout, PreparedKernel& k, PrepareBuilder& b) : layout_(layout), k_(k), b_(b) {}

  Slp run(const Slp& p, const std::string& function) {
    const size_t n = p.nodes.size();
    const std::vector<bool> po = parameter_only_nodes(p, layout_);
    // the hoisted nodes the function itself needs: used by a node it keeps, or a result
    std::vector<bool> needed(n, false);
    for (size_t i = 0; i < n; ++i) {
      const Node& x = p.nodes[i];
      if (po[i]) continue;
      if (x.a >= 0) needed[x.a] = true;
      if (x.b >= 0) needed[x.b] = true;
    }
    for (int o : p.outputs) needed[o] = true;
    p.lu.for_each_node([&](int o) { needed[o] = true; });
    for (const auto& g : p.guards) needed[g.lhs] = needed[g.rhs] = true;
    std::vector<std::string> label(n);
    for (const auto& nv : p.names)
      if (label[nv.node].empty()) label[nv.node] = nv.name;

    Slp out;
    out.lu.n = p.lu.n;
    out.lu.m = p.lu.m;
    out.finite_inputs = p.finite_inputs;
    out.prepared_base = static_cast<int>(layout_.inputs().size());
    // the parameters the function reads, summed for its finite check
    std::vector<int> params;
    for (size_t i = 0; i < n; ++i)
      if (p.nodes[i].op == Op::input && po[i]) params.push_back(p.nodes[i].input);
    std::sort(params.begin(), params.end());
    if (p.finite_inputs && !params.empty()) {
      std::vector<int> terms;
      for (int in : params) {
        Node x;
        x.op = Op::input;
        x.input = in;
        terms.push_back(b_.copy(x));
      }
      const int sum = balanced_sum(terms, 0, terms.size());
      out.finite_member = member(sum, "param_sum_" + function);
      // Where the Params program's results' test needs no parameter (each
      // reaches a result), the prepared one's needs no sum of them either:
      // the members carry a parameter's NaN as the inline values did.
      const FiniteCheck plain = plan_finite_check(p);
      out.parameters_carried =
          plain.mode == FiniteCheck::Mode::results &&
          std::none_of(plain.terms.begin(), plain.terms.end(), [&](int t) { return po[t] && p.nodes[t].op == Op::input; });
      Node x;
      x.op = Op::input;
      x.input = out.prepared_base + out.finite_member;
      out.nodes.push_back(x);
    }
    std::vector<int> index(n, -1), in_prepare(n, -1);
    for (size_t i = 0; i < n; ++i) {
      Node x = p.nodes[i];
      if (po[i] && x.op != Op::constant) {
        if (x.a >= 0) x.a = in_prepare[x.a];
        if (x.b >= 0) x.b = in_prepare[x.b];
        in_prepare[i] = b_.copy(x);
        if (!needed[i]) continue;
        Node in;
        in.op = Op::input;
        in.input = out.prepared_base + member(in_prepare[i], name_of(p, label, static_cast<int>(i)));
        in.stage = x.stage;
        index[i] = static_cast<int>(out.nodes.size());
        out.nodes.push_back(in);
        continue;
      }
      // a constant stays, and feeds prepare() too when a hoisted node uses it
      if (x.op == Op::constant) in_prepare[i] = b_.copy(x);
      if (x.a >= 0) x.a = index[x.a];
      if (x.b >= 0) x.b = index[x.b];
      index[i] = static_cast<int>(out.nodes.size());
      out.nodes.push_back(x);
    }
    for (const auto& nv : p.names)
      if (!po[nv.node]) out.names.push_back({nv.name, index[nv.node]});
    remap_statements(p, index, out);
    return out;
  }

 private:
  int balanced_sum(const std::vector<int>& t, size_t lo, size_t hi) {
    if (hi - lo == 1) return t[lo];
    const size_t mid = lo + (hi - lo + 1) / 2;
    return b_.add(balanced_sum(t, lo, mid), balanced_sum(t, mid, hi), Stage::kinematics);
  }

  // The member that holds prepare() node q, added under `name` (made unique) the first time.
  int member(int q, const std::string& name) {
    auto it = b_.member_of.find(q);
    if (it != b_.member_of.end()) return it->second;
    std::string unique = name;
    for (int k = 2; b_.taken.count(unique); ++k) unique = name + "_" + std::to_string(k);
    b_.taken.insert(unique);
    k_.members.push_back(unique);
    b_.prepare.outputs.push_back(q);
    const int m = static_cast<int>(k_.members.size()) - 1;
    b_.member_of.emplace(q, m);
    return m;
  }

  // What a hoisted node is: its definition's name, a parameter's name, or
  // its operation on its operands' names (lp_sq, half_la, mp_over_12).
  std::string name_of(const Slp& p, const std::vector<std::string>& label, int i) const {
    std::string s = describe(p, label, i, 0);
    if (s.empty() || s.size() > 40) s = "prepared_" + std::to_string(k_.members.size());
    return s;
  }

  std::string describe(const Slp& p, const std::vector<std::string>& label, int i, int depth) const {
    const Node& x = p.nodes[i];
    if (x.op == Op::input) return layout_.inputs()[x.input].local;
    if (depth > 0 && x.op == Op::constant) return constant_text(x.value);
    if (!label[i].empty()) return label[i];
    if (depth > 3) return "";
    auto d = [&](int j) { return describe(p, label, j, depth + 1); };
    const bool ca = x.a >= 0 && p.nodes[x.a].op == Op::constant, cb = x.b >= 0 && p.nodes[x.b].op == Op::constant;
    switch (x.op) {
      case Op::mul: {
        if (x.a == x.b) return (d(x.a).empty() ? "" : d(x.a) + "_sq");
        if (ca || cb) {
          const double c = p.nodes[ca ? x.a : x.b].value;
          const std::string other = d(ca ? x.b : x.a);
          if (c == 0.5) return (other.empty() ? "" : "half_" + other);
          if (c == 0.25) return (other.empty() ? "" : "quarter_" + other);
          if (c == 2) return (other.empty() ? "" : "twice_" + other);
          const double inv = 1 / c;
          if (inv == std::floor(inv) && inv < 1000) return join(other, "_over_", constant_text(inv));
          return join(other, "_times_", constant_text(c));
        }
        return join(d(x.a), "_", d(x.b));
      }
      case Op::div: return join(d(x.a), "_over_", d(x.b));
      case Op::add: return join(d(x.a), "_plus_", d(x.b));
      case Op::sub: return join(d(x.a), "_minus_", d(x.b));
      case Op::neg: return (d(x.a).empty() ? "" : "neg_" + d(x.a));
      case Op::sqrt: return (d(x.a).empty() ? "" : "sqrt_" + d(x.a));
      case Op::sign: return (d(x.a).empty() ? "" : "sign_" + d(x.a));
      case Op::safe_div: return join(d(x.a), "_over_", d(x.b));
      default: return "";
    }
  }

  // a + mid + b, or "" when an operand has no name
  static std::string join(const std::string& a, const std::string& mid, const std::string& b) {
    return a.empty() || b.empty() ? "" : a + mid + b;
  }

  const Layout& layout_;
  PreparedKernel& k_;
  PrepareBuilder& b_;
};

// 2^k (k != 0): a product by it rounds exactly as its operand does.
bool power_of_two(double v) {
  int e = 0;
  return v != 0 && std::isfinite(v) && std::fabs(std::frexp(v, &e)) == 0.5 && std::fabs(v) != 1;
}

// c (P X) -> X (P c) and (P X) c -> X (P c) for a power of two c, P
// parameter-only and the product P X used once and unnamed: P c is hoisted
// and the product by c disappears. Exact, since scaling by 2^k rounds the
// same way before or after the product (barring an intermediate that
// overflows or becomes subnormal).
Slp scale_parameters_by_powers_of_two(const Layout& layout, const Slp& p) {
  const size_t n = p.nodes.size();
  const std::vector<bool> po = parameter_only_nodes(p, layout);
  std::vector<bool> named(n, false);
  std::vector<int> uses(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const Node& x = p.nodes[i];
    if (x.a >= 0) ++uses[x.a];
    if (x.b >= 0) ++uses[x.b];
  }
  for (int o : p.outputs) ++uses[o];
  p.lu.for_each_node([&](int o) { ++uses[o]; });
  for (const auto& g : p.guards) ++uses[g.lhs], ++uses[g.rhs];
  for (const auto& nv : p.names) named[nv.node] = true;
  Slp out = p;
  out.nodes.clear();
  std::vector<int> index(n, -1), first(n + 1, -1);
  bool changed = false;
  for (size_t i = 0; i < n; ++i) {
    Node x = p.nodes[i];
    first[i] = static_cast<int>(out.nodes.size());
    if (x.op == Op::mul && !po[i]) {
      const bool ca = p.nodes[x.a].op == Op::constant && power_of_two(p.nodes[x.a].value);
      const bool cb = p.nodes[x.b].op == Op::constant && power_of_two(p.nodes[x.b].value);
      const int c = ca ? x.a : x.b, m = ca ? x.b : x.a;
      const Node& pm = p.nodes[m];
      if ((ca || cb) && pm.op == Op::mul && uses[m] == 1 && !named[m] && po[pm.a] != po[pm.b]) {
        const int param = po[pm.a] ? pm.a : pm.b, other = po[pm.a] ? pm.b : pm.a;
        Node k;
        k.op = Op::mul;
        k.a = index[param];
        k.b = index[c];
        k.stage = x.stage;
        out.nodes.push_back(k);
        x.a = index[other];
        x.b = static_cast<int>(out.nodes.size()) - 1;
        index[i] = static_cast<int>(out.nodes.size());
        out.nodes.push_back(x);
        changed = true;
        continue;
      }
    }
    if (x.a >= 0) x.a = index[x.a];
    if (x.b >= 0) x.b = index[x.b];
    index[i] = static_cast<int>(out.nodes.size());
    out.nodes.push_back(x);
  }
  if (!changed) return p;
  first[n] = static_cast<int>(out.nodes.size());
  for (auto& nv : out.names) nv.node = index[nv.node];
  for (auto& g : out.guards) {
    g.lhs = index[g.lhs];
    g.rhs = index[g.rhs];
    g.before_node = first[g.before_node];
  }
  for (int& o : out.outputs) o = index[o];
  out.lu.renumber([&](int o) { return index[o]; });
  if (p.lu.fast()) out.lu.check_before = first[p.lu.check_before];
  Slp live = eliminate_dead_code(out);
  live.finite_inputs = p.finite_inputs;
  return live;
}

}  // namespace

PreparedKernel hoist_parameters(const Layout& layout, const std::vector<KernelFunction>& all,
                                const std::vector<size_t>& functions) {
  PreparedKernel k;
  PrepareBuilder b;
  for (size_t f : functions) {
    Hoister h(layout, k, b);
    Slp program = h.run(scale_parameters_by_powers_of_two(layout, all[f].program), all[f].spec->name);
    const OpReport ops = count_ops(program);
    k.functions.push_back({f, std::move(program), ops});
  }
  k.prepare = std::move(b.prepare);
  k.prepare_ops = count_ops(k.prepare);
  return k;
}

}  // namespace kedyn
