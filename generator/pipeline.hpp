// The generator as a list of steps (Halide's Lower.cpp): read -> derive ->
// lower to SLP (CSE by hash-consing, zero folding) -> dead-code elimination
// -> count -> emit. Each step is a free function of its own file; every
// kernel function of kernel_functions.hpp goes through the same steps.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "derive/derivation.hpp"
#include "emit/emit_cpp.hpp"
#include "kernel_functions.hpp"
#include "report/op_count.hpp"
#include "slp/slp.hpp"

namespace kedyn {

struct GenerateOptions {
  std::string name;  // defaults to the robot's name
  bool bake = false;
  bool cse = true;
  // Empty: every function, the kernel's text and its report. Else only idm,
  // the functions named here and what they are built from (a composite's
  // steps; regressor and from_pose for regressor_base), for a caller that
  // evaluates programs and emits nothing (kedyn check, kedyn identify): no
  // prepared parameters, kernel text or report.
  std::vector<std::string> only;
};

struct Generated {
  // One derivation per (direction, options) that some function needs; the
  // first is the idm's.
  std::vector<std::unique_ptr<Derivation>> derivations;
  const Derivation* derivation = nullptr;  // the idm's: layout, residuals
  std::vector<KernelFunction> functions;   // kernel_function_specs() order
  PreparedKernel prepared;                 // prepare() and the prepared idm, fdm
  EmitOptions emit;
  EmittedKernel kernel;
  std::string report_json;
  std::string report_md;
  // Functions left out, and why ("from_joints: leg l3 has no actuator on ...").
  std::vector<std::string> omitted;

  const KernelFunction& function(const std::string& name) const;
  const Slp& slp(const std::string& name) const { return function(name).program; }
};

// `model` must outlive the result. `source` names the robot file in comments.
Generated generate(const Model& model, const GenerateOptions& options, const std::string& source);

}  // namespace kedyn
