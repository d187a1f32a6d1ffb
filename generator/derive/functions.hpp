// Opaque functions the derivation may emit besides + and x: sign() for
// Coulomb friction (sign(0) = 0) and safe_div(a, n) = a / n, or 0 when n = 0,
// for the direction of a vector Coulomb torque. Lowering maps them to SLP ops.
#pragma once

#include <ginac/ginac.h>

namespace kedyn {

DECLARE_FUNCTION_1P(kd_sign)
DECLARE_FUNCTION_2P(kd_safe_div)

}  // namespace kedyn
