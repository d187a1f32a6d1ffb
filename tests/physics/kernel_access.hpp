// Thin glue between the oracle's types and the generated kernel's API
// (docs/kernel-api.md). Only the kernel tests include this; the kernel itself is
// generated and is not part of this folder.
#pragma once

#include "five_bar_idm.hpp"
#include "five_bar_model.hpp"

namespace kedyn_physics {
namespace five_bar {

inline kedyn::five_bar::Params kernel_params(const FiveBarParams& p) {
  kedyn::five_bar::Params kp;
  assign_params(kp, p);
  return kp;
}

// C++ entry point on an oracle state.
inline int kernel_idm(const FiveBarState& x, const FiveBarParams& p, double gamma[2]) {
  const kedyn::five_bar::Params kp = kernel_params(p);
  return static_cast<int>(kedyn::five_bar::idm(x.s.data(), x.sd.data(), x.sdd.data(), kp, gamma));
}

// C ABI entry point with the parameter array in file order.
inline int kernel_idm_c(const FiveBarState& x, const FiveBarParams& p, double gamma[2]) {
  double a[n_params];
  p.to_array(a);
  return kedyn_five_bar_idm(x.s.data(), x.sd.data(), x.sdd.data(), a, gamma);
}

inline int reference_idm_state(const FiveBarState& x, const FiveBarParams& p, double gamma[2]) {
  return reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, gamma);
}

}  // namespace five_bar
}  // namespace kedyn_physics
