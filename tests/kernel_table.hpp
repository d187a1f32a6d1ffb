// Every bundled robot's generated kernel through its C ABI, the way an
// external caller sees it: sizes, the parameters' defaults and one pointer
// per function. Table-driven kernel tests iterate kernels(); a new robot is
// one row here (and its kernel linked in tests/CMakeLists.txt).
#pragma once

#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "delta4_idm.hpp"
#include "delta_idm.hpp"
#include "five_bar_idm.hpp"
#include "gough_stewart_idm.hpp"
#include "h4_idm.hpp"
#include "orthoglide_idm.hpp"
#include "quattro_idm.hpp"
#include "rrr3_idm.hpp"

struct KernelAbi {
  std::string name;
  int n_state, n_rate, n_actuators, n_params, n_xdd, n_wrench, n_dof, n_pose, n_twist, n_residuals;
  std::vector<double> params;  // defaults, as the C ABI's array (one 0 when there are none)
  int (*idm)(const double*, const double*, const double*, const double*, double*);
  void (*check_state)(const double*, const double*, const double*, double*);
  int (*fdm)(const double*, const double*, const double*, const double*, double*);
  int (*accelerations)(const double*, const double*, const double*, const double*, double*);
  int (*idm_wrench)(const double*, const double*, const double*, const double*, const double*, double*);
  int (*fdm_wrench)(const double*, const double*, const double*, const double*, const double*, double*);
  int (*jacobian)(const double*, const double*, double*);
  int (*from_pose)(const double*, const double*, const double*, const double*, double*, double*, double*);
  int (*from_joints)(const double*, const double*, const double*, const double*, double*, double*, double*);
  // The C++ from_joints that also tells how many Newton iterations it took.
  int (*from_joints_counted)(const double*, const double*, const double*, const double*, double*, double*, double*,
                             int*);
  // Prepared parameters: n_prepared doubles from prepare(params, prepared), then
  // idm_prepared, fdm_prepared, idm_wrench_prepared, fdm_wrench_prepared and
  // accelerations_prepared with the prepared array in place of params.
  int n_prepared;
  void (*prepare)(const double*, double*);
  int (*idm_prepared)(const double*, const double*, const double*, const double*, double*);
  int (*fdm_prepared)(const double*, const double*, const double*, const double*, double*);
  int (*idm_wrench_prepared)(const double*, const double*, const double*, const double*, const double*, double*);
  int (*fdm_wrench_prepared)(const double*, const double*, const double*, const double*, const double*, double*);
  int (*accelerations_prepared)(const double*, const double*, const double*, const double*, double*);
  // Identification: pi[n_dynamic] of the params, Y[n_actuators * n_dynamic], Yb[n_actuators * n_base].
  int n_dynamic, n_base;
  int (*dynamic_parameters)(const double*, double*);
  int (*regressor)(const double*, const double*, const double*, const double*, double*);
  int (*regressor_base)(const double*, const double*, const double*, const double*, double*);
};

// The C++ API's from_joints(..., int& iterations) behind a C-like pointer.
template <class P, class F>
int call_counted(F f, const double* q, const double* qd, const double* qdd, const double* params, double* s,
                 double* sd, double* sdd, int* iterations) {
  P p{};
  if (sizeof(P) > 1) std::memcpy(static_cast<void*>(&p), params, sizeof(P));
  return static_cast<int>(f(q, qd, qdd, p, s, sd, sdd, *iterations));
}

// The parameters' defaults, as the C ABI's array.
template <class P>
std::vector<double> kernel_defaults(int n) {
  static_assert(std::is_standard_layout<P>::value, "Params is a plain struct of doubles");
  const P p{};
  std::vector<double> a(static_cast<size_t>(n > 0 ? n : 1), 0.0);
  if (n > 0) std::memcpy(a.data(), &p, sizeof(double) * static_cast<size_t>(n));
  return a;
}

#define KEDYN_KERNEL_ROW(R, NAME)                                                                                    \
  KernelAbi {                                                                                                       \
    #R, KEDYN_##NAME##_N_STATE, KEDYN_##NAME##_N_RATE, KEDYN_##NAME##_N_ACTUATORS, KEDYN_##NAME##_N_PARAMS,         \
        KEDYN_##NAME##_N_XDD, KEDYN_##NAME##_N_WRENCH, KEDYN_##NAME##_N_DOF, KEDYN_##NAME##_N_POSE,                 \
        KEDYN_##NAME##_N_TWIST, KEDYN_##NAME##_N_RESIDUALS,                                                         \
        kernel_defaults<kedyn::R::Params>(KEDYN_##NAME##_N_PARAMS), kedyn_##R##_idm, kedyn_##R##_check_state,      \
        kedyn_##R##_fdm, kedyn_##R##_accelerations, kedyn_##R##_idm_wrench, kedyn_##R##_fdm_wrench,                 \
        kedyn_##R##_jacobian, kedyn_##R##_from_pose, kedyn_##R##_from_joints,                                       \
        [](const double* q, const double* qd, const double* qdd, const double* params, double* s, double* sd,       \
           double* sdd, int* it) {                                                                                  \
          using Signature = kedyn::R::Status (*)(const double*, const double*, const double*,                       \
                                                 const kedyn::R::Params&, double*, double*, double*, int&) noexcept; \
          return call_counted<kedyn::R::Params>(static_cast<Signature>(kedyn::R::from_joints), q, qd, qdd, params,  \
                                                s, sd, sdd, it);                                                    \
        },                                                                                                          \
        KEDYN_##NAME##_N_PREPARED, kedyn_##R##_prepare, kedyn_##R##_idm_prepared, kedyn_##R##_fdm_prepared,         \
        kedyn_##R##_idm_wrench_prepared, kedyn_##R##_fdm_wrench_prepared, kedyn_##R##_accelerations_prepared,       \
        KEDYN_##NAME##_N_DYNAMIC, KEDYN_##NAME##_N_BASE, kedyn_##R##_dynamic_parameters, kedyn_##R##_regressor,      \
        kedyn_##R##_regressor_base                                                                                  \
  }

inline const std::vector<KernelAbi>& kernels() {
  static const std::vector<KernelAbi> k = {
      KEDYN_KERNEL_ROW(five_bar, FIVE_BAR),         KEDYN_KERNEL_ROW(rrr3, RRR3), KEDYN_KERNEL_ROW(delta, DELTA),
      KEDYN_KERNEL_ROW(orthoglide, ORTHOGLIDE),     KEDYN_KERNEL_ROW(gough_stewart, GOUGH_STEWART),
      KEDYN_KERNEL_ROW(h4, H4),                     KEDYN_KERNEL_ROW(quattro, QUATTRO),
      KEDYN_KERNEL_ROW(delta4, DELTA4)};
  return k;
}
