// Thin glue between the 4-axis Delta oracle (delta4_model.hpp) and the
// generated kernel's public API (SPEC §5, §13): namespace kedyn::delta4,
// header delta4_idm.hpp, C ABI kedyn_delta4_idm / kedyn_delta4_fdm.
// Only the kernel tests include this.
//
// Layout (the oracle's inverse_kinematics writes it): s = [p1.x, a1.x, p2.x,
// a2.x, p3.x, a3.x, s4.x (3), s4.d, platform.p, platform.t] (28), sd with ẋ,
// ḋ, v, ṫ, sdd with ẍ, d̈, a, ẗ; Γ = (p1.tau, p2.tau, p3.tau, s4.tau); the
// fdm's xdd = (a, ẗ) (6).
#pragma once

#include "delta4_idm.hpp"
#include "delta4_model.hpp"

namespace kedyn_physics {
namespace delta4 {

namespace kk = kedyn::delta4;

static_assert(kk::n_state == n_state && kk::n_rate == n_rate, "delta4 layout (SPEC 13): 28 state entries");
static_assert(kk::n_actuators == n_actuators, "delta4: p1.tau, p2.tau, p3.tau, s4.tau");
static_assert(kk::n_params == n_params, "delta4: 24 parameters");

inline kk::Params kernel_params(const Desc& d) {
  kk::Params kp;
  kp.g0 = d.g0; kp.lp = d.lp; kp.la = d.la; kp.mp = d.mp; kp.ma = d.ma; kp.mP = d.mP;
  kp.Irot = d.Irot; kp.fv = d.fv; kp.fc = d.fc; kp.fs = d.fs;
  kp.It = d.It; kp.fvt = d.fvt; kp.Im = d.Im; kp.fv4 = d.fv4; kp.fc4 = d.fc4; kp.fvs = d.fvs;
  kp.m1 = d.m1; kp.c1 = d.c1; kp.I1p = d.I1p; kp.I1a = d.I1a;
  kp.m2 = d.m2; kp.c2 = d.c2; kp.I2p = d.I2p; kp.I2a = d.I2a;
  return kp;
}

// C++ entry point on an oracle state.
inline int kernel_idm(const State& x, const Desc& d, double gamma[n_actuators]) {
  return static_cast<int>(kk::idm(x.s.data(), x.sd.data(), x.sdd.data(), kernel_params(d), gamma));
}

// C ABI entry point with the parameter array in file order.
inline int kernel_idm_c(const State& x, const Desc& d, double gamma[n_actuators]) {
  double a[n_params];
  d.to_array(a);
  return kedyn_delta4_idm(x.s.data(), x.sd.data(), x.sdd.data(), a, gamma);
}

// On raw arrays (for states the oracle does not write, e.g. singular ones).
inline int kernel_idm_raw(const double* s, const double* sd, const double* sdd, const Desc& d, double* gamma) {
  return static_cast<int>(kk::idm(s, sd, sdd, kernel_params(d), gamma));
}
inline int kernel_idm_raw_c(const double* s, const double* sd, const double* sdd, const double* params,
                            double* gamma) {
  return kedyn_delta4_idm(s, sd, sdd, params, gamma);
}

// Forward dynamics: xdd = (a, ẗ) from Γ in the state (s, sd).
inline int kernel_fdm(const State& x, const Desc& d, const double gamma[n_actuators], double xdd[n_xdd]) {
  return static_cast<int>(kk::fdm(x.s.data(), x.sd.data(), gamma, kernel_params(d), xdd));
}
inline int kernel_fdm_c(const State& x, const Desc& d, const double gamma[n_actuators], double xdd[n_xdd]) {
  double a[n_params];
  d.to_array(a);
  return kedyn_delta4_fdm(x.s.data(), x.sd.data(), gamma, a, xdd);
}

}  // namespace delta4
}  // namespace kedyn_physics
