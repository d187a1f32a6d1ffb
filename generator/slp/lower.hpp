// GiNaC -> SLP: the one boundary where kedyn leaves GiNaC. Operand order of
// sums and products is kedyn's own (a structural hash of names and values),
// never GiNaC's, whose order depends on symbol creation order.
#pragma once

#include "derive/derivation.hpp"
#include "slp/slp.hpp"

namespace kedyn {

struct LowerOptions {
  bool cse = true;
  bool bake = false;  // substitute every parameter by its value
};

Slp lower(const Derivation& d, const LowerOptions& options);
Slp lower_state_residuals(const Derivation& d, const LowerOptions& options);

}  // namespace kedyn
