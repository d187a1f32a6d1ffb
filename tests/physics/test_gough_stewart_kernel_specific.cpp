// What is specific to the generated Gough–Stewart kernel: the API shape of
// docs/kernel-api.md (sizes, Params fields and order, statuses). The shared
// kernel-vs-reference comparison is table-driven (test_kernel_reference.cpp).
#include "gough_stewart_checks.hpp"
#include "gough_stewart_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <random>
#include <type_traits>

using namespace kedyn_physics::gough_stewart;
namespace kk = kedyn::gough_stewart;

static_assert(kk::n_state == 36, "6 x (x, d) + platform p + R");
static_assert(kk::n_rate == 30, "6 x (x_dot, d_dot) + platform v + omega");
static_assert(kk::n_actuators == 6, "six actuated struts");
static_assert(kk::n_params == 19, "nineteen parameters in robots/gough_stewart.yaml");
static_assert(static_cast<int>(kk::Status::ok) == 0 && static_cast<int>(kk::Status::leg_singular) == 1 &&
                  static_cast<int>(kk::Status::platform_singular) == 2,
              "Status values of docs/kernel-api.md");
static_assert(noexcept(kk::idm(nullptr, nullptr, nullptr, std::declval<const kk::Params&>(), nullptr)),
              "idm is noexcept");
static_assert(std::is_same<decltype(kedyn_gough_stewart_idm(nullptr, nullptr, nullptr, nullptr, nullptr)), int>::value,
              "C ABI returns int");

TEST_CASE("gough_stewart kernel Params: defaults and field order of the robot file", "[physics][gough_stewart][api]") {
  const kk::Params kp{};
  const GoughStewartParams ref{};
  double a[n_params];
  ref.to_array(a);
  static_assert(std::is_standard_layout<kk::Params>::value, "Params is a plain struct");
  static_assert(sizeof(kk::Params) == n_params * sizeof(double), "one double per parameter");
  // File order: the k-th double of Params is the k-th parameter of the file.
  const double* fields = reinterpret_cast<const double*>(&kp);
  for (int k = 0; k < n_params; ++k) {
    INFO("parameter " << k);
    CHECK(fields[k] == a[k]);
  }
  CHECK(kp.g0 == ref.g0);
  CHECK(kp.mcyl == ref.mcyl);
  CHECK(kp.ccyl == ref.ccyl);
  CHECK(kp.Icyl == ref.Icyl);
  CHECK(kp.mrod == ref.mrod);
  CHECK(kp.crod == ref.crod);
  CHECK(kp.Irod == ref.Irod);
  CHECK(kp.mP == ref.mP);
  CHECK(kp.Ixx == ref.Ixx);
  CHECK(kp.Iyy == ref.Iyy);
  CHECK(kp.Izz == ref.Izz);
  CHECK(kp.Ixy == ref.Ixy);
  CHECK(kp.Ixz == ref.Ixz);
  CHECK(kp.Iyz == ref.Iyz);
  CHECK(kp.mrot == ref.mrot);
  CHECK(kp.fv == ref.fv);
  CHECK(kp.fc == ref.fc);
  CHECK(kp.fu == ref.fu);
  CHECK(kp.ft == ref.ft);
  CHECK(offsetof(kk::Params, g0) == 0 * sizeof(double));
  CHECK(offsetof(kk::Params, mP) == 7 * sizeof(double));
  CHECK(offsetof(kk::Params, Iyz) == 13 * sizeof(double));
  CHECK(offsetof(kk::Params, ft) == 18 * sizeof(double));
}

