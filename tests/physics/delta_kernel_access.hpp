// Thin glue between the Delta oracle's types and the generated kernel's API
// (docs/kernel-api.md). Only the kernel tests include this.
#pragma once

#include "delta_idm.hpp"
#include "delta_model.hpp"

namespace kedyn_physics {
namespace delta {

inline kedyn::delta::Params kernel_params(const DeltaParams& p) {
  kedyn::delta::Params kp;
  assign_params(kp, p);
  return kp;
}

// C++ entry point on an oracle state.
inline int kernel_idm(const DeltaState& x, const DeltaParams& p, double gamma[3]) {
  const kedyn::delta::Params kp = kernel_params(p);
  return static_cast<int>(kedyn::delta::idm(x.s.data(), x.sd.data(), x.sdd.data(), kp, gamma));
}

// C ABI entry point with the parameter array in file order.
inline int kernel_idm_c(const DeltaState& x, const DeltaParams& p, double gamma[3]) {
  double a[n_params];
  p.to_array(a);
  return kedyn_delta_idm(x.s.data(), x.sd.data(), x.sdd.data(), a, gamma);
}

inline int reference_idm_state(const DeltaState& x, const DeltaParams& p, double gamma[3]) {
  return reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, gamma);
}

}  // namespace delta
}  // namespace kedyn_physics
