// A closed-form special case shared by every bundled kernel, one row per
// robot (robot_table.hpp): at rest (ṡ = s̈ = 0) without gravity, Γ = 0
// exactly (friction present but inactive: sign(0) = 0), through the C++
// entry point and the C ABI, for the file's and perturbed parameters. The
// statics with gravity (each robot's virtual work or potential energy) stay
// in test_<robot>_static.cpp.
#include "robot_table.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

template <class R>
void zero_gravity_row() {
  using Params = typename R::Params;
  std::mt19937 rng(3u);
  double worst = 0.0;
  int n = 0;
  for (int set = 0; set < 3; ++set) {
    Params p = set == 0 ? Params{} : R::perturb(rng);
    p.g0 = 0.0;
    for (int k = 0; k < 50; ++k) {
      typename R::State st;
      REQUIRE(R::draw(rng, p, st, false));
      double g[R::n_actuators], gc[R::n_actuators];
      REQUIRE(R::idm_k(st, p, g) == 0);
      REQUIRE(R::idm_c(st, p, gc) == 0);
      for (int i = 0; i < R::n_actuators; ++i) worst = std::max({worst, std::abs(g[i]), std::abs(gc[i])});
      ++n;
    }
  }
  std::printf("[static] %s: at rest without gravity, %d states: max |Gamma| %.3e\n", R::name, n, worst);
  CHECK(worst == 0.0);
}

}  // namespace

#define KEDYN_STATIC_ROW(R, NAME)                                                                           \
  TEST_CASE("kernel at rest without gravity gives zero torque: " NAME, "[physics][static][" NAME "]") {   \
    zero_gravity_row<R>();                                                                                  \
  }

KEDYN_TABLE_ROWS(KEDYN_STATIC_ROW)
