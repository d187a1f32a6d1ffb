// The functions of a generated kernel, one entry each. The pipeline derives
// and lowers each entry, the emitter prints its declaration, definition and
// C ABI, and the report counts it, all by iterating this list: a new kernel
// function is one entry here (and its derivation).
#pragma once

#include <string>
#include <vector>

#include <memory>

#include "derive/derivation.hpp"
#include "numeric/base_parameters.hpp"
#include "report/op_count.hpp"
#include "slp/slp.hpp"

namespace kedyn {

struct KernelFunctionSpec {
  std::string name;                  // idm: kedyn::NAME::idm and kedyn_NAME_idm
  Direction direction;               // the derivation it is lowered from
  DeriveOptions options;
  bool residuals = false;            // check_state: the derivation's residual program
  bool returns_status = true;        // Status (C: int), else void
  // Array arguments in order; "p" is the Params (C ABI: the params array),
  // the last n_outputs are the outputs. Input arrays are const double*.
  std::vector<std::string> args;
  std::string doc;                   // the header's comment, "// " lines
  size_t n_outputs = 1;
  // An internal step (static in the kernel's source, no C ABI) or a
  // function whose body calls such steps (emit/from_joints_source.cpp)
  // instead of one derived program.
  bool internal = false;
  bool composite = false;
  // Functions a robot may lack together (FrontEndUnavailable): all or none.
  std::string group;
  // regressor_base: the regressor's program restricted to the base
  // parameters' columns (numeric/base_parameters), not a derivation of its own.
  bool base_columns = false;
};

// A function of one generated kernel: its derivation, its program after all
// passes, and that program's operation counts.
struct KernelFunction {
  const KernelFunctionSpec* spec = nullptr;
  const Derivation* derivation = nullptr;
  Slp program;
  OpReport ops;
  OpCount per_iteration;  // a composite's loop body (from_joints: one Newton step)
  std::shared_ptr<const BaseParameters> base;  // regressor_base: its columns
};

// Prepared parameters (opt/hoist_parameters): prepare(), the program of every
// parameter-only subexpression that idm and fdm use, and their prepared
// overloads, which read those values from a Prepared instead of a Params.
// Empty (no members, no functions) for a --bake kernel.
struct PreparedFunction {
  size_t function = 0;  // index into the kernel's functions
  Slp program;          // inputs past prepared_base: members of Prepared
  OpReport ops;
};
struct PreparedKernel {
  Slp prepare;                       // outputs: the members, in order
  std::vector<std::string> members;  // Prepared's member names, C ABI order
  OpReport prepare_ops;
  std::vector<PreparedFunction> functions;  // idm, then fdm
  bool empty() const { return functions.empty(); }
};

// The kernel's regressor_base (the function with base parameters), or null.
const KernelFunction* base_function(const std::vector<KernelFunction>& functions);

// In emission order; the first is the idm, whose derivation defines the layout.
const std::vector<KernelFunctionSpec>& kernel_function_specs();

// Size of an argument array as a C++ expression of the header's constants
// (gamma: n_actuators, J: n_actuators * n_dof, ...).
std::string array_size(const std::string& arg);

}  // namespace kedyn
