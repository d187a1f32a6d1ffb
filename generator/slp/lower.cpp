#include "slp/lower.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "derive/functions.hpp"
#include "model/exact.hpp"

namespace kedyn {
namespace {

using namespace GiNaC;

std::uint64_t fnv(std::uint64_t h, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) {
    h ^= (v >> (8 * i)) & 0xff;
    h *= 1099511628211ull;
  }
  return h;
}
std::uint64_t fnv(std::uint64_t h, const std::string& s) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

class Lowering {
 public:
  Lowering(const Derivation& d, const LowerOptions& o) : d_(d), b_(o.cse), bake_(o.bake) {
    const auto& inputs = d.layout.inputs();
    for (size_t i = 0; i < inputs.size(); ++i) {
      if (inputs[i].array == InputArray::param && bake_)
        bake_values_[inputs[i].symbol] = exact_from_double(d.model.parameters[inputs[i].index].value);
      else
        input_of_[inputs[i].symbol] = static_cast<int>(i);
    }
  }

  Slp run() {
    const auto& defs = d_.program.definitions();
    const auto& guards = d_.program.guards();
    size_t g = 0;
    for (size_t i = 0; i <= defs.size(); ++i) {
      for (; g < guards.size() && guards[g].after_definition == i; ++g) lower_guard(guards[g]);
      if (i == defs.size()) break;
      b_.set_stage(defs[i].stage);
      const int node = lower(value_of(defs[i].value));
      node_of_[defs[i].symbol] = node;
      b_.slp.names.push_back({defs[i].name, node});
    }
    b_.set_stage(Stage::solve);
    for (const auto& gamma : d_.gamma) b_.slp.outputs.push_back(lower(value_of(gamma)));
    return std::move(b_.slp);
  }

 private:
  ex value_of(const ex& e) const { return bake_ ? e.subs(bake_values_) : e; }

  void lower_guard(const Guard& g) {
    b_.set_stage(d_.program.definitions().empty() ? Stage::kinematics : current_stage(g));
    const int lhs = lower(value_of(g.lhs));
    const int rhs = lower(value_of(g.rhs));
    b_.slp.guards.push_back({g.status, lhs, rhs, g.description, static_cast<int>(b_.slp.nodes.size())});
  }
  Stage current_stage(const Guard& g) const {
    const auto& defs = d_.program.definitions();
    return g.after_definition == 0 ? defs.front().stage : defs[g.after_definition - 1].stage;
  }

  // Deterministic structural key: independent of GiNaC's serial numbers.
  std::uint64_t key(const ex& e) {
    auto it = keys_.find(e);
    if (it != keys_.end()) return it->second;
    std::uint64_t h = 1469598103934665603ull;
    if (is_a<symbol>(e)) {
      h = fnv(fnv(h, 's'), ex_to<symbol>(e).get_name());
    } else if (is_a<numeric>(e)) {
      std::ostringstream os;
      os << e;
      h = fnv(fnv(h, 'n'), os.str());
    } else {
      std::vector<std::uint64_t> children;
      for (size_t i = 0; i < e.nops(); ++i) children.push_back(key(e.op(i)));
      char tag = 'f';
      if (is_a<add>(e)) tag = '+';
      else if (is_a<mul>(e)) tag = '*';
      else if (is_a<power>(e)) tag = '^';
      if (tag == '+' || tag == '*') std::sort(children.begin(), children.end());
      h = fnv(h, static_cast<std::uint64_t>(tag));
      if (is_a<function>(e)) h = fnv(h, ex_to<function>(e).get_name());
      for (auto c : children) h = fnv(h, c);
    }
    keys_[e] = h;
    return h;
  }

  std::vector<ex> sorted_operands(const ex& e) {
    std::vector<ex> ops;
    for (size_t i = 0; i < e.nops(); ++i) ops.push_back(e.op(i));
    std::stable_sort(ops.begin(), ops.end(), [this](const ex& a, const ex& b) { return key(a) < key(b); });
    return ops;
  }

  int constant(const ex& e) { return b_.constant(to_double(e)); }

  int lower(const ex& e) {
    auto it = memo_.find(e);
    if (it != memo_.end()) return it->second;
    const int n = lower_uncached(e);
    memo_[e] = n;
    return n;
  }

  int lower_uncached(const ex& e) {
    if (!has_symbols(e) && !has_opaque(e)) return constant(e);
    if (is_a<symbol>(e)) {
      if (auto it = node_of_.find(e); it != node_of_.end()) return it->second;
      if (auto it = input_of_.find(e); it != input_of_.end()) return b_.input(it->second);
      throw std::logic_error("lower: unknown symbol " + ex_to<symbol>(e).get_name());
    }
    if (is_a<add>(e)) return lower_add(e);
    if (is_a<mul>(e) || is_a<power>(e)) return lower_product(e);
    if (is_a<function>(e)) {
      const std::string name = ex_to<function>(e).get_name();
      if (name == "kd_sign") return b_.sign(lower(e.op(0)));
      if (name == "kd_safe_div") return b_.safe_div(lower(e.op(0)), lower(e.op(1)));
      throw std::logic_error("lower: function " + name + " cannot reach a kernel");
    }
    throw std::logic_error("lower: unsupported expression");
  }

  static bool has_opaque(const ex& e) {
    for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (is_a<function>(*it)) {
        const std::string name = ex_to<function>(*it).get_name();
        if (name == "kd_sign" || name == "kd_safe_div") return true;
      }
    return false;
  }

  // A term of a sum as (magnitude, negative?).
  std::pair<ex, bool> split_sign(const ex& t) {
    if (is_a<numeric>(t) && ex_to<numeric>(t).is_negative()) return {-t, true};
    if (is_a<mul>(t)) {
      const ex c = t.op(t.nops() - 1);
      if (is_a<numeric>(c) && ex_to<numeric>(c).is_negative()) return {-t, true};
    }
    return {t, false};
  }

  int lower_add(const ex& e) {
    int acc = -1;
    bool acc_negative = false;
    for (const ex& t : sorted_operands(e)) {
      auto [mag, negative] = split_sign(t);
      const int n = lower(mag);
      if (acc < 0) {
        acc = n;
        acc_negative = negative;
      } else if (acc_negative) {
        acc = negative ? b_.add(acc, n) : b_.sub(n, acc);
        acc_negative = negative;
      } else {
        acc = negative ? b_.sub(acc, n) : b_.add(acc, n);
      }
    }
    return acc_negative ? b_.neg(acc) : acc;
  }

  int power_node(int base, long n) {  // base^n, n >= 1, by squaring
    if (n == 1) return base;
    const int half = power_node(base, n / 2);
    const int sq = b_.mul(half, half);
    return n % 2 ? b_.mul(sq, base) : sq;
  }

  int lower_product(const ex& e) {
    std::vector<ex> factors = is_a<mul>(e) ? sorted_operands(e) : std::vector<ex>{e};
    numeric coeff = 1;
    int num = -1, den = -1;
    auto times = [this](int acc, int n) { return acc < 0 ? n : b_.mul(acc, n); };
    for (const ex& f : factors) {
      if (is_a<numeric>(f)) {
        coeff *= ex_to<numeric>(f);
        continue;
      }
      if (is_a<power>(f) && is_a<numeric>(f.op(1))) {
        const numeric p = ex_to<numeric>(f.op(1));
        const int base = lower(f.op(0));
        if (p.is_integer()) {
          const long n = p.to_long();
          if (n > 0) num = times(num, power_node(base, n));
          else den = times(den, power_node(base, -n));
          continue;
        }
        if (p == numeric(1, 2)) { num = times(num, b_.sqrt(base)); continue; }
        if (p == numeric(-1, 2)) { den = times(den, b_.sqrt(base)); continue; }
        throw std::logic_error("lower: unsupported exponent");
      }
      num = times(num, lower(f));
    }
    const double c = to_double(coeff);
    if (num < 0) num = b_.constant(c);
    else if (c != 1) num = b_.mul(b_.constant(c), num);
    return den < 0 ? num : b_.div(num, den);
  }

  const Derivation& d_;
  SlpBuilder b_;
  bool bake_;
  exmap bake_values_;
  std::map<ex, int, ex_is_less> input_of_, node_of_, memo_;
  std::map<ex, std::uint64_t, ex_is_less> keys_;
};

}  // namespace

Slp lower(const Derivation& d, const LowerOptions& options) { return Lowering(d, options).run(); }

}  // namespace kedyn
