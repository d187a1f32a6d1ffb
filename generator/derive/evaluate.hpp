// Numeric evaluation of the unoptimised derivation with GiNaC (definition by
// definition). Independent of lowering and of every SLP pass, so that tests
// can check that the emitted program computes what was derived.
#pragma once

#include <ginac/ginac.h>

#include "derive/derivation.hpp"
#include "slp/interpret.hpp"

namespace kedyn {

// Values of the inputs and of every definition, as GiNaC numbers.
GiNaC::exmap evaluate_definitions(const Derivation& d, const NumericInputs& in);
double evaluate(const ex& e, const GiNaC::exmap& values);

}  // namespace kedyn
