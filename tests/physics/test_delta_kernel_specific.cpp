// What is specific to the generated Delta kernel: the API shape of
// docs/kernel-api.md (sizes, Params fields and order, statuses). The shared
// kernel-vs-reference comparison is table-driven (test_kernel_reference.cpp).
#include "delta_checks.hpp"
#include "delta_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <random>
#include <type_traits>

using namespace kedyn_physics::delta;
namespace kk = kedyn::delta;

static_assert(kk::n_state == 21, "delta state: 6 directions x 3 + platform p");
static_assert(kk::n_rate == 21, "delta rates: 6 direction rates x 3 + platform v");
static_assert(kk::n_actuators == 3, "three actuated base revolutes");
static_assert(kk::n_params == 10, "ten parameters in robots/delta.yaml");
static_assert(static_cast<int>(kk::Status::ok) == 0 && static_cast<int>(kk::Status::leg_singular) == 1 &&
                  static_cast<int>(kk::Status::platform_singular) == 2,
              "Status values of docs/kernel-api.md");
static_assert(noexcept(kk::idm(nullptr, nullptr, nullptr, std::declval<const kk::Params&>(), nullptr)),
              "idm is noexcept");
static_assert(std::is_same<decltype(kedyn_delta_idm(nullptr, nullptr, nullptr, nullptr, nullptr)), int>::value,
              "C ABI returns int");

TEST_CASE("delta kernel Params: defaults and field order of the robot file", "[physics][delta][api]") {
  const kk::Params kp{};
  const DeltaParams ref{};
  CHECK(kp.g0 == ref.g0);
  CHECK(kp.lp == ref.lp);
  CHECK(kp.la == ref.la);
  CHECK(kp.mp == ref.mp);
  CHECK(kp.ma == ref.ma);
  CHECK(kp.mP == ref.mP);
  CHECK(kp.Irot == ref.Irot);
  CHECK(kp.fv == ref.fv);
  CHECK(kp.fc == ref.fc);
  CHECK(kp.fs == ref.fs);
  static_assert(std::is_standard_layout<kk::Params>::value, "Params is a plain struct");
  static_assert(sizeof(kk::Params) == n_params * sizeof(double), "one double per parameter");
  CHECK(offsetof(kk::Params, g0) == 0 * sizeof(double));
  CHECK(offsetof(kk::Params, lp) == 1 * sizeof(double));
  CHECK(offsetof(kk::Params, la) == 2 * sizeof(double));
  CHECK(offsetof(kk::Params, mp) == 3 * sizeof(double));
  CHECK(offsetof(kk::Params, ma) == 4 * sizeof(double));
  CHECK(offsetof(kk::Params, mP) == 5 * sizeof(double));
  CHECK(offsetof(kk::Params, Irot) == 6 * sizeof(double));
  CHECK(offsetof(kk::Params, fv) == 7 * sizeof(double));
  CHECK(offsetof(kk::Params, fc) == 8 * sizeof(double));
  CHECK(offsetof(kk::Params, fs) == 9 * sizeof(double));
}

