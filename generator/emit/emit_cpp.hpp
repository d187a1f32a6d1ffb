// SLP -> C++17 kernel (header + source) through the templates in templates/.
// Output is deterministic: no timestamp, no absolute path, temporaries
// numbered per kernel in program order.
#pragma once

#include <string>

#include <vector>

#include "kernel_functions.hpp"

namespace kedyn {

struct EmitOptions {
  std::string name;    // C++ namespace and file stem
  std::string source;  // robot file name as printed in comments
  bool bake = false;
  bool cse = true;
};

struct EmittedKernel {
  std::string header;    // NAME_idm.hpp
  std::string source;    // NAME_idm.cpp
  std::string c_header;  // NAME_idm.h
};

// The kernel's files from its functions (kernel_function_specs() order).
// `prepared` (opt/hoist_parameters): Prepared, prepare() and the prepared
// overloads with their C ABI, after the other functions; none when empty.
EmittedKernel emit_cpp(const std::vector<KernelFunction>& functions, const EmitOptions& o,
                       const PreparedKernel& prepared = {});

// "2.0", "0.15", "1e-18": shortest round-trip form, always a double literal.
std::string cpp_double(double v);
std::string generator_version();
std::string generate_command_options(const EmitOptions& o);

}  // namespace kedyn
