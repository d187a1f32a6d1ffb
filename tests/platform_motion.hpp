// A smooth platform motion near home for every kind of platform, random
// motions with large rates, the kernels' from_pose through the C ABI, and
// the joint coordinates of a state read off it by their definition
// (docs/kernel-api.md): shared by the front ends' and the identification's
// kernel-table tests.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernel_table.hpp"
#include "model/exact.hpp"
#include "model/read_robot.hpp"
#include "numeric/static_state.hpp"
#include "pipeline.hpp"
#include "test_support.hpp"

namespace platform_motion {

using namespace kedyn;

using V = std::array<double, 3>;
using M = std::array<V, 3>;

struct Motion {
  std::vector<double> pose, twist, accel;
};

inline M rotation(const V& e, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const M K{{{0, -e[2], e[1]}, {e[2], 0, -e[0]}, {-e[1], e[0], 0}}};
  M Q;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Q[i][j] = (i == j ? c : 0) + (1 - c) * e[i] * e[j] + s * K[i][j];
  return Q;
}
inline V apply(const M& Q, const V& v) {
  return {Q[0][0] * v[0] + Q[0][1] * v[1] + Q[0][2] * v[2], Q[1][0] * v[0] + Q[1][1] * v[1] + Q[1][2] * v[2],
          Q[2][0] * v[0] + Q[2][1] * v[1] + Q[2][2] * v[2]};
}
inline V cross(const V& a, const V& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
inline double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// A smooth motion near home: ~1 cm of translation, a few degrees of turn;
// `rate` runs it faster (rates times rate, accelerations times rate^2).
inline Motion motion_at_unit_rate(const Model& m, double t);
inline Motion motion_at(const Model& m, double t, double rate = 1.0) {
  Motion q = motion_at_unit_rate(m, rate * t);
  for (double& v : q.twist) v *= rate;
  for (double& a : q.accel) a *= rate * rate;
  return q;
}
inline Motion motion_at_unit_rate(const Model& m, double t) {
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
  if (m.turns_about_axis())
    for (int k = 0; k < 3; ++k) e[k] = to_double(m.turning_axis()[k]);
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
  if (m.turns_about_axis()) {  // the nacelle's x, or a tool's t
    const V x = apply(Q, m.turning_home()), t_dir = cross(e, x);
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

inline States from_pose(const KernelAbi& k, const Motion& q) {
  States r{0, std::vector<double>(k.n_state, 7.0), std::vector<double>(k.n_rate, 7.0),
           std::vector<double>(k.n_rate, 7.0)};
  r.status = k.from_pose(q.pose.data(), q.twist.data(), q.accel.data(), k.params.data(), r.s.data(), r.sd.data(),
                         r.sdd.data());
  return r;
}

// A random motion near home with large rates and accelerations (m/s, rad/s, and per s).
inline Motion random_motion(const Model& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Motion q;
  V p = m.home.p, v, a;
  for (int k = 0; k < 3; ++k) {
    const bool out = m.planar() && k == m.plane_axis;
    p[k] += out ? 0 : 0.015 * u(rng);
    v[k] = out ? 0 : 1.5 * u(rng);
    a[k] = out ? 0 : 20 * u(rng);
  }
  q.pose.assign(p.begin(), p.end());
  q.twist.assign(v.begin(), v.end());
  q.accel.assign(a.begin(), a.end());
  V e{u(rng), u(rng), u(rng)};
  if (m.planar()) e = {0, 0, 0}, e[m.plane_axis] = 1;
  if (m.turns_about_axis())
    for (int k = 0; k < 3; ++k) e[k] = to_double(m.turning_axis()[k]);
  const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  for (double& c : e) c /= n;
  const double th = 0.15 * u(rng), thd = 2 * u(rng), thdd = 20 * u(rng);
  const M Q = rotation(e, th);
  if (m.platform.kind == PlatformKind::spatial) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        q.pose.push_back(Q[i][0] * m.home.R[0][j] + Q[i][1] * m.home.R[1][j] + Q[i][2] * m.home.R[2][j]);
    // any angular velocity and acceleration (in the plane's normal for a planar robot)
    for (int k = 0; k < 3; ++k) q.twist.push_back(m.planar() ? thd * e[k] : 2 * u(rng));
    for (int k = 0; k < 3; ++k) q.accel.push_back(m.planar() ? thdd * e[k] : 20 * u(rng));
  }
  if (m.turns_about_axis()) {  // the nacelle's x, or a tool's t
    const V x = apply(Q, m.turning_home()), t_dir = cross(e, x);
    for (int k = 0; k < 3; ++k) q.pose.push_back(x[k]);
    for (int k = 0; k < 3; ++k) q.twist.push_back(thd * t_dir[k]);
    for (int k = 0; k < 3; ++k) q.accel.push_back(thdd * t_dir[k] - thd * thd * x[k]);
  }
  return q;
}

// A motion's pose moved by `dist` along a fixed direction and turned by `angle` (a guess near it).
inline Motion perturbed(const Model& m, Motion q, double dist, double angle) {
  V u{0.6, -0.5, 0.62};
  if (m.planar()) u[m.plane_axis] = 0;
  const double n = std::sqrt(dot(u, u));
  for (int c = 0; c < 3; ++c) q.pose[c] += dist * u[c] / n;
  V e{-0.2, 0.7, 0.68};
  if (m.planar()) e = {0, 0, 0}, e[m.plane_axis] = 1;
  if (m.turns_about_axis())
    for (int c = 0; c < 3; ++c) e[c] = to_double(m.turning_axis()[c]);
  const double ne = std::sqrt(dot(e, e));
  for (double& c : e) c /= ne;
  const M Q = rotation(e, angle);
  if (m.platform.kind == PlatformKind::spatial)
    for (int j = 0; j < 3; ++j) {
      const V col = apply(Q, {q.pose[3 + j], q.pose[6 + j], q.pose[9 + j]});
      for (int i = 0; i < 3; ++i) q.pose[3 + 3 * i + j] = col[i];
    }
  if (m.turns_about_axis()) {
    const V x = apply(Q, {q.pose[3], q.pose[4], q.pose[5]});
    for (int c = 0; c < 3; ++c) q.pose[3 + c] = x[c];
  }
  return q;
}

// Consistent states: from_pose of random motions, the ones it reaches (count of them, else it throws).
inline std::vector<States> random_states(const KernelAbi& k, const Model& m, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<States> out;
  for (int tries = 0; tries < 50 * count && static_cast<int>(out.size()) < count; ++tries) {
    States st = from_pose(k, random_motion(m, rng));
    if (st.status == 0) out.push_back(st);
  }
  if (static_cast<int>(out.size()) < count) throw std::runtime_error("random_states: too few reachable poses");
  return out;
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

inline double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

inline Model model_of(const std::string& robot) { return read_robot_text(robot_text(robot), robot + ".yaml"); }

// How to read each actuator's joint coordinate off a state (SPEC's definition).
struct JointReading {
  bool angle = false;
  int s_offset = 0, rate_offset = 0;  // x (angle) or d
  V z{0, 0, 0}, zero{0, 0, 0};
};

struct Joints {
  std::vector<double> q, qd, qdd;
};


inline std::vector<JointReading> joint_readings(const Model& m) {
  const Generated g = generate(m, {}, "x");
  const Layout& L = g.derivation->layout;
  NumericInputs home;
  std::string why;
  int leg = -1;
  if (!static_state_at(*g.derivation, m.home.p, m.home.R, home, why, leg))
    throw std::runtime_error(m.robot + ": home is out of reach: " + why);
  std::vector<JointReading> out;
  for (const auto& a : L.actuators()) {
    JointReading r;
    r.angle = a.mobility == "joint";
    // a cardan motor's angle is the tool's: t = cos q t_home + sin q (z x t_home)
    bool cardan = false;
    for (const auto& l : m.legs)
      for (const auto& e : l.elements) cardan = cardan || (e.name == a.element && e.cardan);
    r.s_offset = cardan ? L.state_offset("platform.t") : L.state_offset(a.element + (r.angle ? ".x" : ".d"));
    r.rate_offset = cardan ? L.rate_offset("platform.t_dot") : L.rate_offset(a.element + (r.angle ? ".x_dot" : ".d_dot"));
    for (const auto& l : m.legs)
      for (const auto& e : l.elements)
        if (e.name == a.element) {
          for (int c = 0; c < 3; ++c) r.z[c] = to_double(e.joint.axis[c]);
          for (int c = 0; c < 3; ++c)
            r.zero[c] = e.actuator->zero ? to_double((*e.actuator->zero)[c]) : home.s[r.s_offset + c];
        }
    out.push_back(r);
  }
  return out;
}

inline Joints joints_of(const std::vector<JointReading>& readings, const States& st) {
  Joints j;
  for (const auto& r : readings) {
    if (!r.angle) {
      j.q.push_back(st.s[r.s_offset]);
      j.qd.push_back(st.sd[r.rate_offset]);
      j.qdd.push_back(st.sdd[r.rate_offset]);
      continue;
    }
    const V x{st.s[r.s_offset], st.s[r.s_offset + 1], st.s[r.s_offset + 2]};
    const V xd{st.sd[r.rate_offset], st.sd[r.rate_offset + 1], st.sd[r.rate_offset + 2]};
    const V xdd{st.sdd[r.rate_offset], st.sdd[r.rate_offset + 1], st.sdd[r.rate_offset + 2]};
    const V y = cross(r.z, x);  // x = cos q zero + sin q (z x zero): x_dot = q_dot y
    j.q.push_back(std::atan2(dot(x, cross(r.z, r.zero)), dot(x, r.zero)));
    j.qd.push_back(dot(y, xd));
    j.qdd.push_back(dot(y, xdd));
  }
  return j;
}

}  // namespace platform_motion
