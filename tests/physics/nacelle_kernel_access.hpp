// Thin glue between the nacelle oracle (nacelle_model.hpp) and the generated
// h4 and quattro kernels' public API: one kernel trait per robot, the rows of
// the table-driven nacelle tests (TEMPLATE_TEST_CASE over KEDYN_NACELLE_ROBOTS).
// Only the kernel tests include this.
#pragma once

#include "h4_idm.hpp"
#include "nacelle_model.hpp"
#include "quattro_idm.hpp"

namespace kedyn_physics {
namespace nacelle {

inline void assign_common(kedyn::h4::Params& kp, const Desc& d) {
  kp.g0 = d.g0; kp.lp = d.lp; kp.la = d.la; kp.Ln = d.Ln; kp.mp = d.mp; kp.ma = d.ma; kp.mpart = d.mpart;
  kp.mc = d.mc; kp.It = d.It; kp.Irot = d.Irot; kp.fv = d.fv; kp.fc = d.fc; kp.fs = d.fs; kp.fn = d.fn;
  kp.fcn = d.fcn;
}
inline void assign_common(kedyn::quattro::Params& kp, const Desc& d) {
  kp.g0 = d.g0; kp.lp = d.lp; kp.la = d.la; kp.Ln = d.Ln; kp.mp = d.mp; kp.ma = d.ma; kp.mpart = d.mpart;
  kp.mc = d.mc; kp.mc2 = d.mc2; kp.It = d.It; kp.kt = d.kt; kp.Irot = d.Irot; kp.fv = d.fv; kp.fc = d.fc;
  kp.fs = d.fs; kp.fn = d.fn; kp.fcn = d.fcn;
}

// The kernel of one nacelle robot as a type: its description and its entry
// points (C++ and C ABI) on oracle states.
#define KEDYN_NACELLE_KERNEL(NAME, ROBOT)                                                                         \
  struct NAME {                                                                                                   \
    static constexpr const char* name = #ROBOT;                                                                  \
    using KP = kedyn::ROBOT::Params;                                                                              \
    using Status = kedyn::ROBOT::Status;                                                                          \
    static constexpr int n_state = kedyn::ROBOT::n_state, n_rate = kedyn::ROBOT::n_rate;                         \
    static constexpr int n_actuators = kedyn::ROBOT::n_actuators, n_params = kedyn::ROBOT::n_params;             \
    static constexpr int n_xdd = kedyn::ROBOT::n_xdd, n_residuals = kedyn::ROBOT::n_residuals;                   \
    static Desc desc() { return ROBOT##_desc(); }                                                                 \
    static KP kparams(const Desc& d) {                                                                            \
      KP kp;                                                                                                      \
      assign_common(kp, d);                                                                                       \
      return kp;                                                                                                  \
    }                                                                                                             \
    static int idm(const State& x, const Desc& d, double* g) {                                                    \
      return static_cast<int>(kedyn::ROBOT::idm(x.s.data(), x.sd.data(), x.sdd.data(), kparams(d), g));          \
    }                                                                                                             \
    static int idm_c(const State& x, const Desc& d, double* g) {                                                  \
      double pa[n_params];                                                                                        \
      d.to_array(pa);                                                                                             \
      return kedyn_##ROBOT##_idm(x.s.data(), x.sd.data(), x.sdd.data(), pa, g);                                  \
    }                                                                                                             \
    static int idm_raw(const double* s, const double* sd, const double* sdd, const KP& kp, double* g) {          \
      return static_cast<int>(kedyn::ROBOT::idm(s, sd, sdd, kp, g));                                              \
    }                                                                                                             \
    static int idm_raw_c(const double* s, const double* sd, const double* sdd, const double* pa, double* g) {    \
      return kedyn_##ROBOT##_idm(s, sd, sdd, pa, g);                                                              \
    }                                                                                                             \
    static int idm_wrench(const State& x, const Desc& d, const double* w, double* g) {                           \
      return static_cast<int>(kedyn::ROBOT::idm_wrench(x.s.data(), x.sd.data(), x.sdd.data(), kparams(d), w, g));\
    }                                                                                                             \
    static int fdm(const double* s, const double* sd, const double* g, const KP& kp, double* xdd) {             \
      return static_cast<int>(kedyn::ROBOT::fdm(s, sd, g, kp, xdd));                                              \
    }                                                                                                             \
    static int fdm_c(const double* s, const double* sd, const double* g, const double* pa, double* xdd) {       \
      return kedyn_##ROBOT##_fdm(s, sd, g, pa, xdd);                                                              \
    }                                                                                                             \
    static int accelerations(const double* s, const double* sd, const double* xdd, const KP& kp, double* sdd) { \
      return static_cast<int>(kedyn::ROBOT::accelerations(s, sd, xdd, kp, sdd));                                  \
    }                                                                                                             \
    static void check_state(const double* s, const double* sd, const KP& kp, double* res) {                      \
      kedyn::ROBOT::check_state(s, sd, kp, res);                                                                  \
    }                                                                                                             \
    static int jacobian(const double* s, const KP& kp, double* J) {                                               \
      return static_cast<int>(kedyn::ROBOT::jacobian(s, kp, J));                                                  \
    }                                                                                                             \
  }

KEDYN_NACELLE_KERNEL(H4Kernel, h4);
KEDYN_NACELLE_KERNEL(QuattroKernel, quattro);

#undef KEDYN_NACELLE_KERNEL

static_assert(H4Kernel::n_state == n_state && H4Kernel::n_rate == n_rate, "h4 layout");
static_assert(QuattroKernel::n_state == n_state && QuattroKernel::n_rate == n_rate, "quattro layout");
static_assert(H4Kernel::n_params == 15 && QuattroKernel::n_params == 17, "parameter counts");

}  // namespace nacelle

// Per-robot namespaces in the other robots' style (kernel_params,
// reference_idm), for tables that name the oracle by the robot's name
// (wrench_robots.hpp).
namespace h4 {
inline kedyn::h4::Params kernel_params(const nacelle::Desc& d) { return nacelle::H4Kernel::kparams(d); }
using nacelle::reference_idm;
}  // namespace h4
namespace quattro {
inline kedyn::quattro::Params kernel_params(const nacelle::Desc& d) { return nacelle::QuattroKernel::kparams(d); }
using nacelle::reference_idm;
}  // namespace quattro

}  // namespace kedyn_physics

#define KEDYN_NACELLE_ROBOTS kedyn_physics::nacelle::H4Kernel, kedyn_physics::nacelle::QuattroKernel
