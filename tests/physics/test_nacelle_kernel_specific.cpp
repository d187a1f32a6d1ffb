// What is specific to the generated nacelle kernels (h4, quattro: one row
// each) against the independent oracle (nacelle_model.hpp): each parameter
// doubled alone moves Γ as the oracle says; unread entries have no effect and
// a NaN in a read one is invalid_input. The shared kernel-vs-reference
// comparison is table-driven (test_kernel_reference.cpp).
#include "nacelle_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace kedyn_physics::nacelle;

namespace {
constexpr double tol = 1e-9;  // relative, ‖Γ_kernel − Γ_oracle‖∞ / ‖Γ_oracle‖∞
}

TEMPLATE_TEST_CASE("nacelle kernel: each parameter moves Gamma as the oracle says",
                   "[physics][nacelle][reference][params]", KEDYN_NACELLE_ROBOTS) {
  // Every parameter alone doubled (lengths: +10 %): the kernel follows the oracle (a parameter
  // the kernel read wrongly or ignored would show here), on moving states.
  using K = TestType;
  std::mt19937 rng(5502u);
  const Desc d0 = K::desc();
  const int np = d0.n_params();
  double worst = 0.0, min_effect = HUGE_VAL;
  for (int j = 0; j < np; ++j) {
    Desc d = d0;
    double* q[32];
    d.param_ptrs(q);
    *q[j] *= (j >= 1 && j <= 3) ? 1.1 : 2.0;  // lp, la, Ln: keep the workspace near home reachable
    for (int k = 0; k < 20; ++k) {
      State st;
      REQUIRE(random_state(rng, d, st));
      double gk[4], gr[4], g0[4];
      REQUIRE(K::idm(st, d, gk) == 0);
      REQUIRE(reference_idm_state(st, d, gr) == 0);
      REQUIRE(reference_idm_state(st, d0, g0) == 0);  // the same state (geometry may differ: only a measure)
      worst = std::max(worst, rel_dev(gk, gr, 4));
      if (k == 0) min_effect = std::min(min_effect, rel_dev(g0, gr, 4));
    }
  }
  std::printf("[nacelle %s] %d parameters doubled one at a time: kernel vs oracle max rel dev %.3e "
              "(smallest effect of a doubling on Gamma %.3e)\n",
              K::name, np, worst, min_effect);
  CHECK(worst <= tol);
}

TEMPLATE_TEST_CASE("nacelle kernel: unread entries have no effect; a NaN in a read one is invalid_input",
                   "[physics][nacelle][reference][inputs]", KEDYN_NACELLE_ROBOTS) {
  // docs/kernel-api.md: the kernel must not depend on the component of x, ẋ, ẍ along z
  // (zero in a consistent state); docs/kernel-api.md, "Status": an entry the kernel does not read
  // has no effect; a non-finite entry it reads gives invalid_input (5) and
  // zeros. idm needs neither the nacelle's position p nor its velocity v (the
  // method works with directions, element rates and accelerations): those
  // entries, and the z components of x, ẋ, ẍ, are the unread ones; every
  // other entry of s, sd, sdd is read.
  using K = TestType;
  std::mt19937 rng(5503u);
  const Desc d = K::desc();
  auto unread = [](int which, int e) {
    return e == off_x + 2 || (which < 2 && e >= off_p && e < off_p + 3);
  };
  int differ = 0, n = 0, nan_ok = 0, nan_n = 0, unread_ok = 0, unread_n = 0;
  for (int k = 0; k < 10; ++k) {
    State st;
    REQUIRE(random_state(rng, d, st));
    double g0[4];
    REQUIRE(K::idm(st, d, g0) == 0);
    for (int which = 0; which < 3; ++which) {
      State x = st;
      auto& arr = which == 0 ? x.s : (which == 1 ? x.sd : x.sdd);
      arr[off_x + 2] = uniform(rng, -0.5, 0.5);
      double g[4];
      REQUIRE(K::idm(x, d, g) == 0);
      for (int i = 0; i < 4; ++i)
        if (!(g[i] == g0[i])) ++differ;
      ++n;
      for (int e = 0; e < n_rate; ++e) {
        State y = st;
        auto& arr2 = which == 0 ? y.s : (which == 1 ? y.sd : y.sdd);
        arr2[e] = std::nan("");
        double gy[4] = {1, 1, 1, 1};
        const int status = K::idm(y, d, gy);
        INFO("array " << which << " entry " << e << " status " << status);
        if (unread(which, e)) {
          ++unread_n;
          if (status == 0 && gy[0] == g0[0] && gy[1] == g0[1] && gy[2] == g0[2] && gy[3] == g0[3]) ++unread_ok;
        } else {
          ++nan_n;
          if (status == 5 && gy[0] == 0.0 && gy[1] == 0.0 && gy[2] == 0.0 && gy[3] == 0.0) ++nan_ok;
        }
      }
    }
  }
  std::printf("[nacelle %s] z components of platform x, x_dot, x_ddot changed: %d/%d cases change Gamma; "
              "NaN in a read entry: %d/%d give invalid_input and zeros; NaN in an unread entry (p, v, z "
              "components): %d/%d leave Gamma unchanged\n",
              K::name, differ, n, nan_ok, nan_n, unread_ok, unread_n);
  CHECK(differ == 0);
  CHECK(nan_ok == nan_n);
  CHECK(unread_ok == unread_n);
}
