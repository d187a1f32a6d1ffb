#include "slp/lower.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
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
std::string fmt_double(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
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
    for (size_t i = 0; i < inputs.size(); ++i) input_of_[inputs[i].symbol] = static_cast<int>(i);
  }

  // The derivation's program: definitions, guards, A and b (LU) or the solution.
  Slp run() {
    return run_program(d_.program, d_.solution, d_.lu_solve);
  }

  // check_state: the residuals over s and sd.
  Slp run_residuals() { return run_program(d_.residual_program, d_.residuals, false); }

 private:
  Slp run_program(const StageProgram& program, const std::vector<ex>& outputs, bool lu_solve) {
    const auto& defs = program.definitions();
    const auto& guards = program.guards();
    size_t g = 0;
    for (size_t i = 0; i <= defs.size(); ++i) {
      for (; g < guards.size() && guards[g].after_definition == i; ++g) lower_guard(guards[g]);
      if (i == defs.size()) break;
      b_.set_stage(defs[i].stage);
      const int node = lower(defs[i].value);
      node_of_[defs[i].symbol] = node;
      b_.slp.names.push_back({defs[i].name, node});
    }
    b_.set_stage(Stage::solve);
    if (lu_solve) {
      LuSolve& lu = b_.slp.lu;
      // b: rows x lu_columns, row-major
      if (d_.lu_columns == 0 || d_.b.size() != d_.A.size() * d_.lu_columns)
        throw std::logic_error("lower: A and b of the LU solve disagree in size");
      lu.m = static_cast<int>(d_.lu_columns);
      lu.n = static_cast<int>(d_.A.size());
      for (const auto& row : d_.A)
        for (const auto& a : row) lu.A.push_back(lower(a));
      for (const auto& v : d_.b) lu.b.push_back(lower(v));
      for (const auto& v : d_.lu_scale) lu.scale.push_back(lower(v));
      for (const auto& v : d_.lu_offset) lu.offset.push_back(lower(v));
    }
    for (const auto& out : outputs) b_.slp.outputs.push_back(lower(out));
    return std::move(b_.slp);
  }

  // --bake folds a parameter into the program as a constant; the builder
  // then folds every operation whose operands are all constants.
  int input(int index) {
    const Input& in = d_.layout.inputs()[index];
    if (bake_ && in.array == InputArray::param) return b_.constant(d_.model.parameters[in.index].value);
    return b_.input(index);
  }

  void lower_guard(const Guard& g) {
    b_.set_stage(d_.program.definitions().empty() ? Stage::kinematics : current_stage(g));
    const int lhs = lower(g.lhs);
    const int rhs = lower(g.rhs);
    b_.slp.guards.push_back({g.status, lhs, rhs, g.description, static_cast<int>(b_.slp.nodes.size())});
  }
  Stage current_stage(const Guard& g) const {
    const auto& defs = d_.program.definitions();
    return g.after_definition == 0 ? defs.front().stage : defs[g.after_definition - 1].stage;
  }

  // Canonical form of an expression, independent of GiNaC's serial numbers
  // (which decide both its operand order and which sign a sum inside a
  // product carries: -a (x - y) or a (y - x)): e = sign * C(e), where C(e)
  // has a structural key built from names and values only. A sum is
  // normalised so that its first term (by key) is positive.
  struct Canon {
    std::uint64_t key;
    int sign;  // +1 or -1
  };

  Canon canon(const ex& e) {
    auto it = canon_.find(e);
    if (it != canon_.end()) return it->second;
    Canon c{1469598103934665603ull, 1};
    if (!has_symbols(e) && !has_opaque(e)) {
      const double v = to_double(e);  // a constant: its value decides the sign
      c.key = fnv(fnv(c.key, 'n'), fmt_double(std::fabs(v)));
      c.sign = v < 0 ? -1 : 1;
    } else if (is_a<symbol>(e)) {
      c.key = fnv(fnv(c.key, 's'), ex_to<symbol>(e).get_name());
    } else if (is_a<numeric>(e)) {
      const numeric v = ex_to<numeric>(e);
      std::ostringstream os;
      os << abs(v);
      c.key = fnv(fnv(c.key, 'n'), os.str());
      c.sign = v.is_negative() ? -1 : 1;
    } else if (is_a<add>(e)) {
      std::vector<Canon> terms;
      for (size_t i = 0; i < e.nops(); ++i) terms.push_back(canon(e.op(i)));
      std::sort(terms.begin(), terms.end(), [](const Canon& a, const Canon& b) {
        return a.key != b.key ? a.key < b.key : a.sign < b.sign;
      });
      c.sign = terms.front().sign;
      c.key = fnv(c.key, '+');
      for (const auto& t : terms) c.key = fnv(fnv(c.key, t.key), static_cast<std::uint64_t>(t.sign * c.sign + 1));
    } else if (is_a<mul>(e)) {
      std::vector<std::uint64_t> keys;
      for (size_t i = 0; i < e.nops(); ++i) {
        const Canon f = canon(e.op(i));
        c.sign *= f.sign;
        // a factor -1 only carries the sign: -x y and x y share their key
        if (!(is_a<numeric>(e.op(i)) && abs(ex_to<numeric>(e.op(i))) == 1)) keys.push_back(f.key);
      }
      std::sort(keys.begin(), keys.end());
      if (keys.size() == 1) {
        c.key = keys[0];  // -x is x with a sign
      } else {
        c.key = fnv(c.key, '*');
        for (auto k : keys) c.key = fnv(c.key, k);
      }
    } else if (is_a<power>(e)) {
      const Canon base = canon(e.op(0));
      const ex expo = e.op(1);
      c.key = fnv(fnv(fnv(c.key, '^'), base.key), canon(expo).key);
      const bool odd = is_a<numeric>(expo) && ex_to<numeric>(expo).is_odd();
      c.sign = odd ? base.sign : 1;
      if (!is_a<numeric>(expo) || !ex_to<numeric>(expo).is_integer()) {
        c.key = fnv(c.key, static_cast<std::uint64_t>(base.sign + 1));  // sqrt(-x) is not sqrt(x)
        c.sign = 1;
      }
    } else if (is_a<function>(e)) {
      c.key = fnv(fnv(c.key, 'f'), ex_to<function>(e).get_name());
      for (size_t i = 0; i < e.nops(); ++i) {
        const Canon a = canon(e.op(i));
        c.key = fnv(fnv(c.key, a.key), static_cast<std::uint64_t>(a.sign + 1));
      }
    }
    canon_[e] = c;
    return c;
  }

  std::vector<ex> sorted_operands(const ex& e) {
    std::vector<ex> ops;
    for (size_t i = 0; i < e.nops(); ++i) ops.push_back(e.op(i));
    std::stable_sort(ops.begin(), ops.end(), [this](const ex& a, const ex& b) {
      const Canon ca = canon(a), cb = canon(b);
      return ca.key != cb.key ? ca.key < cb.key : ca.sign < cb.sign;
    });
    return ops;
  }

  int lower(const ex& e) {
    const int n = lower_canonical(e);
    return canon(e).sign < 0 ? b_.neg(n) : n;
  }

  // The node of C(e) = sign(e) * e.
  int lower_canonical(const ex& e) {
    auto it = memo_.find(e);
    if (it != memo_.end()) return it->second;
    const int n = lower_uncached(e);
    memo_[e] = n;
    return n;
  }

  int lower_uncached(const ex& e) {
    if (!has_symbols(e) && !has_opaque(e)) return b_.constant(std::abs(to_double(e)));
    if (is_a<symbol>(e)) {
      if (auto it = node_of_.find(e); it != node_of_.end()) return it->second;
      if (auto it = input_of_.find(e); it != input_of_.end()) return input(it->second);
      throw std::logic_error("lower: unknown symbol " + ex_to<symbol>(e).get_name());
    }
    if (is_a<add>(e)) return lower_add(e);
    if (is_a<mul>(e) || is_a<power>(e)) return lower_product(e);
    if (is_a<function>(e)) {
      const std::string name = ex_to<function>(e).get_name();
      if (name == "kd_sign") return b_.sign(lower(e.op(0)));
      if (name == "kd_safe_div") return b_.safe_div(lower(e.op(0)), lower(e.op(1)));
      if (name == "cos") return b_.cos(lower(e.op(0)));
      if (name == "sin") return b_.sin(lower(e.op(0)));
      throw std::logic_error("lower: function " + name + " cannot reach a kernel");
    }
    throw std::logic_error("lower: unsupported expression");
  }

  static bool has_opaque(const ex& e) {
    for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (is_a<function>(*it)) {
        const std::string name = ex_to<function>(*it).get_name();
        if (name == "kd_sign" || name == "kd_safe_div" || name == "cos" || name == "sin") return true;
      }
    return false;
  }

  // C(sum): terms in key order, the first one positive.
  int lower_add(const ex& e) {
    const int overall = canon(e).sign;
    int acc = -1;
    for (const ex& t : sorted_operands(e)) {
      const int n = lower_canonical(t);
      const bool negative = canon(t).sign * overall < 0;
      acc = acc < 0 ? (negative ? b_.neg(n) : n) : negative ? b_.sub(acc, n) : b_.add(acc, n);
    }
    return acc;
  }

  int power_node(int base, long n) {  // base^n, n >= 1, by squaring
    if (n == 1) return base;
    const int half = power_node(base, n / 2);
    const int sq = b_.mul(half, half);
    return n % 2 ? b_.mul(sq, base) : sq;
  }

  // C(product) = |c| * prod C(factor), factors in key order; negative powers divide.
  int lower_product(const ex& e) {
    std::vector<ex> factors = is_a<mul>(e) ? sorted_operands(e) : std::vector<ex>{e};
    numeric coeff = 1;
    int num = -1, den = -1;
    auto times = [this](int acc, int n) { return acc < 0 ? n : b_.mul(acc, n); };
    for (const ex& f : factors) {
      if (is_a<numeric>(f)) {
        coeff *= abs(ex_to<numeric>(f));
        continue;
      }
      if (is_a<power>(f) && is_a<numeric>(f.op(1))) {
        const numeric p = ex_to<numeric>(f.op(1));
        if (p.is_integer()) {
          const int base = lower_canonical(f.op(0));
          const long n = p.to_long();
          if (n > 0) num = times(num, power_node(base, n));
          else den = times(den, power_node(base, -n));
          continue;
        }
        const int base = lower(f.op(0));
        if (p == numeric(1, 2)) { num = times(num, b_.sqrt(base)); continue; }
        if (p == numeric(-1, 2)) { den = times(den, b_.sqrt(base)); continue; }
        throw std::logic_error("lower: unsupported exponent");
      }
      num = times(num, lower_canonical(f));
    }
    const double c = to_double(coeff);
    if (num < 0) num = b_.constant(c);
    else if (c != 1) num = b_.mul(b_.constant(c), num);
    return den < 0 ? num : b_.div(num, den);
  }

  const Derivation& d_;
  SlpBuilder b_;
  bool bake_;
  std::map<ex, int, ex_is_less> input_of_, node_of_, memo_;
  std::map<ex, Canon, ex_is_less> canon_;
};

}  // namespace

Slp lower(const Derivation& d, const LowerOptions& options) { return Lowering(d, options).run(); }

Slp lower_state_residuals(const Derivation& d, const LowerOptions& options) {
  return Lowering(d, options).run_residuals();
}

}  // namespace kedyn
