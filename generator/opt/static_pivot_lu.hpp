// The fast path of the r = k > 3 solve: Gaussian elimination in a row
// order fixed at generation time (partial pivoting's order at home), as
// straight-line nodes of the program, so the compiler keeps the 6x6 matrix
// in registers and no pivot search or row swap runs. Every multiplier is
// checked against lu_multiplier_bound before the solution is used; a
// state where the fixed order is not good enough falls back to the
// kernel's LU with partial pivoting, so accuracy never depends on the
// order. The determinant guard (platform_singular) is the same.
#pragma once

#include <vector>

#include "derive/derivation.hpp"
#include "slp/slp.hpp"

namespace kedyn {

// Partial pivoting's row order for A at the robot's home pose (a static
// state there), or the identity without home: or when home cannot be reached.
std::vector<int> home_pivot_order(const Derivation& d, const Slp& p);

// `p` with lu.n > 0 and no fast path; the result has one.
Slp add_static_pivot_lu(const Slp& p, const std::vector<int>& row_order, double threshold);

}  // namespace kedyn
