// The kernel's solve for r = k > 3 (docs/kernel-api.md: "a 6x6 solve is an
// unrolled LU with partial pivoting"): its C++ text, emitted once per kernel
// beside the straight-line program, and its exact operation count. Its
// numeric twin for the interpreter is slp/lu_solve.cpp; the three follow one
// algorithm step for step.
#pragma once

#include <string>

#include "report/op_count.hpp"

namespace kedyn {

// C++17 source of kd_lu_solve<n>(A, b, x): x = -A^-1 b, false when A with
// unit-norm columns has |det| below `threshold` (then x is not written).
std::string lu_solve_source(double threshold);

// C++17 source of kd_lu_solve<n, m>(A, b, x), the overload for m
// right-hand sides (b is n x m, x n x m row-major), A factored once.
// Emitted beside lu_solve_source's, only for a kernel that needs it.
std::string lu_solve_columns_source(double threshold);

// Operations of one kd_lu_solve<n> call, as the emitted loops execute them.
OpCount lu_solve_ops(int n);

// Of one kd_lu_solve<n, m> call: lu_solve_ops(n) plus, per column beyond
// the first, n^2 multiplications and n (n - 1) additions.
OpCount lu_solve_ops(int n, int m);

}  // namespace kedyn
