// Prepared parameters: every node of a program whose operands are all
// parameters or constants (a product of parameters alone, p.lp * p.lp,
// 0.5 * p.la, ...) moves into one shared program, prepare(), that a caller
// runs once per parameter set; the function's program reads the values it
// needs (the hoisted nodes it uses, and the parameters it reads bare) as new
// inputs, members of the kernel's Prepared. Only nodes with an operation are
// hoisted, never a bare constant. Guards, the LU and its fast path stay in
// the function (their operands may be prepared values). Nodes keep their
// order and their operands, so a prepared function computes the same values
// with the same roundings as the Params one; the one rewrite before the
// hoisting, c (P X) -> X (P c) for a power of two c, is exact too (barring
// overflow and subnormals).
#pragma once

#include <string>
#include <vector>

#include "derive/layout.hpp"
#include "kernel_functions.hpp"
#include "slp/slp.hpp"

namespace kedyn {

// `functions`: indices into `all` of the functions to prepare (idm, fdm), in
// order; their names name the finite-check members (param_sum_idm, ...).
PreparedKernel hoist_parameters(const Layout& layout, const std::vector<KernelFunction>& all,
                                const std::vector<size_t>& functions);

}  // namespace kedyn
