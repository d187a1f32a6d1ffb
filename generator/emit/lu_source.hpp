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

// Operations of one kd_lu_solve<n> call, as the emitted loops execute them.
OpCount lu_solve_ops(int n);

}  // namespace kedyn
