// The five-bar fed by encoders (the paper's Table 3, encoder column): the
// joint-space input (q, q_dot, q_ddot) of the two actuated joints is turned
// into the kinematic-element state by forward kinematics (2 sines, 2
// cosines, one square root for the circle intersection, the velocity and
// acceleration closures by Cramer's rule), then the same kernel runs.
#pragma once

#include <cmath>

namespace kedyn_bench {

struct FiveBarGeometry {
  double lp = 0.15, la = 0.20, base = 0.10;
};

// s, sd, sdd in the kernel's layout (p1.x, a1.x, p2.x, a2.x) from encoders.
inline void five_bar_state_from_encoders(const double q[2], const double qd[2], const double qdd[2],
                                         const FiveBarGeometry& g, double* s, double* sd, double* sdd) {
  double xp[2][2], xpd[2][2], xpdd[2][2], B[2][2];
  for (int i = 0; i < 2; ++i) {
    const double c = std::cos(q[i]), sn = std::sin(q[i]);
    xp[i][0] = c, xp[i][1] = sn;
    xpd[i][0] = -sn * qd[i], xpd[i][1] = c * qd[i];
    xpdd[i][0] = -sn * qdd[i] - c * qd[i] * qd[i];
    xpdd[i][1] = c * qdd[i] - sn * qd[i] * qd[i];
    B[i][0] = (i == 0 ? -g.base : g.base) + g.lp * c;
    B[i][1] = g.lp * sn;
  }
  // E: intersection of the circles of radius la about the elbows (working mode: E above).
  const double dx = B[1][0] - B[0][0], dy = B[1][1] - B[0][1];
  const double L2 = dx * dx + dy * dy;
  const double h_over_L = std::sqrt(g.la * g.la / L2 - 0.25);
  const double E[2] = {0.5 * (B[0][0] + B[1][0]) - h_over_L * dy, 0.5 * (B[0][1] + B[1][1]) + h_over_L * dx};
  const double inv_la = 1.0 / g.la;
  double xa[2][2];
  for (int i = 0; i < 2; ++i) xa[i][0] = (E[0] - B[i][0]) * inv_la, xa[i][1] = (E[1] - B[i][1]) * inv_la;
  // Velocity closure: lp xd_p1 + la w1 y_a1 = lp xd_p2 + la w2 y_a2, y = (-x_y, x_x).
  const double r[2] = {g.lp * (xpd[1][0] - xpd[0][0]), g.lp * (xpd[1][1] - xpd[0][1])};
  // [y_a1, -y_a2] (la w1, la w2)^T = r
  const double a11 = -xa[0][1], a21 = xa[0][0], a12 = xa[1][1], a22 = -xa[1][0];
  const double inv_det = 1.0 / (a11 * a22 - a12 * a21);
  const double u1 = (r[0] * a22 - a12 * r[1]) * inv_det, u2 = (a11 * r[1] - a21 * r[0]) * inv_det;
  const double w[2] = {u1 * inv_la, u2 * inv_la};
  // Acceleration closure: lp xdd_p + la (wd y_a - w^2 x_a) equal for both legs.
  const double ra[2] = {g.lp * (xpdd[1][0] - xpdd[0][0]) - g.la * (w[1] * w[1] * xa[1][0] - w[0] * w[0] * xa[0][0]),
                        g.lp * (xpdd[1][1] - xpdd[0][1]) - g.la * (w[1] * w[1] * xa[1][1] - w[0] * w[0] * xa[0][1])};
  const double v1 = (ra[0] * a22 - a12 * ra[1]) * inv_det, v2 = (a11 * ra[1] - a21 * ra[0]) * inv_det;
  const double wd[2] = {v1 * inv_la, v2 * inv_la};
  for (int i = 0; i < 2; ++i) {
    double* x = s + 6 * i;
    double* xd = sd + 6 * i;
    double* xdd = sdd + 6 * i;
    x[0] = xp[i][0], x[1] = xp[i][1], x[2] = 0;
    xd[0] = xpd[i][0], xd[1] = xpd[i][1], xd[2] = 0;
    xdd[0] = xpdd[i][0], xdd[1] = xpdd[i][1], xdd[2] = 0;
    const double ya[2] = {-xa[i][1], xa[i][0]};
    x[3] = xa[i][0], x[4] = xa[i][1], x[5] = 0;
    xd[3] = w[i] * ya[0], xd[4] = w[i] * ya[1], xd[5] = 0;
    xdd[3] = wd[i] * ya[0] - w[i] * w[i] * xa[i][0];
    xdd[4] = wd[i] * ya[1] - w[i] * w[i] * xa[i][1];
    xdd[5] = 0;
  }
}

}  // namespace kedyn_bench
