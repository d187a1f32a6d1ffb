#include "slp/slp.hpp"

#include <cmath>
#include <cstring>
#include <utility>

namespace kedyn {
namespace {

bool commutative(Op op) { return op == Op::add || op == Op::mul; }

std::string key_of(const Node& n) {
  std::string k(1, static_cast<char>(n.op));
  auto put = [&k](const void* p, size_t len) { k.append(static_cast<const char*>(p), len); };
  if (n.op == Op::constant) put(&n.value, sizeof n.value);  // exact bits
  else if (n.op == Op::input) put(&n.input, sizeof n.input);
  else {
    put(&n.a, sizeof n.a);
    put(&n.b, sizeof n.b);
  }
  return k;
}

}  // namespace

SlpBuilder::SlpBuilder(Slp existing) : slp(std::move(existing)), cse_(true) {
  for (size_t i = 0; i < slp.nodes.size(); ++i) table_.emplace(key_of(slp.nodes[i]), static_cast<int>(i));
}

int SlpBuilder::make(Node n) {
  if (commutative(n.op) && n.b < n.a) std::swap(n.a, n.b);
  n.stage = stage_;
  if (cse_ || n.op == Op::input || n.op == Op::constant) {
    const std::string k = key_of(n);
    auto it = table_.find(k);
    if (it != table_.end()) return it->second;
    slp.nodes.push_back(n);
    table_.emplace(k, static_cast<int>(slp.nodes.size()) - 1);
    return static_cast<int>(slp.nodes.size()) - 1;
  }
  slp.nodes.push_back(n);
  return static_cast<int>(slp.nodes.size()) - 1;
}

int SlpBuilder::input(int index) {
  Node n;
  n.op = Op::input;
  n.input = index;
  return make(n);
}

int SlpBuilder::constant(double v) {
  if (v == 0) v = 0;  // one zero: -0.0 and 0.0 are the same constant
  Node n;
  n.op = Op::constant;
  n.value = v;
  return make(n);
}

int SlpBuilder::neg(int a) {
  const Node& na = slp.nodes[a];
  if (na.op == Op::constant) return constant(-na.value);
  if (na.op == Op::neg) return na.a;
  if (na.op == Op::sub) return sub(na.b, na.a);
  Node n;
  n.op = Op::neg;
  n.a = a;
  return make(n);
}

int SlpBuilder::add(int a, int b) {
  const Node na = slp.nodes[a], nb = slp.nodes[b];
  if (na.op == Op::constant && nb.op == Op::constant) return constant(na.value + nb.value);
  if (is_constant(a, 0)) return b;
  if (is_constant(b, 0)) return a;
  if (nb.op == Op::neg) return sub(a, nb.a);
  if (na.op == Op::neg) return sub(b, na.a);
  Node n;
  n.op = Op::add;
  n.a = a;
  n.b = b;
  return make(n);
}

int SlpBuilder::sub(int a, int b) {
  const Node na = slp.nodes[a], nb = slp.nodes[b];
  if (na.op == Op::constant && nb.op == Op::constant) return constant(na.value - nb.value);
  if (is_constant(b, 0)) return a;
  if (is_constant(a, 0)) return neg(b);
  if (a == b) return constant(0);
  if (nb.op == Op::neg) return add(a, nb.a);
  if (na.op == Op::neg) return neg(add(na.a, b));
  Node n;
  n.op = Op::sub;
  n.a = a;
  n.b = b;
  return make(n);
}

int SlpBuilder::mul(int a, int b) {
  const Node na = slp.nodes[a], nb = slp.nodes[b];
  if (na.op == Op::constant && nb.op == Op::constant) return constant(na.value * nb.value);
  if (is_constant(a, 0) || is_constant(b, 0)) return constant(0);
  if (is_constant(a, 1)) return b;
  if (is_constant(b, 1)) return a;
  if (is_constant(a, -1)) return neg(b);
  if (is_constant(b, -1)) return neg(a);
  // Negations move outward, where they are free (and CSE sees through them).
  if (na.op == Op::neg) return neg(mul(na.a, b));
  if (nb.op == Op::neg) return neg(mul(a, nb.a));
  if (na.op == Op::constant && na.value < 0) return neg(mul(constant(-na.value), b));
  if (nb.op == Op::constant && nb.value < 0) return neg(mul(a, constant(-nb.value)));
  // c1 (c2 x) = (c1 c2) x: constants gather into one factor (--bake, literal halves).
  if (na.op == Op::constant || nb.op == Op::constant) {
    const Node& c = na.op == Op::constant ? na : nb;
    const Node& other = na.op == Op::constant ? nb : na;
    if (other.op == Op::mul) {
      const Node& oa = slp.nodes[other.a];
      const Node& ob = slp.nodes[other.b];
      if (oa.op == Op::constant) return mul(constant(c.value * oa.value), other.b);
      if (ob.op == Op::constant) return mul(constant(c.value * ob.value), other.a);
    }
  }
  Node n;
  n.op = Op::mul;
  n.a = a;
  n.b = b;
  return make(n);
}

int SlpBuilder::div(int a, int b) {
  const Node na = slp.nodes[a], nb = slp.nodes[b];
  if (is_constant(a, 0)) return constant(0);
  if (is_constant(b, 1)) return a;
  if (na.op == Op::constant && nb.op == Op::constant) return constant(na.value / nb.value);
  if (na.op == Op::neg) return neg(div(na.a, b));
  if (nb.op == Op::neg) return neg(div(a, nb.a));
  Node n;
  n.op = Op::div;
  n.a = a;
  n.b = b;
  return make(n);
}

int SlpBuilder::sqrt(int a) {
  const Node& na = slp.nodes[a];
  if (na.op == Op::constant) return constant(std::sqrt(na.value));
  Node n;
  n.op = Op::sqrt;
  n.a = a;
  return make(n);
}

int SlpBuilder::cos(int a) {
  const Node& na = slp.nodes[a];
  if (na.op == Op::constant) return constant(std::cos(na.value));
  Node n;
  n.op = Op::cos;
  n.a = a;
  return make(n);
}

int SlpBuilder::sin(int a) {
  const Node& na = slp.nodes[a];
  if (na.op == Op::constant) return constant(std::sin(na.value));
  Node n;
  n.op = Op::sin;
  n.a = a;
  return make(n);
}

int SlpBuilder::sign(int a) {
  const Node& na = slp.nodes[a];
  if (na.op == Op::constant) return constant(na.value > 0 ? 1.0 : na.value < 0 ? -1.0 : 0.0);
  if (na.op == Op::neg) return neg(sign(na.a));
  Node n;
  n.op = Op::sign;
  n.a = a;
  return make(n);
}

int SlpBuilder::safe_div(int a, int b) {
  if (is_constant(a, 0)) return constant(0);
  Node n;
  n.op = Op::safe_div;
  n.a = a;
  n.b = b;
  return make(n);
}

}  // namespace kedyn

namespace kedyn {

std::string dump(const Slp& p) {
  static const char* names[] = {"input", "const", "add", "sub", "mul", "div", "neg", "sqrt", "sign", "safe_div", "cos", "sin"};
  std::vector<std::string> label(p.nodes.size());
  for (const auto& nv : p.names)
    if (label[nv.node].empty()) label[nv.node] = nv.name;
  std::string out;
  size_t g = 0;
  for (size_t i = 0; i <= p.nodes.size(); ++i) {
    for (; g < p.guards.size() && p.guards[g].before_node == static_cast<int>(i); ++g)
      out += "guard n" + std::to_string(p.guards[g].lhs) + " < n" + std::to_string(p.guards[g].rhs) + " -> " +
             std::to_string(p.guards[g].status) + "\n";
    if (i == p.nodes.size()) break;
    const Node& n = p.nodes[i];
    out += "n" + std::to_string(i) + " = " + names[static_cast<int>(n.op)];
    if (n.op == Op::constant) out += " " + std::to_string(n.value);
    if (n.op == Op::input) out += " #" + std::to_string(n.input);
    if (n.a >= 0) out += " n" + std::to_string(n.a);
    if (n.b >= 0) out += " n" + std::to_string(n.b);
    out += std::string("  [") + stage_name(n.stage) + "] " + label[i] + "\n";
  }
  for (size_t k = 0; k < p.outputs.size(); ++k) out += "gamma" + std::to_string(k) + " = n" + std::to_string(p.outputs[k]) + "\n";
  return out;
}

}  // namespace kedyn
