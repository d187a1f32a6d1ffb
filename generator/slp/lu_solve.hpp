// The numeric twin of the kernel's pivoted LU (emit/lu_source.cpp holds its
// C++ text and operation count), for the SLP interpreter and the static
// pivot order: the same algorithm, step for step.
#pragma once

#include <string>
#include <vector>


namespace kedyn {

// Numeric twin of the emitted solver (row-major A). With `row_order`, also
// the order of A's rows that its partial pivoting chose, as far as it got.
bool lu_solve(int n, std::vector<double> A, std::vector<double> b, double threshold, std::vector<double>& x,
              std::vector<int>* row_order = nullptr);

// The same with m right-hand sides: b and x are n x m, row-major; A is
// factored once.
bool lu_solve(int n, int m, std::vector<double> A, std::vector<double> b, double threshold, std::vector<double>& x,
              std::vector<int>* row_order = nullptr);

}  // namespace kedyn
