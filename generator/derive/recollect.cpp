#include "derive/recollect.hpp"

#include <algorithm>
#include <set>
#include <string>

#include "model/exact.hpp"

namespace kedyn {

using namespace GiNaC;

namespace {

bool is_inverse(const ex& v) {
  return is_a<power>(v) && v.op(1).is_equal(-1);
}

// e with every definition substituted back, memoised per symbol. The
// inverse of a compound value (1 / kappa) stays a symbol: below it the
// value is no longer a polynomial.
class Inliner {
 public:
  explicit Inliner(const StageProgram& P) : P_(P) {}
  ex operator()(const ex& e) {
    exmap m;
    for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (is_a<symbol>(*it) && !m.count(*it)) m[*it] = of(ex_to<symbol>(*it));
    return e.subs(m, subs_options::no_pattern);
  }

 private:
  ex of(const symbol& s) {
    const auto found = memo_.find(s);
    if (found != memo_.end()) return found->second;
    const Definition* def = P_.definition(s);
    ex r = s;
    if (def) {
      r = (*this)(def->value);
      if (is_inverse(def->value) && !is_a<symbol>(r.op(0))) r = s;
    }
    memo_[s] = r;
    return r;
  }
  const StageProgram& P_;
  std::map<ex, ex, ex_is_less> memo_;  // lookup only
};

bool is_main(const ex& f, const std::vector<symbol>& main) {
  const ex base = is_a<power>(f) ? f.op(0) : f;
  for (const auto& s : main)
    if (base.is_equal(s)) return true;
  return false;
}

// The coefficient with each s^-k of its denominator as (1/s)^k, 1/s
// interned (it is usually defined already: inv_d_LEG).
ex with_inverse_symbols(StageProgram& P, const ex& c) {
  const ex nd = c.normal().numer_denom();
  ex den = nd.op(1), inv = 1, rest = 1;
  const exvector factors = is_a<mul>(den) ? exvector(den.begin(), den.end()) : exvector{den};
  ex scale = 1;  // the denominator's number, back into the numerator's terms
  for (const auto& f : factors) {
    const ex base = is_a<power>(f) ? f.op(0) : f;
    const ex k = is_a<power>(f) ? f.op(1) : ex(1);
    if (is_a<numeric>(f))
      scale = 1 / f;
    else if (is_a<symbol>(base) && is_a<numeric>(k) && ex_to<numeric>(k).is_pos_integer())
      inv *= pow(P.intern("inv_" + ex_to<symbol>(base).get_name(), 1 / base), k);
    else
      rest *= f;
  }
  return (nd.op(0) * scale).expand() * inv / rest;
}

// Floating-point numbers, and the exact rationals of a robot file's decimal
// literals (0.866.. = 3900231685776983 / 2^52), as symbols while the
// polynomial algorithms run: normal() and factor() would otherwise write
// sums over their common denominators, integers of 2^52 and beyond.
struct FloatsAsSymbols : map_function {
  exmap back;
  std::vector<std::pair<double, symbol>> seen;
  ex operator()(const ex& e) override {
    if (is_a<numeric>(e)) {
      const numeric& n = ex_to<numeric>(e);
      const numeric big(1 << 20);
      if (n.is_rational() && abs(n.numer()) < big && n.denom() < big) return e;
      const double v = n.to_double();
      for (const auto& [value, s] : seen)
        if (value == v) return s;
      const symbol s("float_" + std::to_string(seen.size()));
      seen.emplace_back(v, s);
      back[s] = e;
      return s;
    }
    return e.map(*this);
  }
};

size_t dag_ops(const ex& e, std::set<ex, ex_is_less>& seen, ParameterOnly& parameter_only) {
  if (is_a<symbol>(e) || is_a<numeric>(e) || seen.count(e) || parameter_only(e)) return 0;
  seen.insert(e);
  size_t n = 0;
  for (size_t i = 0; i < e.nops(); ++i) n += dag_ops(e.op(i), seen, parameter_only);
  if (is_a<add>(e) || is_a<mul>(e)) return n + combine_ops(e);
  if (is_a<power>(e) && is_a<numeric>(e.op(1))) {
    const numeric k = abs(ex_to<numeric>(e.op(1)));
    return n + (k.is_integer() && k.to_int() <= 4 ? (k.to_int() + 1) / 2 : 1) + (e.op(1).info(info_flags::negative) ? 1 : 0);
  }
  return n + 1;
}

// An upper bound on the number of terms of e expanded (no cancellation),
// saturated at cap: products multiply, sums add, each shared subexpression
// is bounded once. It keeps expand() away from a long leg's explosion.
size_t expanded_terms_bound(const ex& e, size_t cap, std::map<ex, size_t, ex_is_less>& memo) {
  if (is_a<symbol>(e) || is_a<numeric>(e)) return 1;
  const auto found = memo.find(e);
  if (found != memo.end()) return found->second;
  size_t n = 0;
  if (is_a<add>(e)) {
    for (size_t i = 0; i < e.nops(); ++i) n = std::min(cap, n + expanded_terms_bound(e.op(i), cap, memo));
  } else if (is_a<mul>(e)) {
    n = 1;
    for (size_t i = 0; i < e.nops(); ++i) n = std::min(cap, n * expanded_terms_bound(e.op(i), cap, memo));
  } else if (is_a<power>(e) && e.op(1).info(info_flags::posint)) {
    const size_t b = expanded_terms_bound(e.op(0), cap, memo);
    n = 1;
    for (int k = ex_to<numeric>(e.op(1)).to_int(); k > 0 && n < cap; --k) n = std::min(cap, n * b);
  } else {
    n = 1;
  }
  memo[e] = n;
  return n;
}

}  // namespace

ParameterOnly::ParameterOnly(const StageProgram& P, const std::vector<symbol>& parameters) : P_(P) {
  for (const auto& s : parameters) memo_[s] = true;
}

bool ParameterOnly::operator()(const ex& e) {
  if (is_a<numeric>(e)) return true;
  const auto found = memo_.find(e);
  if (found != memo_.end()) return found->second;
  bool only = true;
  if (is_a<symbol>(e)) {
    const Definition* def = P_.definition(ex_to<symbol>(e));
    only = def && (*this)(def->value);
  } else {
    for (size_t i = 0; i < e.nops() && only; ++i) only = (*this)(e.op(i));
  }
  memo_[e] = only;
  return only;
}

size_t dag_ops(const std::vector<ex>& values, ParameterOnly& parameter_only) {
  std::set<ex, ex_is_less> seen;
  size_t n = 0;
  for (const auto& v : values) n += dag_ops(v, seen, parameter_only);
  return n;
}

size_t coefficient_chain_ops(const StageProgram& P, const std::vector<ex>& values, ParameterOnly& parameter_only) {
  std::set<ex, ex_is_less> seen;
  std::vector<ex> stack(values.begin(), values.end());
  size_t n = 0;
  while (!stack.empty()) {
    const ex e = stack.back();
    stack.pop_back();
    for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
      if (!is_a<symbol>(*it) || seen.count(*it)) continue;
      seen.insert(*it);
      const Definition* def = P.definition(ex_to<symbol>(*it));
      if (!def || !def->coefficient || parameter_only(*it)) continue;
      n += dag_ops({def->value}, parameter_only);
      stack.push_back(def->value);
    }
  }
  return n;
}

std::optional<ex> recollect(StageProgram& P, const ex& e, const std::vector<symbol>& main, size_t max_terms) {
  const ex inlined = Inliner(P)(e);
  std::map<ex, size_t, ex_is_less> bound_memo;  // lookup only
  if (expanded_terms_bound(inlined, 50 * max_terms, bound_memo) >= 50 * max_terms) return std::nullopt;
  FloatsAsSymbols floats;
  const ex expanded = floats(inlined.expand()).expand();
  if (expanded.is_zero()) return ex(0);
  const exvector terms = is_a<add>(expanded) ? exvector(expanded.begin(), expanded.end()) : exvector{expanded};
  if (terms.size() > max_terms) return std::nullopt;
  // The coefficient of each monomial in the main variables, in order of appearance.
  std::vector<std::pair<ex, ex>> monomials;  // (monomial, coefficient)
  std::map<ex, size_t, ex_is_less> monomial_of;  // lookup only
  for (const auto& t : terms) {
    ex mono = 1, coef = 1;
    const exvector factors = is_a<mul>(t) ? exvector(t.begin(), t.end()) : exvector{t};
    for (const auto& f : factors) (is_main(f, main) ? mono : coef) *= f;
    const auto found = monomial_of.find(mono);
    if (found != monomial_of.end()) {
      monomials[found->second].second += coef;
    } else {
      monomial_of[mono] = monomials.size();
      monomials.emplace_back(mono, coef);
    }
  }
  // Monomials grouped by their coefficient up to a rational factor (2 c and
  // -c/3 are c's group), each weighted by its factor: a group's sum then
  // factors as squares do, x^4 + 2 x^2 y^2 + y^4 = (x^2 + y^2)^2.
  struct Group { ex coefficient, monomials; };
  std::vector<Group> groups;
  std::map<ex, size_t, ex_is_less> group_of;  // lookup only
  for (const auto& [mono, c] : monomials) {
    const ex coef = c.normal();
    if (coef.is_zero()) continue;
    const ex nd = coef.numer_denom();
    const ex q = nd.op(0).expand().integer_content() / nd.op(1).expand().integer_content();
    const ex primitive = (coef / q).normal();
    auto found = group_of.find(primitive);
    if (found != group_of.end()) {
      groups[found->second].monomials += q * mono;
      continue;
    }
    found = group_of.find((-primitive).normal());
    if (found != group_of.end()) {
      groups[found->second].monomials -= q * mono;
      continue;
    }
    group_of[primitive] = groups.size();
    groups.push_back({primitive, q * mono});
  }
  ex result = 0;
  for (const auto& g : groups) result += with_inverse_symbols(P, g.coefficient) * factor(g.monomials);
  return result.subs(floats.back);
}

}  // namespace kedyn
