// Singular Delta states: the kernel reports the status of docs/kernel-api.md and writes
// zero torques (never NaN), through both entry points.
//  * leg singular: the rod of one leg in the plane perpendicular to y_p = z × x_p
//    (x_a ⟂ y_p, κ = lp x_a·y_p = 0), on an otherwise regular state; also the
//    stretched arm x_a = x_p, and κ/|g| just above / below the threshold;
//  * platform singular: the real pose with all three rods vertical (columns
//    x_a/κ of A parallel), legs regular.
#include "delta_checks.hpp"
#include "delta_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

using namespace kedyn_physics::delta;
namespace kk = kedyn::delta;

namespace {

const double nan_ = std::numeric_limits<double>::quiet_NaN();

void set3(std::array<double, n_state>& s, int o, const Vec3& v) {
  for (int c = 0; c < 3; ++c) s[o + c] = v(c);
}

// Both entry points must give `status` and zero torques.
void expect_status(const DeltaState& x, int status) {
  const kk::Params kp{};
  double g[3] = {nan_, nan_, nan_}, gc[3] = {nan_, nan_, nan_};
  CHECK(static_cast<int>(kk::idm(x.s.data(), x.sd.data(), x.sdd.data(), kp, g)) == status);
  CHECK(kedyn_delta_idm(x.s.data(), x.sd.data(), x.sdd.data(), nullptr, gc) == status);
  for (int k = 0; k < 3; ++k) {
    CHECK(g[k] == 0.0);
    CHECK(gc[k] == 0.0);
  }
}

}  // namespace

TEST_CASE("delta kernel: leg singular (x_a ⟂ y_p) gives leg_singular and zero torques", "[physics][delta][status]") {
  const DeltaParams p{};
  std::mt19937 rng(1u);
  for (int leg = 0; leg < n_legs; ++leg) {
    DeltaState st;
    REQUIRE(random_state(rng, p, st));
    const Vec3 xp = load3(st.s.data(), 6 * leg);
    const Vec3 yp = axis(leg).cross(xp);
    INFO("leg " << leg + 1);
    // Rod along the joint axis: in the plane ⟂ y_p.
    {
      DeltaState x = st;
      set3(x.s, 6 * leg + 3, axis(leg));
      expect_status(x, 1);
    }
    // Stretched arm: x_a = x_p (also ⟂ y_p).
    {
      DeltaState x = st;
      set3(x.s, 6 * leg + 3, xp);
      expect_status(x, 1);
    }
    // A rod tilted out of that plane by 1e-11 rad (|κ|/|g| = 1e-11) trips; by 1e-6 it does not.
    {
      DeltaState x = st;
      const Vec3 in_plane = (0.6 * xp + 0.8 * axis(leg)).normalized();
      set3(x.s, 6 * leg + 3, (in_plane + 1e-11 * yp).normalized());
      expect_status(x, 1);
      set3(x.s, 6 * leg + 3, (in_plane + 1e-6 * yp).normalized());
      double g[3];
      CHECK(kk::idm(x.s.data(), x.sd.data(), x.sdd.data(), kk::Params{}, g) != kk::Status::leg_singular);
    }
  }
}

TEST_CASE("delta kernel: a real parallel-singular pose gives platform_singular and zero torques",
          "[physics][delta][status]") {
  const DeltaParams p{};
  // cos q = −(rb − rp)/lp on every leg: each elbow straight above its tip, at
  // platform position (0, 0, −(lp sin q + la)); all rods vertical.
  const double cq = -0.15 / p.lp, sq = std::sqrt(1.0 - cq * cq);
  DeltaState x;
  const Vec3 pP(0.0, 0.0, -(p.lp * sq + p.la));
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 xp = cq * radial(i) + sq * down_dir(i);
    const Vec3 A = base_point(i) + p.lp * xp;
    const Vec3 xa = (pP + attach(i) - A) / p.la;
    REQUIRE((xa + Vec3::UnitZ()).norm() < 1e-15);  // the pose closes with vertical rods
    set3(x.s, 6 * i, xp);
    set3(x.s, 6 * i + 3, xa);
    REQUIRE(std::abs(xa.dot(axis(i).cross(xp))) > 0.5);  // legs regular
  }
  set3(x.s, 18, pP);
  expect_status(x, 2);
}
