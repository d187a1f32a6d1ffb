// Thin glue between the Gough–Stewart oracle's types and the generated
// kernel's API (docs/kernel-api.md). Only the kernel tests include this.
#pragma once

#include "gough_stewart_idm.hpp"
#include "gough_stewart_model.hpp"

namespace kedyn_physics {
namespace gough_stewart {

inline kedyn::gough_stewart::Params kernel_params(const GoughStewartParams& p) {
  kedyn::gough_stewart::Params kp;
  assign_params(kp, p);
  return kp;
}

// C++ entry point on an oracle state.
inline int kernel_idm(const GoughStewartState& x, const GoughStewartParams& p, double gamma[6]) {
  const kedyn::gough_stewart::Params kp = kernel_params(p);
  return static_cast<int>(kedyn::gough_stewart::idm(x.s.data(), x.sd.data(), x.sdd.data(), kp, gamma));
}

// C ABI entry point with the parameter array in file order.
inline int kernel_idm_c(const GoughStewartState& x, const GoughStewartParams& p, double gamma[6]) {
  double a[n_params];
  p.to_array(a);
  return kedyn_gough_stewart_idm(x.s.data(), x.sd.data(), x.sdd.data(), a, gamma);
}

inline int reference_idm_state(const GoughStewartState& x, const GoughStewartParams& p, double gamma[6]) {
  return reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, gamma);
}

}  // namespace gough_stewart
}  // namespace kedyn_physics
