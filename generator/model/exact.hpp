// Exact conversions between doubles and GiNaC numbers. Literals of a robot
// file are read with strtod and kept as the exact rational value of that
// double, so that every constant the kernel prints round-trips exactly and
// --bake folds parameters without any CLN float rounding.
#pragma once

#include <ginac/ginac.h>

namespace kedyn {

GiNaC::numeric exact_from_double(double v);
// Nearest double of a constant expression (exact rationals are rounded once).
double to_double(const GiNaC::ex& constant);
// True when e contains a symbol (a parameter, an input or an intermediate).
bool has_symbols(const GiNaC::ex& e);

}  // namespace kedyn
