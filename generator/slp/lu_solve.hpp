// The kernel's solve for r = k > 3 (docs/kernel-api.md: "a 6x6 solve is an
// unrolled LU with partial pivoting"): its C++ text, emitted once per kernel
// beside the straight-line program, its exact operation count, and a
// numeric twin for the SLP interpreter. The three are written from one
// algorithm and kept side by side here.
#pragma once

#include <string>
#include <vector>

#include "report/op_count.hpp"

namespace kedyn {

// C++17 source of kd_lu_solve<n>(A, b, x): x = -A^-1 b, false when A with
// unit-norm columns has |det| below `threshold` (then x is not written).
std::string lu_solve_source(double threshold);

// Operations of one kd_lu_solve<n> call, as the emitted loops execute them.
OpCount lu_solve_ops(int n);

// Numeric twin of the emitted solver (row-major A). With `row_order`, also
// the order of A's rows that its partial pivoting chose, as far as it got.
bool lu_solve(int n, std::vector<double> A, std::vector<double> b, double threshold, std::vector<double>& x,
              std::vector<int>* row_order = nullptr);

}  // namespace kedyn
