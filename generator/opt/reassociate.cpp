#include "opt/reassociate.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <memory>
#include <tuple>

#include "opt/dead_code.hpp"
#include "opt/parameter_only.hpp"

namespace kedyn {
namespace {

bool is_tree_op(Op op) { return op == Op::add || op == Op::sub || op == Op::mul || op == Op::neg; }

// A constant times parameter-only values (new-program nodes, sorted).
struct Coef {
  double k = 1;
  std::vector<int> params;
  bool trivial() const { return std::fabs(k) == 1 && params.empty(); }
};

Coef times(const Coef& a, const Coef& b) {
  Coef c;
  c.k = a.k * b.k;
  std::merge(a.params.begin(), a.params.end(), b.params.begin(), b.params.end(), std::back_inserter(c.params));
  return c;
}

struct Sum;
struct Factor {
  int leaf = -1;             // a new-program node, or
  std::shared_ptr<Sum> sum;  // a sum of its own
};
struct Term {
  Coef c;
  std::vector<Factor> factors;  // none: the term is its coefficient
};
struct Sum {
  std::vector<Term> terms;
};

// Whether a coefficient multiplies s at no cost: every term carries a
// coefficient already (or a sum that takes it for free).
bool takes_coef_free(const Sum& s) {
  for (const Term& t : s.terms) {
    if (t.factors.empty() || !t.c.trivial()) continue;
    bool inner = false;
    for (const Factor& f : t.factors) inner = inner || (f.sum && takes_coef_free(*f.sum));
    if (!inner) return false;
  }
  return true;
}

// A coefficient and one factor of a term, by old-program nodes: |k|, the
// coefficient's parameter-only values, the factor.
using CoefFactor = std::tuple<double, std::vector<int>, int>;
// How many terms of the program carry each coefficient-factor pair.
using PairCounts = std::map<CoefFactor, int>;

class Reassociation {
 public:
  // counts: null on a first pass, which fills pairs_; else the first pass's
  // counts, by which a term's coefficient multiplies the factor it shares
  // with the most other terms first.
  Reassociation(const Slp& p, const Layout& layout, bool parameters_free, const PairCounts* counts)
      : p_(p), layout_(layout), free_(parameters_free), po_(parameter_only_nodes(p, layout)),
        index_(p.nodes.size(), -1), counts_(counts) {
    const size_t n = p.nodes.size();
    std::vector<int> uses(n, 0), user(n, -1);
    auto use = [&](int v, int by) {
      ++uses[v];
      user[v] = by;
    };
    for (size_t i = 0; i < n; ++i) {
      if (p.nodes[i].a >= 0) use(p.nodes[i].a, static_cast<int>(i));
      if (p.nodes[i].b >= 0) use(p.nodes[i].b, static_cast<int>(i));
    }
    for (int o : p.outputs) use(o, -1);
    p.lu.for_each_node([&](int o) { use(o, -1); });
    for (const auto& g : p.guards) use(g.lhs, -1), use(g.rhs, -1);
    // interior: part of its single user's tree (a parameter-only value is
    // a tree of its own, a coefficient of the trees that read it)
    interior_.assign(n, false);
    for (size_t i = 0; i < n; ++i)
      interior_[i] = uses[i] == 1 && user[i] >= 0 && is_tree_op(p.nodes[i].op) &&
                     is_tree_op(p.nodes[user[i]].op) && (!free_ || po_[i] == po_[user[i]]);
  }

  Slp run() {
    std::vector<int> start(p_.nodes.size() + 1);
    for (size_t i = 0; i < p_.nodes.size(); ++i) {
      start[i] = static_cast<int>(b_.slp.nodes.size());
      if (interior_[i]) continue;
      b_.set_stage(p_.nodes[i].stage);
      index_[i] = build(static_cast<int>(i));
      if (old_of_.size() <= static_cast<size_t>(index_[i])) old_of_.resize(index_[i] + 1, -1);
      if (old_of_[index_[i]] < 0) old_of_[index_[i]] = static_cast<int>(i);
    }
    start[p_.nodes.size()] = static_cast<int>(b_.slp.nodes.size());
    Slp out = std::move(b_.slp);
    for (const auto& nv : p_.names)
      if (index_[nv.node] >= 0) out.names.push_back({nv.name, index_[nv.node]});
    for (auto g : p_.guards) {
      g.lhs = index_[g.lhs];
      g.rhs = index_[g.rhs];
      g.before_node = start[g.before_node];
      out.guards.push_back(g);
    }
    auto remap = [&](const std::vector<int>& v) {
      std::vector<int> r;
      for (int o : v) r.push_back(index_[o]);
      return r;
    };
    out.outputs = remap(p_.outputs);
    out.lu = p_.lu;
    out.lu.renumber([&](int o) { return index_[o]; });
    if (p_.lu.fast()) out.lu.check_before = start[p_.lu.check_before];
    out.finite_inputs = p_.finite_inputs;
    out.prepared_base = p_.prepared_base;
    out.finite_member = p_.finite_member;
    out.parameters_carried = p_.parameters_carried;
    return out;
  }

  const PairCounts& pairs() const { return pairs_; }

 private:
  // The new node of old node i, not interior.
  int build(int i) {
    const Node& x = p_.nodes[i];
    auto at = [&](int old) { return index_[old]; };
    switch (x.op) {
      case Op::input: return b_.input(x.input);
      case Op::constant: return b_.constant(x.value);
      case Op::div: return b_.div(at(x.a), at(x.b));
      case Op::sqrt: return b_.sqrt(at(x.a));
      case Op::sign: return b_.sign(at(x.a));
      case Op::safe_div: return b_.safe_div(at(x.a), at(x.b));
      case Op::cos: return b_.cos(at(x.a));
      case Op::sin: return b_.sin(at(x.a));
      default: break;
    }
    region_po_ = po_[i];
    Sum s = sum_of(i);
    Term root;
    if (s.terms.size() == 1) root = std::move(s.terms[0]);
    else root.factors.push_back(as_factor(std::move(s), root.c));
    const Signed v = emit_term(root, Coef{});
    return v.negative ? b_.neg(v.node) : v.node;
  }

  // Old node i as a sum of terms.
  Sum sum_of(int i) {
    const Node& x = p_.nodes[i];
    switch (x.op) {
      case Op::neg: {
        Sum s = operand(x.a);
        for (Term& t : s.terms) t.c.k = -t.c.k;
        return s;
      }
      case Op::add:
      case Op::sub: {
        Sum s = operand(x.a);
        Sum r = operand(x.b);
        for (Term& t : r.terms) {
          if (x.op == Op::sub) t.c.k = -t.c.k;
          s.terms.push_back(std::move(t));
        }
        return s;
      }
      case Op::mul: {
        Term t;
        for (int side : {x.a, x.b}) {
          Sum s = operand(side);
          if (s.terms.size() == 1) {
            Term& u = s.terms[0];
            t.c = times(t.c, u.c);
            for (Factor& f : u.factors) t.factors.push_back(std::move(f));
          } else {
            t.factors.push_back(as_factor(std::move(s), t.c));
          }
        }
        return Sum{{std::move(t)}};
      }
      default: break;
    }
    Term t;
    t.factors.push_back({index_[i], nullptr});
    return Sum{{std::move(t)}};
  }

  // An operand of a tree node: a constant, a parameter-only coefficient, a
  // part of the tree, or a leaf (a shared value, an input, a division...).
  Sum operand(int i) {
    const Node& x = p_.nodes[i];
    Term t;
    if (x.op == Op::constant) {
      t.c.k = x.value;
    } else if (free_ && !region_po_ && po_[i]) {
      t.c.params.push_back(index_[i]);
    } else if (interior_[i]) {
      return sum_of(i);
    } else {
      t.factors.push_back({index_[i], nullptr});
    }
    return Sum{{std::move(t)}};
  }

  // Like terms, the same values times different coefficients, become one
  // (x Irod + x Icyl = x (Irod + Icyl), the sum of coefficients prepared),
  // unless their coefficients cancel: every value still reaches the sum.
  void combine_like_terms(Sum& s) {
    auto leaves = [](const Term& t) {
      std::vector<int> v;
      for (const Factor& f : t.factors) {
        if (f.sum) return std::vector<int>{-1};  // (never alike: leaves are >= 0)
        v.push_back(f.leaf);
      }
      std::sort(v.begin(), v.end());
      return v;
    };
    std::vector<Term> out;
    std::vector<std::vector<int>> keys;
    for (Term& t : s.terms) {
      const std::vector<int> key = leaves(t);
      auto like = key == std::vector<int>{-1} ? keys.end() : std::find(keys.begin(), keys.end(), key);
      if (like != keys.end()) {
        Term& u = out[static_cast<size_t>(like - keys.begin())];
        if (u.c.params == t.c.params && u.c.k + t.c.k != 0) {
          u.c.k += t.c.k;
          continue;
        }
        if (free_ && u.c.params != t.c.params) {
          // (k1 P1 + k2 P2) as one parameter-only value, positive first
          const bool flip = u.c.k < 0;
          const int a = coef_node(u.c), b = coef_node(t.c);
          const bool same_sign = (u.c.k < 0) == (t.c.k < 0);
          u.c = Coef{flip ? -1.0 : 1.0, {same_sign ? b_.add(a, b) : b_.sub(a, b)}};
          continue;
        }
      }
      out.push_back(std::move(t));
      keys.push_back(key);
    }
    s.terms = std::move(out);
  }

  // A sum as a factor of a term; a coefficient common to its terms moves
  // out into the term's coefficient c when that spares at least two
  // multiplications.
  Factor as_factor(Sum s, Coef& c) {
    combine_like_terms(s);
    if (s.terms.size() == 1) {
      Term& t = s.terms[0];
      c = times(c, t.c);
      t.c = Coef{};
      if (t.factors.size() == 1 && !t.factors[0].sum) return t.factors[0];
    }
    Coef common = s.terms[0].c;
    common.k = std::fabs(common.k);
    for (const Term& t : s.terms) {
      if (std::fabs(t.c.k) != common.k) common.k = 1;
      std::vector<int> both;
      std::set_intersection(common.params.begin(), common.params.end(), t.c.params.begin(), t.c.params.end(),
                            std::back_inserter(both));
      common.params = std::move(both);
    }
    if (!common.trivial()) {
      int spared = 0;
      for (const Term& t : s.terms)
        if (std::fabs(t.c.k) == common.k && t.c.params.size() == common.params.size()) ++spared;
      if (spared >= 2) {
        for (Term& t : s.terms) {
          t.c.k /= common.k;
          std::vector<int> rest;
          std::set_difference(t.c.params.begin(), t.c.params.end(), common.params.begin(), common.params.end(),
                              std::back_inserter(rest));
          t.c.params = std::move(rest);
        }
        c = times(c, common);
      }
    }
    return {-1, std::make_shared<Sum>(std::move(s))};
  }

  // |c| as a node: its parameters' product times its constant.
  int coef_node(const Coef& c) {
    int n = -1;
    for (int q : c.params) n = n < 0 ? q : b_.mul(n, q);
    const double k = std::fabs(c.k);
    if (n < 0) return b_.constant(k);
    return k == 1 ? n : b_.mul(n, b_.constant(k));
  }

  // A value and its sign, kept apart so that a shared difference is never
  // rebuilt reversed to negate it.
  struct Signed {
    int node;
    bool negative;
  };

  // Whether new node n is a coefficient: a constant, or parameter-only
  // where parameters are free.
  bool coefficient(int n) {
    for (size_t i = po_new_.size(); i <= static_cast<size_t>(n); ++i)
      po_new_.push_back(parameter_only(b_.slp.nodes[i], layout_, po_new_));
    return b_.slp.nodes[n].op == Op::constant || (free_ && po_new_[n]);
  }

  // A shared factor that is itself a coefficient times a value (p X, built
  // earlier and used elsewhere too) gives p to a term that pays for a
  // coefficient anyway: (p X) (q Y) = (p q) X Y, and p X dies when every
  // use does so. Free where parameters are prepared; with run-time
  // parameters p q is one more product when p X stays.
  void take_coefficients(std::vector<Factor>& factors, Coef& c) {
    for (Factor& f : factors) {
      if (f.sum) continue;
      const Node x = b_.slp.nodes[f.leaf];
      if (x.op != Op::mul || coefficient(x.a) == coefficient(x.b)) continue;
      const int k = coefficient(x.a) ? x.a : x.b;
      Coef from;
      if (b_.slp.nodes[k].op == Op::constant) from.k = b_.slp.nodes[k].value;
      else from.params = {k};
      c = times(c, from);
      f.leaf = k == x.a ? x.b : x.a;
    }
  }

  // The old-program node a new one was built for (-1: none, a value the
  // pass made).
  int old_of(int n) const { return static_cast<size_t>(n) < old_of_.size() ? old_of_[n] : -1; }

  // The pair (c, leaf factor) by old nodes; false when some part has none.
  bool pair_key(const Coef& c, int leaf, CoefFactor& key) const {
    std::vector<int> params;
    for (int q : c.params) {
      params.push_back(old_of(q));
      if (params.back() < 0) return false;
    }
    std::sort(params.begin(), params.end());
    key = {c.k, std::move(params), old_of(leaf)};
    return std::get<2>(key) >= 0;
  }

  // The factor of a term with coefficient c (|k|) and two or more factors
  // that c should multiply first: the one it shares with the most other
  // terms, so that (c f) is built once (2 dd xd_x, 2 dd xd_y, 2 dd xd_z:
  // one 2 dd, then three products). On the first pass, counts the pairs.
  int shared_factor(const Coef& c, const std::vector<Factor>& factors) {
    if (c.trivial() || factors.size() < 2) return -1;
    int best = -1, best_count = 1;
    for (size_t i = 0; i < factors.size(); ++i) {
      CoefFactor key;
      if (factors[i].sum || !pair_key(c, factors[i].leaf, key)) continue;
      if (!counts_) {
        ++pairs_[key];
        continue;
      }
      auto it = counts_->find(key);
      if (it != counts_->end() && it->second > best_count) best = static_cast<int>(i), best_count = it->second;
    }
    return best;
  }

  Signed emit_term(const Term& t0, const Coef& extra) {
    Term t = t0;
    Coef c = times(t.c, extra);
    if (!c.trivial()) take_coefficients(t.factors, c);
    const bool negative = c.k < 0;
    c.k = std::fabs(c.k);
    if (t.factors.empty()) return {coef_node(c), negative};
    // a coefficient goes into a sum that takes it for free
    int into = -1;
    if (!c.trivial())
      for (size_t i = 0; i < t.factors.size() && into < 0; ++i)
        if (t.factors[i].sum && takes_coef_free(*t.factors[i].sum)) into = static_cast<int>(i);
    const int first = into < 0 ? shared_factor(c, t.factors) : -1;
    Signed prod{first < 0 ? -1 : b_.mul(coef_node(c), t.factors[first].leaf), negative};
    for (size_t i = 0; i < t.factors.size(); ++i) {
      if (static_cast<int>(i) == first) continue;
      const Factor& f = t.factors[i];
      Signed v{f.leaf, false};
      if (f.sum) v = emit_sum(*f.sum, static_cast<int>(i) == into ? c : Coef{});
      prod.node = prod.node < 0 ? v.node : b_.mul(prod.node, v.node);
      prod.negative = prod.negative != v.negative;
    }
    if (into < 0 && first < 0 && !c.trivial()) prod.node = b_.mul(coef_node(c), prod.node);
    return prod;
  }

  // The terms' sum, led by a positive term (the others add or subtract).
  Signed emit_sum(const Sum& s, const Coef& extra) {
    std::vector<Signed> terms;
    for (const Term& t : s.terms) terms.push_back(emit_term(t, extra));
    auto lead = std::find_if(terms.begin(), terms.end(), [](const Signed& v) { return !v.negative; });
    const bool all_negative = lead == terms.end();
    if (!all_negative) std::rotate(terms.begin(), lead, lead + 1);
    int acc = terms[0].node;
    for (size_t i = 1; i < terms.size(); ++i)
      acc = terms[i].negative != all_negative ? b_.sub(acc, terms[i].node) : b_.add(acc, terms[i].node);
    return {acc, all_negative};
  }

  const Slp& p_;
  const Layout& layout_;
  bool free_;
  std::vector<bool> po_, interior_, po_new_;  // po_new_: of the new program's nodes, as far as asked
  std::vector<int> index_;
  std::vector<int> old_of_;  // new node -> the old node it was built for, or -1
  const PairCounts* counts_;
  PairCounts pairs_;
  bool region_po_ = false;
  SlpBuilder b_;
};

// The program's arithmetic operations, as the report counts them (a
// negation is free).
size_t arithmetic_nodes(const Slp& p) {
  size_t n = 0;
  for (const Node& x : p.nodes)
    n += x.op == Op::add || x.op == Op::sub || x.op == Op::mul || x.op == Op::div || x.op == Op::sqrt ||
         x.op == Op::safe_div;
  return n;
}

}  // namespace

Slp reassociate(const Slp& p, const Layout& layout, bool parameters_free) {
  // Two passes: the first builds without the shared coefficient-factor
  // products and counts the pairs of its terms, the second builds with
  // them. The second can lose a product that the first shared (c x y next
  // to a bare x y), so the cheaper program is kept (the first on a tie).
  Reassociation first(p, layout, parameters_free, nullptr);
  Slp plain = eliminate_dead_code(first.run());
  Slp shared = eliminate_dead_code(Reassociation(p, layout, parameters_free, &first.pairs()).run());
  return arithmetic_nodes(shared) < arithmetic_nodes(plain) ? shared : plain;
}

}  // namespace kedyn
