/* A C11 user of the five-bar kernel through its C header alone: builds
 * consistent states from joint angles (forward kinematics, with the libm
 * trigonometry a C user would write), and checks the static torques against
 * the gradient of the potential energy by central differences (virtual
 * work: at rest Gamma = dV/dq), the Jacobian against finite differences of
 * the joint angles, and a leg-singular state's status and zeros. Shares no
 * code with the generator. Exit 0 when every check holds. */
#include <math.h>
#include <stdio.h>

#include "five_bar_idm.h"

/* The robot file's geometry and masses (robots/five_bar.yaml), passed explicitly. */
static const double g0 = 9.81, lp = 0.15, la = 0.20, mp = 0.30, ma = 0.20, mE = 0.05;
static const double base_x[2] = {-0.10, 0.10};

/* E from the two proximal angles, elbows out (E above the line A1 A2). */
static void forward(const double q[2], double A[2][2], double E[2]) {
  int i;
  double mx, my, dx, dy, dist, h;
  for (i = 0; i < 2; ++i) {
    A[i][0] = base_x[i] + lp * cos(q[i]);
    A[i][1] = lp * sin(q[i]);
  }
  dx = A[1][0] - A[0][0];
  dy = A[1][1] - A[0][1];
  dist = sqrt(dx * dx + dy * dy);
  mx = 0.5 * (A[0][0] + A[1][0]);
  my = 0.5 * (A[0][1] + A[1][1]);
  h = sqrt(la * la - 0.25 * dist * dist);
  E[0] = mx - h * dy / dist;
  E[1] = my + h * dx / dist;
}

static void state_of(const double q[2], double s[KEDYN_FIVE_BAR_N_STATE]) {
  double A[2][2], E[2];
  int i;
  const int xp[2] = {KEDYN_FIVE_BAR_S_P1_X, KEDYN_FIVE_BAR_S_P2_X};
  const int xa[2] = {KEDYN_FIVE_BAR_S_A1_X, KEDYN_FIVE_BAR_S_A2_X};
  forward(q, A, E);
  for (i = 0; i < KEDYN_FIVE_BAR_N_STATE; ++i) s[i] = 0.0;
  for (i = 0; i < 2; ++i) {
    s[xp[i]] = cos(q[i]);
    s[xp[i] + 1] = sin(q[i]);
    s[xa[i]] = (E[0] - A[i][0]) / la;
    s[xa[i] + 1] = (E[1] - A[i][1]) / la;
  }
}

/* Potential energy: gravity along -y. */
static double potential(const double q[2]) {
  double A[2][2], E[2], y = 0.0;
  int i;
  forward(q, A, E);
  for (i = 0; i < 2; ++i) y += mp * 0.5 * A[i][1] + ma * 0.5 * (A[i][1] + E[1]);
  return g0 * (y + mE * E[1]);
}

/* The proximal angles of the leg tips for a given E (elbows out), for the Jacobian's differences. */
static void inverse(const double E[2], double q[2]) {
  int i;
  for (i = 0; i < 2; ++i) {
    const double dx = E[0] - base_x[i], dy = E[1];
    const double r = sqrt(dx * dx + dy * dy);
    const double c = (lp * lp + r * r - la * la) / (2.0 * lp * r);
    const double sgn = i == 0 ? 1.0 : -1.0; /* leg 1 turns its elbow out to the left, leg 2 to the right */
    q[i] = atan2(dy, dx) + sgn * acos(c);
  }
}

int main(void) {
  double params[KEDYN_FIVE_BAR_N_PARAMS] = {g0, lp, la, mp, ma, mE, 1.0e-4, 0.01, 0.02, 0.001};
  double s[KEDYN_FIVE_BAR_N_STATE], rest[KEDYN_FIVE_BAR_N_RATE] = {0};
  double gamma[KEDYN_FIVE_BAR_N_ACTUATORS], J[KEDYN_FIVE_BAR_N_ACTUATORS * KEDYN_FIVE_BAR_N_DOF];
  double worst_static = 0.0, worst_jacobian = 0.0;
  const double step = 1e-6;
  int k, i, j, failures = 0;
  for (k = 0; k < 5; ++k) {
    double q[2], E[2], A[2][2];
    E[0] = -0.03 + 0.015 * k;
    E[1] = 0.22 + 0.01 * k;
    inverse(E, q);
    forward(q, A, E);
    state_of(q, s);
    if (kedyn_five_bar_idm(s, rest, rest, params, gamma) != KEDYN_OK) ++failures;
    for (i = 0; i < 2; ++i) {
      double qp[2], qm[2], dV;
      qp[0] = qm[0] = q[0];
      qp[1] = qm[1] = q[1];
      qp[i] += step;
      qm[i] -= step;
      dV = (potential(qp) - potential(qm)) / (2.0 * step);
      if (fabs(gamma[i] - dV) > worst_static) worst_static = fabs(gamma[i] - dV);
    }
    if (kedyn_five_bar_jacobian(s, params, J) != KEDYN_OK) ++failures;
    for (j = 0; j < 2; ++j) {
      double Ep[2], Em[2], qp[2], qm[2];
      Ep[0] = Em[0] = E[0];
      Ep[1] = Em[1] = E[1];
      Ep[j] += step;
      Em[j] -= step;
      inverse(Ep, qp);
      inverse(Em, qm);
      for (i = 0; i < 2; ++i) {
        const double fd = (qp[i] - qm[i]) / (2.0 * step);
        const double err = fabs(J[i * KEDYN_FIVE_BAR_N_DOF + j] - fd) / (1.0 + fabs(fd));
        if (err > worst_jacobian) worst_jacobian = err;
      }
    }
  }
  /* Leg 1 stretched out: its distal bar continues its proximal one. */
  s[KEDYN_FIVE_BAR_S_A1_X] = s[KEDYN_FIVE_BAR_S_P1_X];
  s[KEDYN_FIVE_BAR_S_A1_X + 1] = s[KEDYN_FIVE_BAR_S_P1_X + 1];
  gamma[0] = gamma[1] = 1.0;
  if (kedyn_five_bar_idm(s, rest, rest, NULL, gamma) != KEDYN_LEG_SINGULAR || gamma[0] != 0.0 || gamma[1] != 0.0)
    ++failures;
  printf("C consumer: static torques against dV/dq %.3g N m, Jacobian against finite differences %.3g, "
         "%d failed statuses\n", worst_static, worst_jacobian, failures);
  return failures == 0 && worst_static < 1e-7 && worst_jacobian < 1e-7 ? 0 : 1;
}
