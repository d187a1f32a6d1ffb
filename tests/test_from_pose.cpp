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
#include "model/exact.hpp"
#include "model/read_robot.hpp"
#include "pipeline.hpp"
#include "test_support.hpp"

using namespace kedyn;

namespace {

using V = std::array<double, 3>;
using M = std::array<V, 3>;

struct Motion {
  std::vector<double> pose, twist, accel;
};

M rotation(const V& e, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const M K{{{0, -e[2], e[1]}, {e[2], 0, -e[0]}, {-e[1], e[0], 0}}};
  M Q;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Q[i][j] = (i == j ? c : 0) + (1 - c) * e[i] * e[j] + s * K[i][j];
  return Q;
}
V apply(const M& Q, const V& v) {
  return {Q[0][0] * v[0] + Q[0][1] * v[1] + Q[0][2] * v[2], Q[1][0] * v[0] + Q[1][1] * v[1] + Q[1][2] * v[2],
          Q[2][0] * v[0] + Q[2][1] * v[1] + Q[2][2] * v[2]};
}
V cross(const V& a, const V& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

// A smooth motion near home: ~1 cm of translation, a few degrees of turn.
Motion motion_at(const Model& m, double t) {
  Motion q;
  const double w[3] = {1.3, 0.7, 1.1}, ph[3] = {0, 0.4, 1.2}, amp[3] = {0.012, 0.009, 0.011};
  V p = m.home.p, v{0, 0, 0}, a{0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    if (m.planar() && k == m.plane_axis) continue;
    p[k] += amp[k] * std::sin(w[k] * t + ph[k]);
    v[k] = amp[k] * w[k] * std::cos(w[k] * t + ph[k]);
    a[k] = -amp[k] * w[k] * w[k] * std::sin(w[k] * t + ph[k]);
  }
  q.pose.assign(p.begin(), p.end());
  q.twist.assign(v.begin(), v.end());
  q.accel.assign(a.begin(), a.end());
  // the turn: angle th(t) about the unit e
  const double th = 0.06 * std::sin(0.9 * t), thd = 0.054 * std::cos(0.9 * t), thdd = -0.0486 * std::sin(0.9 * t);
  V e{0.3, -0.5, 0.8};
  if (m.planar()) e = {0, 0, 0}, e[m.plane_axis] = 1;
  if (m.platform.kind == PlatformKind::nacelle)
    for (int k = 0; k < 3; ++k) e[k] = to_double(m.platform.nacelle.axis[k]);
  const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  for (double& c : e) c /= n;
  const M Q = rotation(e, th);
  if (m.platform.kind == PlatformKind::spatial) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        q.pose.push_back(Q[i][0] * m.home.R[0][j] + Q[i][1] * m.home.R[1][j] + Q[i][2] * m.home.R[2][j]);
    for (int k = 0; k < 3; ++k) q.twist.push_back(thd * e[k]);
    for (int k = 0; k < 3; ++k) q.accel.push_back(thdd * e[k]);
  }
  if (m.platform.kind == PlatformKind::nacelle) {
    const V x = apply(Q, m.home.x), t_dir = cross(e, x);
    for (int k = 0; k < 3; ++k) q.pose.push_back(x[k]);
    for (int k = 0; k < 3; ++k) q.twist.push_back(thd * t_dir[k]);
    for (int k = 0; k < 3; ++k) q.accel.push_back(thdd * t_dir[k] - thd * thd * x[k]);
  }
  return q;
}

struct States {
  int status;
  std::vector<double> s, sd, sdd;
};

States from_pose(const KernelAbi& k, const Motion& q) {
  States r{0, std::vector<double>(k.n_state, 7.0), std::vector<double>(k.n_rate, 7.0),
           std::vector<double>(k.n_rate, 7.0)};
  r.status = k.from_pose(q.pose.data(), q.twist.data(), q.accel.data(), k.params.data(), r.s.data(), r.sd.data(),
                         r.sdd.data());
  return r;
}

// d/dt at t, 8th-order central differences of f(t) (a vector).
template <class F>
std::vector<double> ddt(const F& f, double t, double h = 1e-3) {
  static const double c[] = {4.0 / 5, -1.0 / 5, 4.0 / 105, -1.0 / 280};
  std::vector<double> out(f(t).size(), 0.0);
  for (int i = 1; i <= 4; ++i) {
    const auto plus = f(t + i * h), minus = f(t - i * h);
    for (size_t j = 0; j < out.size(); ++j) out[j] += c[i - 1] * (plus[j] - minus[j]) / h;
  }
  return out;
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

Model model_of(const std::string& robot) { return read_robot_text(robot_text(robot), robot + ".yaml"); }

}  // namespace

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
    const Generated g = generate(m, {}, "x");
    NumericInputs in;
    std::string why;
    int leg = -1;
    REQUIRE(static_state_at(*g.derivation, m.home.p, m.home.R, in, why, leg));
    Motion q = motion_at(m, 0.0);
    q.pose.assign(m.home.p.begin(), m.home.p.end());
    if (m.platform.kind == PlatformKind::spatial)
      for (const auto& row : m.home.R) q.pose.insert(q.pose.end(), row.begin(), row.end());
    if (m.platform.kind == PlatformKind::nacelle) q.pose.insert(q.pose.end(), m.home.x.begin(), m.home.x.end());
    const States st = from_pose(k, q);
    REQUIRE(st.status == 0);
    CHECK(max_abs_diff(st.s, in.s) < 1e-12);
    // the other mode of leg 1 is a different state: the check can fail
    Model flipped = m;
    flipped.home.branches.assign(m.legs.size(), 1);
    for (size_t l = 0; l < m.legs.size(); ++l) flipped.home.branches[l] = m.home.branches.empty() ? 1 : m.home.branches[l];
    flipped.home.branches[0] = -flipped.home.branches[0];
    const Generated gf = generate(flipped, {}, "x");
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
