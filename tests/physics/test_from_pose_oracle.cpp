// from_pose against every robot's oracle: the oracle builds a consistent
// moving state by its own inverse kinematics (wrench_robots.hpp's draw(),
// tests/physics/<robot>_model.hpp), the kernel's from_pose gets only the
// platform's pose, twist and acceleration of that state (a point platform's
// E and its derivatives), and must return the oracle's whole state: every
// element's direction, length, rate and acceleration. Then idm on it gives
// the oracle's reference torques. Seeded random states of several parameter
// sets (the geometry changes with them); the working modes are home:'s.
#include "wrench_robots.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <type_traits>
#include <vector>

using namespace kedyn_physics::wrench;

namespace {

// A trait with the kernel's from_pose (C++ and C ABI).
#define KEDYN_FROM_POSE_ROW(TRAIT, ROBOT)                                                                   \
  struct TRAIT##Pose : TRAIT {                                                                               \
    static constexpr int n_pose = kedyn::ROBOT::n_pose, n_twist = kedyn::ROBOT::n_twist;                    \
    static int from_pose(const double* pose, const double* twist, const double* accel,                      \
                         const KernelParams& kp, double* s, double* sd, double* sdd) {                      \
      return static_cast<int>(kedyn::ROBOT::from_pose(pose, twist, accel, kp, s, sd, sdd));                 \
    }                                                                                                        \
    static int from_pose_c(const double* pose, const double* twist, const double* accel, const double* pa, \
                           double* s, double* sd, double* sdd) {                                             \
      return kedyn_##ROBOT##_from_pose(pose, twist, accel, pa, s, sd, sdd);                                   \
    }                                                                                                        \
  };
KEDYN_FROM_POSE_ROW(FiveBarRobot, five_bar)
KEDYN_FROM_POSE_ROW(RRR3Robot, rrr3)
KEDYN_FROM_POSE_ROW(DeltaRobot, delta)
KEDYN_FROM_POSE_ROW(OrthoglideRobot, orthoglide)
KEDYN_FROM_POSE_ROW(GoughStewartRobot, gough_stewart)
KEDYN_FROM_POSE_ROW(H4Robot, h4)
KEDYN_FROM_POSE_ROW(QuattroRobot, quattro)

double max_abs_diff(const double* a, const double* b, int n) {
  double m = 0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace

TEMPLATE_TEST_CASE("from_pose: the oracle's state from its platform motion alone", "[physics][from_pose]",
                   FiveBarRobotPose, RRR3RobotPose, DeltaRobotPose, OrthoglideRobotPose, GoughStewartRobotPose,
                   H4RobotPose, QuattroRobotPose) {
  using R = TestType;
  std::mt19937 rng(20261216u);
  double worst_s = 0, worst_sd = 0, worst_sdd = 0, worst_gamma = 0;
  int states = 0;
  for (const auto& p : R::param_sets(rng)) {
    const auto kp = R::kparams(p);
    std::vector<double> pa(static_cast<size_t>(R::n_params > 0 ? R::n_params : 1), 0.0);
    std::memcpy(pa.data(), &kp, sizeof(double) * static_cast<size_t>(R::n_params));
    for (int i = 0; i < 10; ++i) {
      typename R::State st;
      REQUIRE(R::draw(rng, p, st, true));
      std::vector<double> pose, twist, accel;
      if constexpr (std::is_same<R, FiveBarRobotPose>::value) {
        pose = {st.E.x(), st.E.y(), 0.0};
        twist = {st.Ed.x(), st.Ed.y(), 0.0};
        accel = {st.Edd.x(), st.Edd.y(), 0.0};
      } else {
        pose.assign(st.s.end() - R::n_pose, st.s.end());
        twist.assign(st.sd.end() - R::n_twist, st.sd.end());
        accel.assign(st.sdd.end() - R::n_twist, st.sdd.end());
      }
      double s[R::n_state], sd[R::n_rate], sdd[R::n_rate];
      REQUIRE(R::from_pose(pose.data(), twist.data(), accel.data(), kp, s, sd, sdd) == 0);
      worst_s = std::max(worst_s, max_abs_diff(s, st.s.data(), R::n_state));
      worst_sd = std::max(worst_sd, max_abs_diff(sd, st.sd.data(), R::n_rate));
      worst_sdd = std::max(worst_sdd, max_abs_diff(sdd, st.sdd.data(), R::n_rate) / 10.0);  // |sdd| up to ~10
      // the C ABI gives the same bits
      double s_c[R::n_state], sd_c[R::n_rate], sdd_c[R::n_rate];
      REQUIRE(R::from_pose_c(pose.data(), twist.data(), accel.data(), pa.data(), s_c, sd_c, sdd_c) == 0);
      CHECK(std::memcmp(s, s_c, sizeof s) == 0);
      CHECK(std::memcmp(sdd, sdd_c, sizeof sdd) == 0);
      // and idm on it is the oracle's torque
      typename R::State mine = st;
      std::copy(s, s + R::n_state, mine.s.begin());
      std::copy(sd, sd + R::n_rate, mine.sd.begin());
      std::copy(sdd, sdd + R::n_rate, mine.sdd.begin());
      double g[R::n_actuators], ref[R::n_actuators];
      REQUIRE(R::idm(mine, kp, g) == 0);
      REQUIRE(R::reference(st, p, nullptr, ref) == 0);
      double scale = 1e-3;
      for (double v : ref) scale = std::max(scale, std::abs(v));
      worst_gamma = std::max(worst_gamma, max_abs_diff(g, ref, R::n_actuators) / scale);
      ++states;
    }
  }
  std::printf("[from_pose] %-14s %d oracle states: |s - s_ref| %.2e, |sd - sd_ref| %.2e, |sdd - sdd_ref|/10 %.2e, "
              "idm vs reference %.2e (relative)\n",
              R::name, states, worst_s, worst_sd, worst_sdd, worst_gamma);
  CHECK(worst_s < 1e-12);
  CHECK(worst_sd < 1e-11);
  CHECK(worst_sdd < 1e-10);
  CHECK(worst_gamma < 1e-10);
}
