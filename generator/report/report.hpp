// The op-count report of a kernel (SPEC section 6): JSON with the layout of
// state, rates, parameters and actuators, and a Markdown table, which for
// the five-bar shows the paper's Table 3 beside kedyn's counts.
#pragma once

#include <string>

#include "derive/derivation.hpp"
#include "emit/emit_cpp.hpp"
#include "report/op_count.hpp"

namespace kedyn {

// `functions`: totals of the kernel's other functions, after the idm's stages.
std::string report_json(const Derivation& d, const OpReport& ops, const std::vector<FunctionOps>& functions,
                        const EmitOptions& o);
std::string report_markdown(const Derivation& d, const OpReport& ops, const std::vector<FunctionOps>& functions,
                            const EmitOptions& o);

}  // namespace kedyn
