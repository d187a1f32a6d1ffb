// from_pose of every bundled robot, through the C ABI: along a smooth
// platform motion near home (a translation and a turn about a fixed axis,
// the nacelle's about its own), the state it returns closes every leg
// (check_state's residuals vanish), its sd and sdd are the time derivatives
// of its s and sd (8th-order central differences), the platform's entries
// copy the pose, and at home it is the working mode the generator's home
// check builds from home: branches. A pose out of reach is unreachable with
// zeros.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "check/home_check.hpp"
#include "kernel_table.hpp"
#include "platform_motion.hpp"
#include "model/exact.hpp"
#include "model/read_robot.hpp"
#include "pipeline.hpp"
#include "test_support.hpp"

using namespace kedyn;
using namespace platform_motion;

TEST_CASE("from_pose: closed legs, rates and accelerations are the derivatives of the state", "[from_pose]") {
  for (const KernelAbi& k : kernels()) {
    INFO(k.name);
    const Model m = model_of(k.name);
    double worst_res = 0, worst_sd = 0, worst_sdd = 0, worst_copy = 0;
    for (double t = 0.2; t < 3.0; t += 0.4) {
      const Motion q = motion_at(m, t);
      const States st = from_pose(k, q);
      REQUIRE(st.status == 0);
      std::vector<double> res(static_cast<size_t>(k.n_residuals));
      k.check_state(st.s.data(), st.sd.data(), k.params.data(), res.data());
      for (double r : res) worst_res = std::max(worst_res, std::abs(r));
      const auto s_of = [&](double u) { return from_pose(k, motion_at(m, u)).s; };
      const auto sd_of = [&](double u) { return from_pose(k, motion_at(m, u)).sd; };
      // the elements' entries of s and sd correspond one to one (x / x_dot, d / d_dot);
      // the platform's rates are the twist, not derivatives of R or x entries
      const int n_elements = k.n_rate - (m.platform.kind == PlatformKind::point ? 0 : k.n_twist);
      const std::vector<double> ds = ddt(s_of, t);
      worst_sd = std::max(worst_sd, max_abs_diff(std::vector<double>(ds.begin(), ds.begin() + n_elements),
                                                 std::vector<double>(st.sd.begin(), st.sd.begin() + n_elements)));
      worst_sdd = std::max(worst_sdd, max_abs_diff(ddt(sd_of, t), st.sdd));
      // the platform's own entries are the pose's (a point platform has none)
      const int n_own = m.platform.kind == PlatformKind::point ? 0 : k.n_pose;
      for (int i = 0; i < n_own; ++i) worst_copy = std::max(worst_copy, std::abs(st.s[k.n_state - n_own + i] - q.pose[i]));
    }
    CHECK(worst_res < 1e-12);
    CHECK(worst_sd < 1e-8);
    CHECK(worst_sdd < 1e-7);
    CHECK(worst_copy == 0.0);
    WARN(k.name << ": residual " << worst_res << ", sd vs d/dt s " << worst_sd << ", sdd vs d/dt sd " << worst_sdd);
  }
}

TEST_CASE("from_pose at home picks the working mode of home: branches", "[from_pose]") {
  for (const KernelAbi& k : kernels()) {
    INFO(k.name);
    const Model m = model_of(k.name);
    GenerateOptions idm_only;
    idm_only.only = {"idm"};
    const Generated g = generate(m, idm_only, "x");
    NumericInputs in;
    std::string why;
    int leg = -1;
    REQUIRE(static_state_at(*g.derivation, m.home.p, m.home.R, in, why, leg));
    Motion q = motion_at(m, 0.0);
    q.pose.assign(m.home.p.begin(), m.home.p.end());
    if (m.platform.kind == PlatformKind::spatial)
      for (const auto& row : m.home.R) q.pose.insert(q.pose.end(), row.begin(), row.end());
    if (m.turns_about_axis()) q.pose.insert(q.pose.end(), m.turning_home().begin(), m.turning_home().end());
    REQUIRE(static_cast<int>(q.pose.size()) == k.n_pose);
    const States st = from_pose(k, q);
    REQUIRE(st.status == 0);
    CHECK(max_abs_diff(st.s, in.s) < 1e-12);
    // the other mode of leg 1 is a different state: the check can fail
    Model flipped = m;
    flipped.home.branches.assign(m.legs.size(), 1);
    for (size_t l = 0; l < m.legs.size(); ++l) flipped.home.branches[l] = m.home.branches.empty() ? 1 : m.home.branches[l];
    flipped.home.branches[0] = -flipped.home.branches[0];
    const Generated gf = generate(flipped, idm_only, "x");
    NumericInputs other;
    if (static_state_at(*gf.derivation, m.home.p, m.home.R, other, why, leg) &&
        gf.derivation->legs[0].rate != LegRate::strut)
      CHECK(max_abs_diff(st.s, other.s) > 1e-3);
  }
}

TEST_CASE("from_pose: a pose out of reach is unreachable, with zeros", "[from_pose]") {
  for (const KernelAbi& k : kernels()) {
    INFO(k.name);
    const Model m = model_of(k.name);
    Motion q = motion_at(m, 0.5);
    for (int c = 0; c < 3; ++c)
      if (!m.planar() || c != m.plane_axis) q.pose[c] += 10.0;  // 10 m away: no leg of these robots reaches
    const States st = from_pose(k, q);
    const bool strut_robot = k.name == "gough_stewart";  // a strut reaches any point: its length is the joint
    if (strut_robot) {
      CHECK(st.status == 0);
      continue;
    }
    CHECK(st.status == 4);
    for (const auto* v : {&st.s, &st.sd, &st.sdd})
      CHECK(std::all_of(v->begin(), v->end(), [](double x) { return x == 0.0; }));
  }
}
