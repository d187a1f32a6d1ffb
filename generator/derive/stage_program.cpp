#include "derive/stage_program.hpp"

#include "model/exact.hpp"

#include <stdexcept>

namespace kedyn {

using namespace GiNaC;

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::kinematics: return "kinematics";
    case Stage::constraints: return "constraints";
    case Stage::forces: return "forces";
    case Stage::dynamic_coordinates: return "dynamic_coordinates";
    case Stage::solve: return "solve";
  }
  return "?";
}

void StageProgram::set_efforts(std::vector<symbol> gamma, std::vector<std::string> names) {
  gamma_ = std::move(gamma);
  gamma_names_ = std::move(names);
}

void StageProgram::add_effort(const symbol& g, const std::string& name) {
  gamma_.push_back(g);
  gamma_names_.push_back(name);
}

std::string StageProgram::unique(const std::string& name) {
  const int n = name_uses_[name]++;
  return n == 0 ? name : name + "_" + std::to_string(n + 1);
}

size_t combine_ops(const ex& e) {
  if (!is_a<add>(e) && !is_a<mul>(e)) return 0;
  size_t factors = 0;
  for (size_t i = 0; i < e.nops(); ++i)
    if (!is_a<mul>(e) || !is_a<numeric>(e.op(i)) || abs(ex_to<numeric>(e.op(i))) != 1) ++factors;
  return factors - 1;
}

namespace {

// Operation count of a tree (no sharing), used to choose between a value and
// its expanded form. Invariant under the sign GiNaC happens to give a sum
// inside a product (-a (x - y) versus a (y - x)), so the choice is
// deterministic: numeric factors +-1 are free.
size_t tree_ops(const ex& e) {
  if (is_a<symbol>(e) || is_a<numeric>(e)) return 0;
  size_t n = combine_ops(e) + (is_a<power>(e) ? 1 : 0);
  for (size_t i = 0; i < e.nops(); ++i) n += tree_ops(e.op(i));
  return n;
}

bool passes_through(const ex& e) {
  if (is_a<numeric>(e) || is_a<symbol>(e)) return true;
  // -s or c*s: the scaling is folded where it is used
  return is_a<mul>(e) && e.nops() == 2 && is_a<numeric>(e.op(1)) && is_a<symbol>(e.op(0));
}

}  // namespace

ex StageProgram::intern_gamma_free(const std::string& name, const ex& e0, bool coefficient) {
  ex e = e0;
  if (!e.info(info_flags::numeric) && !is_a<symbol>(e)) {
    // Zero folding and cheaper forms: small values are expanded to detect
    // structural cancellations (x . (x cross y) = 0, plane components).
    const ex expanded = e.expand();
    if (expanded.is_zero()) return 0;
    if (tree_ops(expanded) < tree_ops(e)) e = expanded;
  }
  if (!has_symbols(e)) return e;  // a constant: folded at generation time
  if (passes_through(e)) return e;
  auto found = index_.find(e);
  if (found != index_.end()) return defs_[found->second].symbol;
  const std::string n = unique(name);
  symbol sym(n);
  defs_.push_back({n, sym, e, stage_, coefficient});
  index_[e] = defs_.size() - 1;
  by_symbol_[sym] = defs_.size() - 1;
  return sym;
}

ex StageProgram::intern(const std::string& name, const ex& e) {
  if (gamma_.empty()) return intern_gamma_free(name, e);
  bool has_gamma = false;
  for (const auto& g : gamma_) has_gamma = has_gamma || e.has(g);
  if (!has_gamma) return intern_gamma_free(name, e);
  exmap zero;
  for (const auto& g : gamma_) zero[g] = 0;
  ex result = intern_gamma_free(name, e.subs(zero));
  for (size_t k = 0; k < gamma_.size(); ++k) {
    const ex c = e.diff(gamma_[k]);
    for (const auto& g : gamma_)
      if (c.has(g)) throw std::logic_error("actuator efforts must enter linearly: " + name);
    result += intern_gamma_free(name + "_by_" + gamma_names_[k], c, true) * gamma_[k];
  }
  return result;
}

Vec3 StageProgram::intern(const std::string& name, const Vec3& v) {
  return {intern(name + "_x", v[0]), intern(name + "_y", v[1]), intern(name + "_z", v[2])};
}

const Definition* StageProgram::definition(const symbol& s) const {
  const auto found = by_symbol_.find(s);
  return found == by_symbol_.end() ? nullptr : &defs_[found->second];
}

void StageProgram::add_guard(int status, const ex& lhs, const ex& rhs, const std::string& description) {
  guards_.push_back({status, lhs, rhs, description, defs_.size()});
}

}  // namespace kedyn
