// The Gough-Stewart kernel across a wide workspace (+-15 cm, +-0.8 rad about
// every axis, random rates and accelerations), against the oracle. The
// idm's 6x6 solve runs Gaussian elimination in a row order fixed at
// generation time and falls back to partial pivoting where one of its
// multipliers exceeds 2; near home that never happens, out here it does
// (an instrumented build took it 113 times over these 5000 states, idm and
// the fdm's former LU together), so both paths of the idm are checked here,
// and the fdm's L D L^T of its symmetric M far from home.
#include "gough_stewart_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::gough_stewart;
namespace kk = kedyn::gough_stewart;

TEST_CASE("gough_stewart kernel: idm and fdm agree with the oracle across a wide workspace",
          "[physics][gough_stewart][wide]") {
  std::mt19937 rng(20261213);
  const GoughStewartParams prm{};
  const kk::Params kp{};
  int states = 0;
  double worst_idm = 0, worst_fdm = 0;
  for (int attempt = 0; attempt < 40000 && states < 5000; ++attempt) {
    PoseMotion m;
    double ang[3], angd[3], angdd[3];
    for (int k = 0; k < 3; ++k) {
      m.p(k) = home_p[k] + uniform(rng, -0.15, 0.15);
      m.v(k) = uniform(rng, -0.5, 0.5);
      m.a(k) = uniform(rng, -5, 5);
      ang[k] = uniform(rng, -0.8, 0.8);
      angd[k] = uniform(rng, -1, 1);
      angdd[k] = uniform(rng, -5, 5);
    }
    euler_zyx(ang, angd, angdd, m);
    GoughStewartState st;
    if (!inverse_kinematics(m, st) || st.platform_cond < 0.02) continue;
    ++states;
    double ref[6], g[6];
    REQUIRE(reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), prm, ref) == 0);
    REQUIRE(kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g) == kk::Status::ok);
    double scale = 1;
    for (double v : ref) scale = std::max(scale, std::abs(v));
    for (int k = 0; k < 6; ++k) worst_idm = std::max(worst_idm, std::abs(g[k] - ref[k]) / scale);

    double xdd[6];
    REQUIRE(kk::fdm(st.s.data(), st.sd.data(), ref, kp, xdd) == kk::Status::ok);
    const double acc_scale = 1 + std::max(m.a.norm(), m.al.norm());
    for (int k = 0; k < 3; ++k) {
      worst_fdm = std::max(worst_fdm, std::abs(xdd[k] - m.a(k)) / acc_scale);
      worst_fdm = std::max(worst_fdm, std::abs(xdd[3 + k] - m.al(k)) / acc_scale);
    }
  }
  std::printf("gough_stewart wide workspace: %d states, idm vs oracle %.2e, fdm vs oracle %.2e\n", states, worst_idm,
              worst_fdm);
  CHECK(states == 5000);
  CHECK(worst_idm < 1e-12);
  CHECK(worst_fdm < 1e-10);
}
