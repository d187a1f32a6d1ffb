// A value that a chain of interned definitions computes by products of
// parts, rewritten in the algebra the chain hides. Every definition it
// reads is substituted back (down to the inputs, the parameters and the
// inverses of compound values), the result is expanded, its terms are
// grouped by their coefficient in all but the main variables, and each
// group's sum of monomials is factored:
//   W_xy = c1 x_x x_y (x_x^2 + x_y^2 + x_z^2) + c2 x_x x_y
// for a strut's tip inertia, where the chain pays some forty products.
// Inverse powers of a symbol s become powers of 1/s's definition.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "derive/stage_program.hpp"

namespace kedyn {

// nullopt when the expanded value has more than max_terms terms, or would
// have 50 max_terms before cancellations (the chain is then the cheaper
// form, or the algebra too large to search).
std::optional<ex> recollect(StageProgram& P, const ex& e, const std::vector<GiNaC::symbol>& main,
                            size_t max_terms = 400);

// Which values depend on the parameters alone (directly or through
// definitions): a prepared kernel computes them once per parameter set, and
// legs of one geometry share them, so they cost nothing per call.
class ParameterOnly {
 public:
  ParameterOnly(const StageProgram& P, const std::vector<GiNaC::symbol>& parameters);
  bool operator()(const ex& e);

 private:
  const StageProgram& P_;
  std::map<ex, bool, GiNaC::ex_is_less> memo_;  // lookup only
};

// Operations of a set of values, each distinct subexpression counted once
// (what CSE will leave of them), parameter-only ones not at all.
size_t dag_ops(const std::vector<ex>& values, ParameterOnly& parameter_only);
// Operations of the coefficient definitions (StageProgram::intern's parts)
// that the values read, directly or not: the chain a recollection replaces.
size_t coefficient_chain_ops(const StageProgram& P, const std::vector<ex>& values, ParameterOnly& parameter_only);

}  // namespace kedyn
