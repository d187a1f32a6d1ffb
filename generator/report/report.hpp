// The op-count report of a kernel (docs/report.md): JSON with the layout of
// state, rates, parameters and actuators, and a Markdown table, which for
// the five-bar shows the paper's Table 3 beside kedyn's counts.
#pragma once

#include <string>

#include <vector>

#include "emit/emit_cpp.hpp"
#include "kernel_functions.hpp"

namespace kedyn {

// `functions` in kernel_function_specs() order: the first (idm) by stage,
// the others by their totals.
// `prepared`: ops_prepared (the prepared idm, by stage) and the prepare and
// fdm_prepared totals among the functions; nothing when it is empty (--bake).
std::string report_json(const std::vector<KernelFunction>& functions, const EmitOptions& o,
                        const PreparedKernel& prepared = {});
std::string report_markdown(const std::vector<KernelFunction>& functions, const EmitOptions& o,
                            const PreparedKernel& prepared = {});

}  // namespace kedyn
