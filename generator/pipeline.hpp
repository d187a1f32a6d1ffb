// The generator as a list of steps (Halide's Lower.cpp): read -> derive ->
// lower to SLP (CSE by hash-consing, zero folding) -> dead-code elimination
// -> count -> emit. Each step is a free function of its own file.
#pragma once

#include <memory>
#include <string>

#include "derive/derivation.hpp"
#include "emit/emit_cpp.hpp"
#include "report/op_count.hpp"
#include "slp/slp.hpp"

namespace kedyn {

struct GenerateOptions {
  std::string name;  // defaults to the robot's name
  bool bake = false;
  bool cse = true;
};

struct Generated {
  std::unique_ptr<Derivation> derivation;     // inverse
  std::unique_ptr<Derivation> forward;        // fdm
  std::unique_ptr<Derivation> accelerations;  // accelerations()
  Slp program;            // idm, after all passes
  Slp residual_program;   // check_state
  Slp fdm_program;
  Slp accelerations_program;
  OpReport ops;           // idm, by stage
  std::vector<FunctionOps> function_ops;  // the kernel's other functions
  EmitOptions emit;
  EmittedKernel kernel;
  std::string report_json;
  std::string report_md;
};

// `model` must outlive the result. `source` names the robot file in comments.
Generated generate(const Model& model, const GenerateOptions& options, const std::string& source);

}  // namespace kedyn
