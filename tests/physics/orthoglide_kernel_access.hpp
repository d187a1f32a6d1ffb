// Thin glue between the Orthoglide oracle's types and the generated kernel's API
// (docs/kernel-api.md). Only the kernel tests include this; the kernel itself is
// generated and is not part of this folder.
#pragma once

#include "orthoglide_idm.hpp"
#include "orthoglide_model.hpp"

namespace kedyn_physics {
namespace orthoglide {

inline kedyn::orthoglide::Params kernel_params(const OrthoglideParams& p) {
  kedyn::orthoglide::Params kp;
  assign_params(kp, p);
  return kp;
}

// C++ entry point on an oracle state.
inline int kernel_idm(const OrthoglideState& x, const OrthoglideParams& p, double gamma[3]) {
  const kedyn::orthoglide::Params kp = kernel_params(p);
  return static_cast<int>(kedyn::orthoglide::idm(x.s.data(), x.sd.data(), x.sdd.data(), kp, gamma));
}

// C ABI entry point with the parameter array in file order.
inline int kernel_idm_c(const OrthoglideState& x, const OrthoglideParams& p, double gamma[3]) {
  double a[n_params];
  p.to_array(a);
  return kedyn_orthoglide_idm(x.s.data(), x.sd.data(), x.sdd.data(), a, gamma);
}

inline int reference_idm_state(const OrthoglideState& x, const OrthoglideParams& p, double gamma[3]) {
  return reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, gamma);
}

}  // namespace orthoglide
}  // namespace kedyn_physics
