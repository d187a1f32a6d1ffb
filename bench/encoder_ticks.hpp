// The generated encoder path's inputs: a closed platform motion near home
// sampled at a 1 kHz control tick, each tick's consistent state (the kernel's
// from_pose) and the joint readings an encoder would give on it
// (docs/kernel-api.md: a revolute actuator's angle of its element's x about
// the joint axis z from x at home, q_dot = y . x_dot, q_ddot = y . x_ddot with
// y = z x x; a slider's or strut's d and its derivatives). Plain doubles, no
// generator library: the zero directions come from from_pose at the robot
// file's home pose, the axes are the robot files' (written in bench_kernels.cpp
// next to each robot). Built once, before any timing; atan2 is only used here.
#pragma once

#include <cmath>
#include <vector>

namespace kedyn_bench {

// How to read one actuator's joint coordinate off a state.
struct JointReading {
  bool angle;           // revolute (mobility joint): angle of x about z; else d
  int s_offset, rate_offset;  // of the element's x (or d) in s and in sd, sdd
  double z[3];          // joint axis (angle only), unit
};

// The platform motion, a loop closed after n_ticks ticks of tick_s: every
// translation about home and the turn are harmonics of one period, so tick
// n_ticks is tick 0 again and the guess of tick 0 is the state of tick
// n_ticks - 1. Up to 15 mm and 0.08 rad, peak speed about 0.8 m/s (0.8 mm
// per tick), peak acceleration about 40 m/s^2: a brisk pick-and-place move.
// The phases keep every rate of the motion away from zero at the ticks (a
// zero falls at least 0.07 tick from one): where a rate is exactly zero,
// Coulomb friction's sign() makes gamma jump between two states 1e-14 apart,
// and the check of the path against from_pose's state would compare the two
// sides of that jump.
constexpr int n_ticks = 256;  // a power of two: the cycle index is i & (n_ticks - 1)
constexpr double tick_s = 1e-3;

// Kinds of platform pose (from_pose's inputs), after n_pose: 3 a point or a
// translating platform (p), 12 a spatial one (p, R row-major; twist v, omega),
// 6 a nacelle (p, x about the nacelle axis; twist v, x_dot).
struct MotionSpec {
  int n_pose;
  double home[12];   // from_pose's pose at home:
  bool planar;       // motion in the xy plane, turn about z
  double axis[3];    // turn axis of a planar or a nacelle platform
};

struct Motion {
  std::vector<double> pose, twist, accel;
};

inline Motion motion_at(const MotionSpec& m, double t) {
  constexpr double two_pi = 6.28318530717958647692;
  const double w = two_pi / (n_ticks * tick_s);
  const double amp[3] = {0.015, 0.012, 0.010}, harm[3] = {1, 2, 1}, ph[3] = {0.1, 0.4, 1.2};
  Motion q;
  const int n_pose = m.n_pose;
  q.pose.assign(m.home, m.home + n_pose);
  q.twist.assign(n_pose == 3 ? 3 : 6, 0.0);
  q.accel = q.twist;
  for (int k = 0; k < 3; ++k) {
    if (m.planar && k == 2) continue;
    const double wk = harm[k] * w, a = wk * t + ph[k];
    q.pose[k] += amp[k] * std::sin(a);
    q.twist[k] = amp[k] * wk * std::cos(a);
    q.accel[k] = -amp[k] * wk * wk * std::sin(a);
  }
  if (n_pose == 3) return q;
  // the turn th(t) about the unit e
  const double a = w * t + 0.7;
  const double th = 0.08 * std::sin(a), thd = 0.08 * w * std::cos(a), thdd = -0.08 * w * w * std::sin(a);
  double e[3] = {0.3, -0.5, 0.8};
  if (m.planar || n_pose == 6)
    for (int k = 0; k < 3; ++k) e[k] = m.axis[k];
  const double ne = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  for (double& c : e) c /= ne;
  const double c = std::cos(th), s = std::sin(th);
  const double K[3][3] = {{0, -e[2], e[1]}, {e[2], 0, -e[0]}, {-e[1], e[0], 0}};
  double Q[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Q[i][j] = (i == j ? c : 0) + (1 - c) * e[i] * e[j] + s * K[i][j];
  if (n_pose == 12) {  // R = Q R_home; omega = thd e, alpha = thdd e
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double r = 0;
        for (int l = 0; l < 3; ++l) r += Q[i][l] * m.home[3 + 3 * l + j];
        q.pose[3 + 3 * i + j] = r;
      }
    for (int k = 0; k < 3; ++k) q.twist[3 + k] = thd * e[k], q.accel[3 + k] = thdd * e[k];
  } else {  // nacelle: x = Q x_home, x_dot = thd e x x, x_ddot = thdd e x x - thd^2 x
    double x[3];
    for (int i = 0; i < 3; ++i) x[i] = Q[i][0] * m.home[3] + Q[i][1] * m.home[4] + Q[i][2] * m.home[5];
    const double ex[3] = {e[1] * x[2] - e[2] * x[1], e[2] * x[0] - e[0] * x[2], e[0] * x[1] - e[1] * x[0]};
    for (int k = 0; k < 3; ++k) {
      q.pose[3 + k] = x[k];
      q.twist[3 + k] = thd * ex[k];
      q.accel[3 + k] = thdd * ex[k] - thd * thd * x[k];
    }
  }
  return q;
}

// The joint readings (q, q_dot, q_ddot) of the state (s, sd, sdd); zero_s is
// the state at home, whose elements' x are the angles' zero directions.
inline void read_joints(const JointReading* readings, int n, const double* zero_s, const double* s,
                        const double* sd, const double* sdd, double* q, double* qd, double* qdd) {
  for (int j = 0; j < n; ++j) {
    const JointReading& r = readings[j];
    const int o = r.s_offset, v = r.rate_offset;
    if (!r.angle) {
      q[j] = s[o], qd[j] = sd[v], qdd[j] = sdd[v];
    } else {
      const double* x = s + o;
      const double* x0 = zero_s + o;
      const double* z = r.z;
      auto cross_z = [&](const double* a, double* out) {
        out[0] = z[1] * a[2] - z[2] * a[1], out[1] = z[2] * a[0] - z[0] * a[2], out[2] = z[0] * a[1] - z[1] * a[0];
      };
      auto dot = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
      double y[3], y0[3];
      cross_z(x, y);    // x = cos q x0 + sin q (z x x0): x_dot = q_dot (z x x)
      cross_z(x0, y0);
      q[j] = std::atan2(dot(x, y0), dot(x, x0));
      qd[j] = dot(y, sd + v);
      qdd[j] = dot(y, sdd + v);
    }
  }
}

}  // namespace kedyn_bench
