// regressor_base from the regressor: the program restricted to some columns
// of its rows x n output matrix (row-major), and of its LU's right-hand
// sides, which are those columns before the solve. Dead code follows.
#pragma once

#include <vector>

#include "slp/slp.hpp"

namespace kedyn {

Slp select_columns(const Slp& p, size_t rows, size_t n, const std::vector<size_t>& columns);

}  // namespace kedyn
