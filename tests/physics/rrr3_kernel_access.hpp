// Thin glue between the 3-RRR oracle's types and the generated kernel's API
// (docs/kernel-api.md). Only the kernel tests include this; the kernel itself is
// generated and is not part of this folder.
#pragma once

#include "rrr3_idm.hpp"
#include "rrr3_model.hpp"

namespace kedyn_physics {
namespace rrr3 {

inline kedyn::rrr3::Params kernel_params(const RRR3Params& p) {
  kedyn::rrr3::Params kp;
  assign_params(kp, p);
  return kp;
}

// C++ entry point on an oracle state.
inline int kernel_idm(const RRR3State& x, const RRR3Params& p, double gamma[3]) {
  const kedyn::rrr3::Params kp = kernel_params(p);
  return static_cast<int>(kedyn::rrr3::idm(x.s.data(), x.sd.data(), x.sdd.data(), kp, gamma));
}

// C ABI entry point with the parameter array in file order.
inline int kernel_idm_c(const RRR3State& x, const RRR3Params& p, double gamma[3]) {
  double a[n_params];
  p.to_array(a);
  return kedyn_rrr3_idm(x.s.data(), x.sd.data(), x.sdd.data(), a, gamma);
}

inline int reference_idm_state(const RRR3State& x, const RRR3Params& p, double gamma[3]) {
  return reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, gamma);
}

}  // namespace rrr3
}  // namespace kedyn_physics
