// The plane rule of docs/kernel-api.md for the 3-RRR (plane: [0, 0, 1]): the kernel does
// not read, and its result does not depend on, the z components of x, ẋ, ẍ,
// p, v, a; the x, y components of ω and α; the entries of R outside its 2×2
// block. Gravity (0, 0, −g0) is normal to the plane: it is carried by the
// joints and Γ does not depend on g0.
#include "rrr3_checks.hpp"
#include "rrr3_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

using namespace kedyn_physics::rrr3;
namespace kk = kedyn::rrr3;

namespace {

// Every out-of-plane entry of the layout.
void fill_out_of_plane(RRR3State& st, double (*value)(std::mt19937&, double), std::mt19937& rng) {
  for (int e = 0; e < 6; ++e) {
    st.s[3 * e + 2] = value(rng, 0.5);
    st.sd[3 * e + 2] = value(rng, 5.0);
    st.sdd[3 * e + 2] = value(rng, 50.0);
  }
  st.s[off_pos + 2] = value(rng, 0.5);      // p_z
  st.sd[off_pos + 2] = value(rng, 5.0);     // v_z
  st.sdd[off_pos + 2] = value(rng, 50.0);   // a_z
  st.sd[off_omega] = value(rng, 5.0);       // ω_x
  st.sd[off_omega + 1] = value(rng, 5.0);   // ω_y
  st.sdd[off_omega] = value(rng, 50.0);     // α_x
  st.sdd[off_omega + 1] = value(rng, 50.0); // α_y
  const int outside[5] = {2, 5, 6, 7, 8};   // R(0,2), R(1,2), R(2,0), R(2,1), R(2,2)
  for (int k : outside) st.s[off_R + k] = value(rng, 1.0);
}

double junk_uniform(std::mt19937& rng, double scale) { return kedyn_physics::common::uniform(rng, -scale, scale); }
double junk_nan(std::mt19937&, double) { return std::numeric_limits<double>::quiet_NaN(); }
double junk_huge(std::mt19937& rng, double) {
  return kedyn_physics::common::uniform(rng, 0.0, 1.0) < 0.5 ? 1e300 : -1e300;
}

bool same(const double a[3], const double b[3]) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }

}  // namespace

TEST_CASE("rrr3 kernel ignores the out-of-plane entries (random, NaN, huge)", "[physics][rrr3][plane]") {
  std::mt19937 rng(5u);
  const kk::Params kp{};
  double (*fills[3])(std::mt19937&, double) = {junk_uniform, junk_nan, junk_huge};
  const char* names[3] = {"random values", "NaN", "+-1e300"};
  for (int f = 0; f < 3; ++f) {
    int differ = 0, bad_status = 0;
    for (int k = 0; k < 100; ++k) {
      RRR3State st;
      REQUIRE(random_state(rng, RRR3Params{}, st));
      double g0[3], g1[3], gc[3];
      REQUIRE(kk::idm(st.s.data(), st.sd.data(), st.sdd.data(), kp, g0) == kk::Status::ok);
      RRR3State junk = st;
      fill_out_of_plane(junk, fills[f], rng);
      if (kk::idm(junk.s.data(), junk.sd.data(), junk.sdd.data(), kp, g1) != kk::Status::ok) ++bad_status;
      if (kedyn_rrr3_idm(junk.s.data(), junk.sd.data(), junk.sdd.data(), nullptr, gc) != 0) ++bad_status;
      if (!same(g0, g1) || !same(g0, gc)) ++differ;
    }
    std::printf("[rrr3 plane] out-of-plane entries = %s: %d/100 states differ, %d bad statuses\n", names[f],
                differ, bad_status);
    INFO(names[f]);
    CHECK(differ == 0);
    CHECK(bad_status == 0);
  }
}

TEST_CASE("rrr3 reference ignores the out-of-plane entries too", "[physics][rrr3][plane]") {
  std::mt19937 rng(6u);
  int differ = 0;
  for (int k = 0; k < 100; ++k) {
    RRR3State st;
    REQUIRE(random_state(rng, RRR3Params{}, st));
    double g0[3], g1[3];
    REQUIRE(reference_idm_state(st, RRR3Params{}, g0) == 0);
    RRR3State junk = st;
    fill_out_of_plane(junk, junk_uniform, rng);
    REQUIRE(reference_idm_state(junk, RRR3Params{}, g1) == 0);
    if (!same(g0, g1)) ++differ;
  }
  CHECK(differ == 0);
}

TEST_CASE("rrr3 kernel: gravity normal to the plane has no effect (Γ independent of g0)",
          "[physics][rrr3][plane]") {
  std::mt19937 rng(8u);
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    RRR3Params p = k < 50 ? RRR3Params{} : perturbed_params(rng, 0.3);
    RRR3State st;
    REQUIRE(random_state(rng, p, st));
    double ga[3], gb[3];
    REQUIRE(kernel_idm(st, p, ga) == 0);
    p.g0 = k % 2 ? 0.0 : 1000.0;
    REQUIRE(kernel_idm(st, p, gb) == 0);
    worst = std::max(worst, rel_dev3(gb, ga));
  }
  std::printf("[rrr3 plane] g0 -> 0 or 1000: max rel change of Γ %.3e\n", worst);
  CHECK(worst < 1e-14);
}
