// Independent physics model of the planar five-bar (robots/five_bar.yaml).
//
// This header is an ORACLE for the generated kernel: it shares no code with
// the generator. It contains
//   * FiveBarParams (the robot file's `parameters:` with their defaults);
//   * inverse kinematics from the end-effector motion E, Ė, Ë to the kernel's
//     state arrays s, ṡ, s̈ and to the joint angles and their rates;
//   * a smooth Lissajous trajectory of E with analytic derivatives;
//   * kinetic / potential energies and dissipated power computed from the
//     bodies' positions and velocities (angles, cos/sin), not from the method;
//   * reference_idm(): the paper's method (docs/method.md,3–6) written by hand
//     with fixed-size Eigen types and no allocation — the baseline a user
//     would write;
//   * virtual_work_idm() / static_gravity_torque(): the classic minimal-
//     coordinate route (Jacobian transpose on (q1, q2), passive rates from the
//     loop closure), used to prove the reference;
//   * small deterministic helpers (uniform numbers from std::mt19937, random
//     consistent states, 8th-order central differences).
//
// Conventions (docs/kernel-api.md): s = [p1.x, a1.x, p2.x, a2.x] (3 each), ṡ and s̈ the
// same layout with ẋ and ẍ; z components are 0. Γ = (τ_p1, τ_p2), torques
// about +z by the right-hand rule. Gravity (0, −g0, 0). Bases P1 = (−0.1, 0),
// P2 = (0.1, 0). Elbow branch: leg 1 elbow outside/left, leg 2 outside/right.
#pragma once

#include "finite_difference.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <Eigen/LU>        // fixed-size 2x2 inverse

#include <array>
#include <cmath>
#include <cstdint>
#include <random>

namespace kedyn_physics {
namespace five_bar {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat2 = Eigen::Matrix2d;

inline constexpr int n_state = 12;
inline constexpr int n_rate = 12;
inline constexpr int n_actuators = 2;
inline constexpr int n_params = 10;

// Base points P1, P2 (literals of the robot file, not parameters).
inline constexpr double base_x[2] = {-0.10, 0.10};
inline constexpr double base_y[2] = {0.0, 0.0};

// ---------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------
struct FiveBarParams {
  double g0 = 9.81;
  double lp = 0.15;
  double la = 0.20;
  double mp = 0.30;
  double ma = 0.20;
  double mE = 0.05;
  double Irot = 1.0e-4;
  double fv = 0.01;
  double fc = 0.02;
  double fp = 0.001;

  // Central inertias about z of the bars (inertia: {perp: m*l^2/12}).
  double Ip() const { return mp * lp * lp / 12.0; }
  double Ia() const { return ma * la * la / 12.0; }

  // The C ABI's params array, file order.
  void to_array(double out[n_params]) const {
    out[0] = g0; out[1] = lp; out[2] = la; out[3] = mp; out[4] = ma;
    out[5] = mE; out[6] = Irot; out[7] = fv; out[8] = fc; out[9] = fp;
  }
  static FiveBarParams from_array(const double in[n_params]) {
    FiveBarParams p;
    p.g0 = in[0]; p.lp = in[1]; p.la = in[2]; p.mp = in[3]; p.ma = in[4];
    p.mE = in[5]; p.Irot = in[6]; p.fv = in[7]; p.fc = in[8]; p.fp = in[9];
    return p;
  }
  FiveBarParams without_friction() const {
    FiveBarParams p = *this;
    p.fv = p.fc = p.fp = 0.0;
    return p;
  }
  FiveBarParams without_rotor() const {
    FiveBarParams p = *this;
    p.Irot = 0.0;
    return p;
  }
};

// Copy into any struct with the same field names (the kernel's Params).
template <class KP>
void assign_params(KP& kp, const FiveBarParams& p) {
  kp.g0 = p.g0; kp.lp = p.lp; kp.la = p.la; kp.mp = p.mp; kp.ma = p.ma;
  kp.mE = p.mE; kp.Irot = p.Irot; kp.fv = p.fv; kp.fc = p.fc; kp.fp = p.fp;
}

inline double sign0(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

// ---------------------------------------------------------------------------
// Inverse kinematics
// ---------------------------------------------------------------------------
// Angles: q_i = angle of p_i (actuated base joint, absolute = relative to
// base), phi_i = absolute angle of a_i. Elbow relative angle = phi_i − q_i.
struct FiveBarState {
  std::array<double, n_state> s{};
  std::array<double, n_rate> sd{};
  std::array<double, n_rate> sdd{};
  double q[2] = {0, 0}, qd[2] = {0, 0}, qdd[2] = {0, 0};
  double phi[2] = {0, 0}, phid[2] = {0, 0}, phidd[2] = {0, 0};
  Vec2 E = Vec2::Zero(), Ed = Vec2::Zero(), Edd = Vec2::Zero();
  // |sin(phi_i − q_i)|: distance from the leg (serial) singularity.
  double leg_cond[2] = {0, 0};
  // |sin(phi_2 − phi_1)|: distance from the parallel singularity.
  double platform_cond = 0;
};

// Elbow side of leg i w.r.t. z × (E − P_i): +1 = left of the base→E line.
inline constexpr double default_branch[2] = {+1.0, -1.0};

// Returns false if E is out of reach. Rates come from the 2×2 velocity
// closure lp ω_p y_p + la ω_a y_a = Ė solved by Cramer's rule (no finite
// differences); accelerations from its derivative.
inline bool inverse_kinematics(const Vec2& E, const Vec2& Ed, const Vec2& Edd,
                               const FiveBarParams& p, FiveBarState& st,
                               const double branch[2] = default_branch) {
  st.E = E; st.Ed = Ed; st.Edd = Edd;
  const double lp = p.lp, la = p.la;
  Vec2 xp[2], xa[2];
  for (int i = 0; i < 2; ++i) {
    const Vec2 P(base_x[i], base_y[i]);
    const Vec2 D = E - P;
    const double r = D.norm();
    if (!(r < lp + la) || !(r > std::abs(la - lp))) return false;
    const double a = (lp * lp - la * la + r * r) / (2.0 * r);
    const double h = std::sqrt(std::max(lp * lp - a * a, 0.0));
    const Vec2 u = D / r;
    const Vec2 n(-u.y(), u.x());
    const Vec2 A = P + a * u + branch[i] * h * n;
    xp[i] = (A - P).normalized();
    xa[i] = (E - A).normalized();

    const Vec2 yp(-xp[i].y(), xp[i].x());
    const Vec2 ya(-xa[i].y(), xa[i].x());
    // [lp yp, la ya] [w_p; w_a] = rhs
    const double det = lp * la * (yp.x() * ya.y() - yp.y() * ya.x());
    auto solve = [&](const Vec2& rhs, double& wp, double& wa) {
      wp = la * (rhs.x() * ya.y() - rhs.y() * ya.x()) / det;
      wa = lp * (yp.x() * rhs.y() - yp.y() * rhs.x()) / det;
    };
    double wp, wa, wpd, wad;
    solve(Ed, wp, wa);
    solve(Edd + lp * wp * wp * xp[i] + la * wa * wa * xa[i], wpd, wad);

    const Vec2 xpd = wp * yp, xad = wa * ya;
    const Vec2 xpdd = wpd * yp - wp * wp * xp[i];
    const Vec2 xadd = wad * ya - wa * wa * xa[i];
    const int op = 6 * i, oa = 6 * i + 3;
    st.s[op] = xp[i].x(); st.s[op + 1] = xp[i].y(); st.s[op + 2] = 0.0;
    st.s[oa] = xa[i].x(); st.s[oa + 1] = xa[i].y(); st.s[oa + 2] = 0.0;
    st.sd[op] = xpd.x(); st.sd[op + 1] = xpd.y(); st.sd[op + 2] = 0.0;
    st.sd[oa] = xad.x(); st.sd[oa + 1] = xad.y(); st.sd[oa + 2] = 0.0;
    st.sdd[op] = xpdd.x(); st.sdd[op + 1] = xpdd.y(); st.sdd[op + 2] = 0.0;
    st.sdd[oa] = xadd.x(); st.sdd[oa + 1] = xadd.y(); st.sdd[oa + 2] = 0.0;

    st.q[i] = std::atan2(xp[i].y(), xp[i].x());
    st.phi[i] = std::atan2(xa[i].y(), xa[i].x());
    st.qd[i] = wp; st.qdd[i] = wpd;
    st.phid[i] = wa; st.phidd[i] = wad;
    st.leg_cond[i] = std::abs(xp[i].x() * xa[i].y() - xp[i].y() * xa[i].x());
  }
  st.platform_cond = std::abs(xa[0].x() * xa[1].y() - xa[0].y() * xa[1].x());
  return true;
}

// Forward position kinematics from the actuated angles (used only to check
// the Jacobians by finite differences). `side` is the sign of
// (A2 − A1) × (E − A1) of the assembly mode.
inline Vec2 forward_kinematics(double q1, double q2, const FiveBarParams& p, double side) {
  const Vec2 A1 = Vec2(base_x[0], base_y[0]) + p.lp * Vec2(std::cos(q1), std::sin(q1));
  const Vec2 A2 = Vec2(base_x[1], base_y[1]) + p.lp * Vec2(std::cos(q2), std::sin(q2));
  const Vec2 D = A2 - A1;
  const double r = D.norm();
  const Vec2 u = D / r;
  const double h = std::sqrt(std::max(p.la * p.la - 0.25 * r * r, 0.0));
  return A1 + 0.5 * r * u + side * h * Vec2(-u.y(), u.x());
}

inline double assembly_side(const FiveBarState& st, const FiveBarParams& p) {
  const Vec2 A1 = Vec2(base_x[0], base_y[0]) + p.lp * Vec2(std::cos(st.q[0]), std::sin(st.q[0]));
  const Vec2 A2 = Vec2(base_x[1], base_y[1]) + p.lp * Vec2(std::cos(st.q[1]), std::sin(st.q[1]));
  const Vec2 D = A2 - A1, F = st.E - A1;
  return sign0(D.x() * F.y() - D.y() * F.x());
}

// ---------------------------------------------------------------------------
// Trajectory
// ---------------------------------------------------------------------------
struct Lissajous {
  double cx = 0.0, cy = 0.25;
  double ax = 0.03, ay = 0.03;
  double wx = 3.0, wy = 2.0;  // rad/s
  double phx = 0.3, phy = 1.1;

  void eval(double t, Vec2& E, Vec2& Ed, Vec2& Edd) const {
    const double sx = std::sin(wx * t + phx), cxs = std::cos(wx * t + phx);
    const double sy = std::sin(wy * t + phy), cys = std::cos(wy * t + phy);
    E = Vec2(cx + ax * sx, cy + ay * sy);
    Ed = Vec2(ax * wx * cxs, ay * wy * cys);
    Edd = Vec2(-ax * wx * wx * sx, -ay * wy * wy * sy);
  }
  bool state(double t, const FiveBarParams& p, FiveBarState& st) const {
    Vec2 E, Ed, Edd;
    eval(t, E, Ed, Edd);
    return inverse_kinematics(E, Ed, Edd, p, st);
  }
  Lissajous scaled_speed(double k) const {
    Lissajous l = *this;
    l.wx *= k; l.wy *= k;
    return l;
  }
};

// ---------------------------------------------------------------------------
// Energies and dissipation, from body positions and velocities (angles)
// ---------------------------------------------------------------------------
struct BodyMotion {
  Vec2 S_p[2], S_a[2], v_p[2], v_a[2];
};

inline BodyMotion body_motion(const FiveBarState& st, const FiveBarParams& p) {
  BodyMotion b;
  for (int i = 0; i < 2; ++i) {
    const Vec2 P(base_x[i], base_y[i]);
    const Vec2 up(std::cos(st.q[i]), std::sin(st.q[i]));
    const Vec2 tp(-up.y(), up.x());
    const Vec2 ua(std::cos(st.phi[i]), std::sin(st.phi[i]));
    const Vec2 ta(-ua.y(), ua.x());
    b.S_p[i] = P + 0.5 * p.lp * up;
    b.S_a[i] = P + p.lp * up + 0.5 * p.la * ua;
    b.v_p[i] = 0.5 * p.lp * st.qd[i] * tp;
    b.v_a[i] = p.lp * st.qd[i] * tp + 0.5 * p.la * st.phid[i] * ta;
  }
  return b;
}

inline double kinetic_energy(const FiveBarState& st, const FiveBarParams& p) {
  const BodyMotion b = body_motion(st, p);
  double T = 0.5 * p.mE * st.Ed.squaredNorm();
  for (int i = 0; i < 2; ++i) {
    T += 0.5 * p.mp * b.v_p[i].squaredNorm() + 0.5 * p.Ip() * st.qd[i] * st.qd[i];
    T += 0.5 * p.ma * b.v_a[i].squaredNorm() + 0.5 * p.Ia() * st.phid[i] * st.phid[i];
    T += 0.5 * p.Irot * st.qd[i] * st.qd[i];
  }
  return T;
}

inline double potential_energy(const FiveBarState& st, const FiveBarParams& p) {
  const BodyMotion b = body_motion(st, p);
  double V = p.mE * p.g0 * st.E.y();
  for (int i = 0; i < 2; ++i) V += p.g0 * (p.mp * b.S_p[i].y() + p.ma * b.S_a[i].y());
  return V;
}

// Power dissipated by friction (>= 0).
inline double dissipated_power(const FiveBarState& st, const FiveBarParams& p) {
  double P = 0.0;
  for (int i = 0; i < 2; ++i) {
    P += p.fv * st.qd[i] * st.qd[i] + p.fc * std::abs(st.qd[i]);
    const double we = st.phid[i] - st.qd[i];
    P += p.fp * we * we;
  }
  const double wE = st.phid[1] - st.phid[0];
  return P + p.fp * wE * wE;
}

inline double input_power(const double gamma[2], const FiveBarState& st) {
  return gamma[0] * st.qd[0] + gamma[1] * st.qd[1];
}

// ---------------------------------------------------------------------------
// Reference implementation of the paper's method (docs/method.md,3,4,5,6)
// ---------------------------------------------------------------------------
// Status as in docs/kernel-api.md: 0 ok, 1 leg singular, 2 platform singular (gamma = 0).
inline constexpr double reference_threshold = 1e-9;

// wrench: the force the environment applies at E (world frame: f_x, f_y, f_z;
// plane: f_z is not read), or nullptr for none.
inline int reference_idm(const double* s, const double* sd, const double* sdd,
                         const FiveBarParams& p, double* gamma, const double* wrench = nullptr) noexcept {
  const Vec3 z(0.0, 0.0, 1.0);
  const Vec3 g(0.0, -p.g0, 0.0);
  const double lp = p.lp, la = p.la;
  const double Ip = p.mp * lp * lp / 12.0, Ia = p.ma * la * la / 12.0;

  // Element kinematics (eq. 11-15, 27-33); plane: the z components are not read.
  Vec3 xp[2], xpd[2], xpdd[2], xa[2], xad[2], xadd[2];
  Vec3 wp[2], wpd[2], wa[2], wad[2];
  for (int i = 0; i < 2; ++i) {
    const int op = 6 * i, oa = 6 * i + 3;
    xp[i] = Vec3(s[op], s[op + 1], 0.0);
    xpd[i] = Vec3(sd[op], sd[op + 1], 0.0);
    xpdd[i] = Vec3(sdd[op], sdd[op + 1], 0.0);
    xa[i] = Vec3(s[oa], s[oa + 1], 0.0);
    xad[i] = Vec3(sd[oa], sd[oa + 1], 0.0);
    xadd[i] = Vec3(sdd[oa], sdd[oa + 1], 0.0);
    wp[i] = xp[i].cross(xpd[i]);
    wpd[i] = xp[i].cross(xpdd[i]);
    wa[i] = xa[i].cross(xad[i]);
    wad[i] = xa[i].cross(xadd[i]);
  }

  // Friction at the end-effector joint (a2 relative to a1): −fp qE z on a2,
  // its opposite on a1.
  const double qE = z.dot(wa[1] - wa[0]);
  const Vec3 tau_tip[2] = {p.fp * qE * z, -p.fp * qE * z};

  Vec3 b = p.mE * (g - (lp * xpdd[0] + la * xadd[0]));  // platform: mE (g − Ë), Ë from leg 1
  if (wrench != nullptr) b += Vec3(wrench[0], wrench[1], 0.0);  // the environment's force on E
  Vec3 Acol[2];
  for (int i = 0; i < 2; ++i) {
    // Forces (Table 2): gravity + Newton-Euler inertia, axisymmetric bars.
    const Vec3 Sp_dd = 0.5 * lp * xpdd[i];
    const Vec3 Sa_dd = lp * xpdd[i] + 0.5 * la * xadd[i];
    const Vec3 f_p = p.mp * (g - Sp_dd);
    const Vec3 f_a = p.ma * (g - Sa_dd);
    const Vec3 Iw_p = Ip * (wp[i] - xp[i] * xp[i].dot(wp[i]));
    const Vec3 Iw_a = Ia * (wa[i] - xa[i] * xa[i].dot(wa[i]));
    const Vec3 tau_p = -(Ip * (wpd[i] - xp[i] * xp[i].dot(wpd[i])) + wp[i].cross(Iw_p));
    const Vec3 tau_a = -(Ia * (wad[i] - xa[i] * xa[i].dot(wad[i])) + wa[i].cross(Iw_a));

    // Actuator (without the unknown Γ): rotor inertia and friction on the base
    // joint's rate; elbow friction on the relative rate, equal and opposite.
    const double qd = z.dot(wp[i]), qdd = z.dot(wpd[i]);
    const double qe = z.dot(wa[i] - wp[i]);
    const Vec3 tp = tau_p + (-p.Irot * qdd - p.fv * qd - p.fc * sign0(qd) + p.fp * qe) * z;
    const Vec3 ta = tau_a - p.fp * qe * z + tau_tip[i];

    // Dynamic coordinates (52-53): F_ẋ = Σ (∂Ṡ/∂ẋ)ᵀ f + τ × x.
    const Vec3 F_xp = 0.5 * lp * f_p + tp.cross(xp[i]) + lp * f_a;
    const Vec3 F_xa = 0.5 * la * f_a + ta.cross(xa[i]);

    // Motion constraint by projection on x_a (39-43): u = q̇, g = lp y_p,
    // κ = x_a · g; generalised force on the tip (docs/method.md).
    const Vec3 yp = z.cross(xp[i]);
    const Vec3 gdir = lp * yp;
    const double kappa = xa[i].dot(gdir);
    if (!(std::abs(kappa) >= reference_threshold * gdir.norm())) {
      gamma[0] = gamma[1] = 0.0;
      return 1;
    }
    const double Fu_tilde = yp.dot(F_xp);  // F_u = Γ (y_p·y_p) + Fu_tilde
    b += xa[i] * ((Fu_tilde - gdir.dot(F_xa) / la) / kappa) + F_xa / la;
    Acol[i] = xa[i] * (yp.squaredNorm() / kappa);
  }

  // Solve (58-59) on the in-plane rows: A Γ + b = 0.
  const double n0 = std::hypot(Acol[0].x(), Acol[0].y());
  const double n1 = std::hypot(Acol[1].x(), Acol[1].y());
  const double det = Acol[0].x() * Acol[1].y() - Acol[1].x() * Acol[0].y();
  if (!(std::abs(det) >= reference_threshold * n0 * n1)) {
    gamma[0] = gamma[1] = 0.0;
    return 2;
  }
  gamma[0] = -(Acol[1].y() * b.x() - Acol[1].x() * b.y()) / det;
  gamma[1] = -(Acol[0].x() * b.y() - Acol[0].y() * b.x()) / det;
  return 0;
}

// ---------------------------------------------------------------------------
// Minimal-coordinate route: Jacobians on (q1, q2) and virtual work
// ---------------------------------------------------------------------------
// dphi(i, k) = ∂phi_i/∂q_k from the loop closure
//   lp y_p1 q̇1 + la y_a1 φ̇1 = lp y_p2 q̇2 + la y_a2 φ̇2 (= Ė),
// J_E (2×2) maps q̇ to Ė.
struct FiveBarJacobians {
  Mat2 dphi;
  Mat2 JE;
  Mat2 JSp[2], JSa[2];
};

inline FiveBarJacobians five_bar_jacobians(const FiveBarState& st, const FiveBarParams& p) {
  FiveBarJacobians J;
  Vec2 yp[2], ya[2];
  for (int i = 0; i < 2; ++i) {
    yp[i] = Vec2(-std::sin(st.q[i]), std::cos(st.q[i]));
    ya[i] = Vec2(-std::sin(st.phi[i]), std::cos(st.phi[i]));
  }
  Mat2 M;  // [la ya1, −la ya2] [φ̇1; φ̇2] = lp yp2 q̇2 − lp yp1 q̇1
  M.col(0) = p.la * ya[0];
  M.col(1) = -p.la * ya[1];
  Mat2 R;
  R.col(0) = -p.lp * yp[0];
  R.col(1) = p.lp * yp[1];
  J.dphi = M.inverse() * R;
  for (int i = 0; i < 2; ++i) {
    J.JSp[i].setZero();
    J.JSp[i].col(i) = 0.5 * p.lp * yp[i];
    J.JSa[i] = 0.5 * p.la * ya[i] * J.dphi.row(i);
    J.JSa[i].col(i) += p.lp * yp[i];
  }
  J.JE = p.la * ya[0] * J.dphi.row(0);
  J.JE.col(0) += p.lp * yp[0];
  return J;
}

// Γ = −Σ m_j J_Sjᵀ g (bars and mE), at rest.
inline Vec2 static_gravity_torque(const FiveBarState& st, const FiveBarParams& p) {
  const FiveBarJacobians J = five_bar_jacobians(st, p);
  const Vec2 g(0.0, -p.g0);
  Vec2 G = -p.mE * J.JE.transpose() * g;
  for (int i = 0; i < 2; ++i)
    G -= p.mp * J.JSp[i].transpose() * g + p.ma * J.JSa[i].transpose() * g;
  return G;
}

// Full inverse dynamics by virtual work on (q1, q2) with body accelerations
// from the angles: Γ_k = Σ_bodies [m (S̈ − g)·∂Ṡ/∂q̇_k + I ω̇ ∂ω/∂q̇_k]
//                      + Irot q̈_k + fv q̇_k + fc sign q̇_k + Σ_joints fp q̇_rel ∂q̇_rel/∂q̇_k.
inline Vec2 virtual_work_idm(const FiveBarState& st, const FiveBarParams& p) {
  const FiveBarJacobians J = five_bar_jacobians(st, p);
  const Vec2 g(0.0, -p.g0);
  Vec2 G = p.mE * J.JE.transpose() * (st.Edd - g);
  const Mat2 I2 = Mat2::Identity();
  for (int i = 0; i < 2; ++i) {
    const Vec2 up(std::cos(st.q[i]), std::sin(st.q[i])), tp(-up.y(), up.x());
    const Vec2 ua(std::cos(st.phi[i]), std::sin(st.phi[i])), ta(-ua.y(), ua.x());
    const Vec2 accP = st.qdd[i] * tp - st.qd[i] * st.qd[i] * up;      // of the unit vector
    const Vec2 accA = st.phidd[i] * ta - st.phid[i] * st.phid[i] * ua;
    const Vec2 Sp_dd = 0.5 * p.lp * accP;
    const Vec2 Sa_dd = p.lp * accP + 0.5 * p.la * accA;
    G += p.mp * J.JSp[i].transpose() * (Sp_dd - g);
    G += p.ma * J.JSa[i].transpose() * (Sa_dd - g);
    G(i) += p.Ip() * st.qdd[i];
    G += p.Ia() * st.phidd[i] * J.dphi.row(i).transpose();
    G(i) += p.Irot * st.qdd[i] + p.fv * st.qd[i] + p.fc * sign0(st.qd[i]);
    // elbow: relative rate φ̇_i − q̇_i
    G += p.fp * (st.phid[i] - st.qd[i]) * (J.dphi.row(i).transpose() - I2.col(i));
  }
  // end-effector joint: φ̇2 − φ̇1
  G += p.fp * (st.phid[1] - st.phid[0]) * (J.dphi.row(1) - J.dphi.row(0)).transpose();
  return G;
}

// ---------------------------------------------------------------------------
// Deterministic helpers
// ---------------------------------------------------------------------------
// Uniform in [lo, hi) from the raw mt19937 output (portable, unlike
// std::uniform_real_distribution whose algorithm is implementation-defined).
inline double uniform(std::mt19937& rng, double lo, double hi) {
  const std::uint64_t a = rng(), b = rng();
  const double u = static_cast<double>(((a << 32) | b) >> 11) * 0x1.0p-53;  // 53 random bits
  return lo + (hi - lo) * u;
}

// Parameters scaled each by a factor in [1 − r, 1 + r].
inline FiveBarParams perturbed_params(std::mt19937& rng, double r = 0.3,
                                      const FiveBarParams& base = FiveBarParams{}) {
  double a[n_params];
  base.to_array(a);
  for (double& v : a) v *= uniform(rng, 1.0 - r, 1.0 + r);
  return FiveBarParams::from_array(a);
}

// A random consistent state: E in a box around home, well away from both
// singularities (|sin| > min_cond), random Ė (|components| <= vmax) and Ë.
inline bool random_state(std::mt19937& rng, const FiveBarParams& p, FiveBarState& st,
                         double vmax = 1.0, double amax = 10.0, double min_cond = 0.15) {
  for (int attempt = 0; attempt < 100000; ++attempt) {
    const Vec2 E(uniform(rng, -0.08, 0.08), uniform(rng, 0.17, 0.33));
    const Vec2 Ed(uniform(rng, -vmax, vmax), uniform(rng, -vmax, vmax));
    const Vec2 Edd(uniform(rng, -amax, amax), uniform(rng, -amax, amax));
    if (!inverse_kinematics(E, Ed, Edd, p, st)) continue;
    if (st.leg_cond[0] < min_cond || st.leg_cond[1] < min_cond || st.platform_cond < min_cond)
      continue;
    return true;
  }
  return false;
}

// 8th-order central differences (finite_difference.hpp)
using kedyn_physics::central_diff8;
using kedyn_physics::diff8;

}  // namespace five_bar
}  // namespace kedyn_physics
