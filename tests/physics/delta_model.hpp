// Independent physics model of the Clavel Delta (robots/delta.yaml).
//
// This header is an ORACLE for the generated kernel: it shares no code with
// the generator. It contains
//   * DeltaParams (the robot file's `parameters:` with their defaults, file
//     order) and the file's literals (base points, attach offsets, axes);
//   * inverse kinematics of each leg from the platform motion p, v, a: the arm
//     angle in closed form (a cos q + b sin q = K), rates and accelerations
//     analytic from the velocity closure, written into the kernel's arrays;
//   * a smooth 3-D Lissajous trajectory of the platform around home;
//   * kinetic / potential energies and dissipated power from the bodies'
//     positions and velocities (angles, cos/sin, rod end points), not from
//     the method;
//   * reference_idm(): the paper's method (docs/method.md,3–6) written by hand
//     with fixed-size Eigen types and no allocation;
//   * virtual_work_idm() / static_gravity_torque(): Kane's equations in the
//     actuated angles q (Jacobian v = J q̇, J = K⁻¹ with the actuator-rate
//     map q̇ = K v), used to prove the reference;
//   * small deterministic helpers (uniform numbers, random consistent
//     states, 8th-order central differences).
//
// Conventions (docs/kernel-api.md): s = [p1.x, a1.x, p2.x, a2.x, p3.x, a3.x, platform.p]
// (3 each), ṡ and s̈ the same layout with ẋ, ẍ and v, a. Γ = (τ_p1, τ_p2,
// τ_p3), torques about the (normalised) joint axes z_i by the right-hand rule.
// Gravity (0, 0, −g0). Translating platform: tips B_i = p + b_i, b_i world
// offsets. Arm angle: x_p = cos q u_i + sin q w_i with u_i = z_i × e_z
// (radially outwards) and w_i = z_i × u_i (= −e_z), so ẋ_p = q̇ (z_i × x_p)
// and q > 0 lowers the arm. Branch: the elbow outside (q near 0 at home).
#pragma once

#include "finite_difference.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <Eigen/LU>        // fixed-size 3x3 inverse / determinant

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>

namespace kedyn_physics {
namespace delta {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

inline constexpr int n_state = 21;
inline constexpr int n_rate = 21;
inline constexpr int n_actuators = 3;
inline constexpr int n_params = 10;
inline constexpr int n_legs = 3;

// Literals of the robot file (not parameters).
inline constexpr double base_pt[3][3] = {
    {0.20, 0.0, 0.0}, {-0.10, 0.173205080756888, 0.0}, {-0.10, -0.173205080756888, 0.0}};
inline constexpr double attach_pt[3][3] = {
    {0.05, 0.0, 0.0}, {-0.025, 0.0433012701892219, 0.0}, {-0.025, -0.0433012701892219, 0.0}};
inline constexpr double axis_raw[3][3] = {
    {0.0, 1.0, 0.0}, {-0.866025403784439, -0.5, 0.0}, {0.866025403784439, -0.5, 0.0}};
inline constexpr double com_p_frac = 0.4;  // proximal part: com 0.4*lp from the base joint
inline constexpr double com_a_frac = 0.5;  // distal rod: com la/2
inline constexpr double home_p[3] = {0.0, 0.0, -0.45};

inline Vec3 base_point(int i) { return Vec3(base_pt[i][0], base_pt[i][1], base_pt[i][2]); }
inline Vec3 attach(int i) { return Vec3(attach_pt[i][0], attach_pt[i][1], attach_pt[i][2]); }
// Joint axis as written, normalised (docs/robot-file.md).
inline Vec3 axis(int i) { return Vec3(axis_raw[i][0], axis_raw[i][1], axis_raw[i][2]).normalized(); }
inline Vec3 radial(int i) { return axis(i).cross(Vec3::UnitZ()).normalized(); }
inline Vec3 down_dir(int i) { return axis(i).cross(radial(i)); }

// ---------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------
struct DeltaParams {
  double g0 = 9.81;
  double lp = 0.25;
  double la = 0.60;
  double mp = 0.35;
  double ma = 0.12;
  double mP = 0.30;
  double Irot = 3.0e-4;
  double fv = 0.02;
  double fc = 0.05;
  double fs = 0.001;

  // Central perpendicular inertias of the bars (inertia: {perp: m*l^2/12}).
  double Ip() const { return mp * lp * lp / 12.0; }
  double Ia() const { return ma * la * la / 12.0; }

  void to_array(double out[n_params]) const {
    out[0] = g0; out[1] = lp; out[2] = la; out[3] = mp; out[4] = ma;
    out[5] = mP; out[6] = Irot; out[7] = fv; out[8] = fc; out[9] = fs;
  }
  static DeltaParams from_array(const double in[n_params]) {
    DeltaParams p;
    p.g0 = in[0]; p.lp = in[1]; p.la = in[2]; p.mp = in[3]; p.ma = in[4];
    p.mP = in[5]; p.Irot = in[6]; p.fv = in[7]; p.fc = in[8]; p.fs = in[9];
    return p;
  }
  DeltaParams without_friction() const {
    DeltaParams p = *this;
    p.fv = p.fc = p.fs = 0.0;
    return p;
  }
  DeltaParams without_rotor() const {
    DeltaParams p = *this;
    p.Irot = 0.0;
    return p;
  }
};

template <class KP>
void assign_params(KP& kp, const DeltaParams& p) {
  kp.g0 = p.g0; kp.lp = p.lp; kp.la = p.la; kp.mp = p.mp; kp.ma = p.ma;
  kp.mP = p.mP; kp.Irot = p.Irot; kp.fv = p.fv; kp.fc = p.fc; kp.fs = p.fs;
}

inline double sign0(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

// ---------------------------------------------------------------------------
// Inverse kinematics
// ---------------------------------------------------------------------------
struct DeltaState {
  std::array<double, n_state> s{};
  std::array<double, n_rate> sd{};
  std::array<double, n_rate> sdd{};
  double q[3] = {0, 0, 0}, qd[3] = {0, 0, 0}, qdd[3] = {0, 0, 0};
  Vec3 p = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();
  // |x_a · y_p| = |κ| / |g|: distance from the leg (serial) singularity.
  double leg_cond[3] = {0, 0, 0};
  // |det(x_a1, x_a2, x_a3)| (the unit-column A): distance from the parallel singularity.
  double platform_cond = 0;
};

// Returns false if some tip is out of reach. q from a cos q + b sin q = K;
// q̇, q̈ from the closure v = lp q̇ y_p + la ẋ_a projected on x_a.
inline bool inverse_kinematics(const Vec3& p, const Vec3& v, const Vec3& a, const DeltaParams& prm,
                               DeltaState& st) {
  st.p = p; st.v = v; st.a = a;
  const double lp = prm.lp, la = prm.la;
  Vec3 xa_all[3];
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 z = axis(i), u = radial(i), w = down_dir(i);
    const Vec3 P = base_point(i);
    const Vec3 B = p + attach(i);
    const Vec3 D = B - P;
    const double ca = D.dot(u), cb = D.dot(w);
    const double K = (D.squaredNorm() + lp * lp - la * la) / (2.0 * lp);
    const double r = std::hypot(ca, cb);
    if (!(std::abs(K) < r)) return false;
    const double q = std::atan2(cb, ca) - std::acos(K / r);  // elbow outside
    const Vec3 xp = std::cos(q) * u + std::sin(q) * w;
    const Vec3 yp = z.cross(xp);
    const Vec3 A = P + lp * xp;
    const Vec3 xa = (B - A).normalized();
    const double kap = xa.dot(yp);  // κ / lp
    const double qd = xa.dot(v) / (lp * kap);
    const Vec3 xpd = qd * yp;
    const Vec3 xad = (v - lp * xpd) / la;
    const double qdd = (xa.dot(a) + lp * qd * qd * xa.dot(xp) + la * xad.squaredNorm()) / (lp * kap);
    const Vec3 xpdd = qdd * yp - qd * qd * xp;
    const Vec3 xadd = (a - lp * xpdd) / la;
    const int op = 6 * i, oa = 6 * i + 3;
    for (int c = 0; c < 3; ++c) {
      st.s[op + c] = xp(c);   st.s[oa + c] = xa(c);
      st.sd[op + c] = xpd(c); st.sd[oa + c] = xad(c);
      st.sdd[op + c] = xpdd(c); st.sdd[oa + c] = xadd(c);
    }
    st.q[i] = q; st.qd[i] = qd; st.qdd[i] = qdd;
    st.leg_cond[i] = std::abs(kap);
    xa_all[i] = xa;
  }
  for (int c = 0; c < 3; ++c) {
    st.s[18 + c] = p(c); st.sd[18 + c] = v(c); st.sdd[18 + c] = a(c);
  }
  st.platform_cond = std::abs(xa_all[0].dot(xa_all[1].cross(xa_all[2])));
  return true;
}

// ---------------------------------------------------------------------------
// Trajectory
// ---------------------------------------------------------------------------
struct Lissajous3 {
  double c[3] = {home_p[0], home_p[1], home_p[2]};
  double amp[3] = {0.08, 0.07, 0.05};
  double w[3] = {3.0, 2.0, 4.0};  // rad/s (period 2π/min w)
  double ph[3] = {0.3, 1.1, 0.7};

  void eval(double t, Vec3& p, Vec3& v, Vec3& a) const {
    for (int k = 0; k < 3; ++k) {
      const double sn = std::sin(w[k] * t + ph[k]), cs = std::cos(w[k] * t + ph[k]);
      p(k) = c[k] + amp[k] * sn;
      v(k) = amp[k] * w[k] * cs;
      a(k) = -amp[k] * w[k] * w[k] * sn;
    }
  }
  double period() const { return 2.0 * 3.14159265358979323846 / std::min({w[0], w[1], w[2]}); }
  bool state(double t, const DeltaParams& prm, DeltaState& st) const {
    Vec3 p, v, a;
    eval(t, p, v, a);
    return inverse_kinematics(p, v, a, prm, st);
  }
  Lissajous3 scaled_speed(double k) const {
    Lissajous3 l = *this;
    for (double& x : l.w) x *= k;
    return l;
  }
};

// ---------------------------------------------------------------------------
// Energies and dissipation, from body positions and velocities
// ---------------------------------------------------------------------------
// Arm from the angle (cos/sin), the rod from its two end points A, B.
struct BodyMotion {
  Vec3 S_p[3], S_a[3], v_p[3], v_a[3];
  Vec3 w_p[3], w_a[3];  // angular velocities (world)
};

inline BodyMotion body_motion(const DeltaState& st, const DeltaParams& prm) {
  BodyMotion b;
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 z = axis(i), u = radial(i), w = down_dir(i);
    const double cq = std::cos(st.q[i]), sq = std::sin(st.q[i]);
    const Vec3 P = base_point(i);
    const Vec3 A = P + prm.lp * (cq * u + sq * w);
    const Vec3 Ad = prm.lp * st.qd[i] * (-sq * u + cq * w);
    const Vec3 B = st.p + attach(i);
    b.S_p[i] = P + com_p_frac * (A - P);
    b.v_p[i] = com_p_frac * Ad;
    b.w_p[i] = st.qd[i] * z;
    b.S_a[i] = A + com_a_frac * (B - A);
    b.v_a[i] = Ad + com_a_frac * (st.v - Ad);
    // Rod without spin: ω = r × ṙ / |r|², r = B − A.
    const Vec3 r = B - A, rd = st.v - Ad;
    b.w_a[i] = r.cross(rd) / r.squaredNorm();
  }
  return b;
}

struct Energies {
  double T = 0.0, V = 0.0;
};

// Kinetic and potential energy of all bodies (one pass over the bodies).
inline Energies energies(const DeltaState& st, const DeltaParams& prm) {
  const BodyMotion b = body_motion(st, prm);
  Energies e;
  e.T = 0.5 * prm.mP * st.v.squaredNorm();
  e.V = prm.mP * prm.g0 * st.p.z();
  for (int i = 0; i < n_legs; ++i) {
    e.T += 0.5 * prm.mp * b.v_p[i].squaredNorm() + 0.5 * prm.Ip() * b.w_p[i].squaredNorm();
    e.T += 0.5 * prm.Irot * st.qd[i] * st.qd[i];
    e.T += 0.5 * prm.ma * b.v_a[i].squaredNorm() + 0.5 * prm.Ia() * b.w_a[i].squaredNorm();
    e.V += prm.g0 * (prm.mp * b.S_p[i].z() + prm.ma * b.S_a[i].z());
  }
  return e;
}

inline double kinetic_energy(const DeltaState& st, const DeltaParams& prm) { return energies(st, prm).T; }
inline double potential_energy(const DeltaState& st, const DeltaParams& prm) { return energies(st, prm).V; }

// Power dissipated by friction (>= 0): actuators (fv, fc on q̇), the elbow
// spherical joints (fs on ω_a − ω_p) and the tips (fs on ω_platform − ω_a = −ω_a).
inline double dissipated_power(const DeltaState& st, const DeltaParams& prm) {
  const BodyMotion b = body_motion(st, prm);
  double P = 0.0;
  for (int i = 0; i < n_legs; ++i) {
    P += prm.fv * st.qd[i] * st.qd[i] + prm.fc * std::abs(st.qd[i]);
    P += prm.fs * (b.w_a[i] - b.w_p[i]).squaredNorm();
    P += prm.fs * b.w_a[i].squaredNorm();
  }
  return P;
}

inline double input_power(const double gamma[3], const DeltaState& st) {
  return gamma[0] * st.qd[0] + gamma[1] * st.qd[1] + gamma[2] * st.qd[2];
}

// ---------------------------------------------------------------------------
// Reference implementation of the paper's method (docs/method.md,3,4,5,6)
// ---------------------------------------------------------------------------
inline constexpr double reference_threshold = 1e-9;

inline Vec3 load3(const double* a, int o) { return Vec3(a[o], a[o + 1], a[o + 2]); }

// Central inertia of an axisymmetric part in the world: I_perp (I₃ − x xᵀ).
inline Vec3 perp_inertia_times(double Iperp, const Vec3& x, const Vec3& w) {
  return Iperp * (w - x * x.dot(w));
}

// wrench: what the environment applies to the platform (world frame: f_x,
// f_y, f_z, then the moment about p), or nullptr for none. The platform
// translates: the moment is carried by the structure and not read.
inline int reference_idm(const double* s, const double* sd, const double* sdd, const DeltaParams& prm,
                         double* gamma, const double* wrench = nullptr) noexcept {
  const Vec3 g(0.0, 0.0, -prm.g0);
  const double lp = prm.lp, la = prm.la;
  const double Ip = prm.Ip(), Ia = prm.Ia();
  const Vec3 acc = load3(sdd, 18);

  Vec3 b = prm.mP * (g - acc);  // translating platform: m (g − a); its torques are carried by the structure
  if (wrench != nullptr) b += load3(wrench, 0);  // the environment's force
  Mat3 A;
  for (int i = 0; i < n_legs; ++i) {
    const int op = 6 * i, oa = 6 * i + 3;
    const Vec3 z = axis(i);
    const Vec3 xp = load3(s, op), xpd = load3(sd, op), xpdd = load3(sdd, op);
    const Vec3 xa = load3(s, oa), xad = load3(sd, oa), xadd = load3(sdd, oa);
    // Element kinematics (11-15).
    const Vec3 wp = xp.cross(xpd), wpd = xp.cross(xpdd);
    const Vec3 wa = xa.cross(xad), wad = xa.cross(xadd);
    // Part accelerations (27-33): A_a = P + lp x_p.
    const Vec3 Sp_dd = com_p_frac * lp * xpdd;
    const Vec3 Sa_dd = lp * xpdd + com_a_frac * la * xadd;
    // Forces (Table 2): gravity + Newton–Euler inertia.
    const Vec3 f_p = prm.mp * (g - Sp_dd);
    const Vec3 f_a = prm.ma * (g - Sa_dd);
    const Vec3 tau_p = -(perp_inertia_times(Ip, xp, wpd) + wp.cross(perp_inertia_times(Ip, xp, wp)));
    const Vec3 tau_a = -(perp_inertia_times(Ia, xa, wad) + wa.cross(perp_inertia_times(Ia, xa, wa)));
    // Actuator (Γ apart): rotor inertia and friction on q̇ = z·ω_p (base fixed).
    const double qd = z.dot(wp), qdd = z.dot(wpd);
    const Vec3 tau_act = (-prm.Irot * qdd - prm.fv * qd - prm.fc * sign0(qd)) * z;
    // Elbow (spherical, p → a): −fs (ω_a − ω_p) on a, opposite on p.
    const Vec3 tau_elbow = -prm.fs * (wa - wp);
    // Tip (spherical, a → platform): ω_rel = 0 − ω_a, −fs ω_rel on the platform, +fs ω_rel on a.
    const Vec3 tau_tip_on_a = prm.fs * (Vec3::Zero() - wa);
    const Vec3 tp = tau_p + tau_act - tau_elbow;
    const Vec3 ta = tau_a + tau_elbow + tau_tip_on_a;
    // Dynamic coordinates (52-53).
    const Vec3 F_xp = com_p_frac * lp * f_p + lp * f_a + tp.cross(xp);
    const Vec3 F_xa = com_a_frac * la * f_a + ta.cross(xa);
    // Motion constraint (39-43): u = q̇, g = lp (z × x_p), κ = x_a·g.
    const Vec3 yp = z.cross(xp);
    const Vec3 gd = lp * yp;
    const double kappa = xa.dot(gd);
    if (!(std::abs(kappa) >= reference_threshold * gd.norm())) {
      for (int k = 0; k < n_actuators; ++k) gamma[k] = 0.0;
      return 1;
    }
    // F_u = y_p·F_xp + Γ (z × x_p)·y_p (the actuator torque Γ z on p gives (Γ z) × x_p).
    const double Fu_tilde = yp.dot(F_xp);
    b += xa * ((Fu_tilde - gd.dot(F_xa) / la) / kappa) + F_xa / la;
    A.col(i) = xa * (yp.squaredNorm() / kappa);
  }
  // Solve (58-59): A Γ + b = 0, 3×3.
  const double det = A.determinant();
  if (!(std::abs(det) >= reference_threshold * A.col(0).norm() * A.col(1).norm() * A.col(2).norm())) {
    for (int k = 0; k < n_actuators; ++k) gamma[k] = 0.0;
    return 2;
  }
  const Vec3 G = -(A.inverse() * b);
  for (int k = 0; k < n_actuators; ++k) gamma[k] = G(k);
  return 0;
}

// ---------------------------------------------------------------------------
// Minimal coordinates q: Kane's equations / virtual work
// ---------------------------------------------------------------------------
// The leg constraint |B_i − A_i(q_i)|² = la² gives q̇_i = K_i · v with
// K_i = x_a / (lp x_a·y_p); v = J q̇, J = K⁻¹. Body velocities in terms of
// (q̇_i, v): arm Ṡ_p = 0.4 lp q̇_i y_p, ω_p = q̇_i z; rod Ṡ_a = (Ȧ + v)/2,
// ω_a = x_a × (v − Ȧ)/la, Ȧ = lp q̇_i y_p.
struct DeltaJacobians {
  Mat3 K;           // q̇ = K v
  Mat3 J;           // v = J q̇
  Mat3 JSp[3], JSa[3], Jwp[3], Jwa[3];  // ∂(·)/∂q̇, 3×3 each
};

inline DeltaJacobians delta_jacobians(const DeltaState& st, const DeltaParams& prm) {
  DeltaJacobians Jb;
  Vec3 xa[3], yp[3];
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 z = axis(i), u = radial(i), w = down_dir(i);
    const double cq = std::cos(st.q[i]), sq = std::sin(st.q[i]);
    const Vec3 xp = cq * u + sq * w;
    yp[i] = -sq * u + cq * w;
    (void)z;
    const Vec3 A = base_point(i) + prm.lp * xp;
    xa[i] = (st.p + attach(i) - A) / prm.la;
    Jb.K.row(i) = xa[i].transpose() / (prm.lp * xa[i].dot(yp[i]));
  }
  Jb.J = Jb.K.inverse();
  for (int i = 0; i < n_legs; ++i) {
    Mat3 dAd = Mat3::Zero();  // ∂Ȧ/∂q̇
    dAd.col(i) = prm.lp * yp[i];
    Jb.JSp[i] = com_p_frac * dAd;
    Jb.JSa[i] = dAd + com_a_frac * (Jb.J - dAd);
    Jb.Jwp[i] = Mat3::Zero();
    Jb.Jwp[i].col(i) = axis(i);
    Mat3 xx;
    xx << 0.0, -xa[i].z(), xa[i].y(), xa[i].z(), 0.0, -xa[i].x(), -xa[i].y(), xa[i].x(), 0.0;
    Jb.Jwa[i] = xx * (Jb.J - dAd) / prm.la;
  }
  return Jb;
}

// Γ = −Σ m J_Sᵀ g (arms, rods, platform), at rest.
inline Vec3 static_gravity_torque(const DeltaState& st, const DeltaParams& prm) {
  const DeltaJacobians Jb = delta_jacobians(st, prm);
  const Vec3 g(0.0, 0.0, -prm.g0);
  Vec3 G = -prm.mP * Jb.J.transpose() * g;
  for (int i = 0; i < n_legs; ++i)
    G -= prm.mp * Jb.JSp[i].transpose() * g + prm.ma * Jb.JSa[i].transpose() * g;
  return G;
}

// Full inverse dynamics by Kane's equations on q, body accelerations from the
// angles and the platform acceleration:
//   Γ_k = Σ_bodies [m (S̈ − g)·∂Ṡ/∂q̇_k + (I ω̇ + ω × I ω)·∂ω/∂q̇_k]
//       + Irot q̈_k + fv q̇_k + fc sign q̇_k + Σ_spherical fs ω_rel·∂ω_rel/∂q̇_k.
inline Vec3 virtual_work_idm(const DeltaState& st, const DeltaParams& prm) {
  const DeltaJacobians Jb = delta_jacobians(st, prm);
  const Vec3 g(0.0, 0.0, -prm.g0);
  Vec3 G = prm.mP * Jb.J.transpose() * (st.a - g);
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 z = axis(i), u = radial(i), w = down_dir(i);
    const double cq = std::cos(st.q[i]), sq = std::sin(st.q[i]);
    const double qd = st.qd[i], qdd = st.qdd[i];
    const Vec3 xp = cq * u + sq * w, yp = -sq * u + cq * w;
    const Vec3 A = base_point(i) + prm.lp * xp;
    const Vec3 xa = (st.p + attach(i) - A) / prm.la;
    const Vec3 Ad = prm.lp * qd * yp;
    const Vec3 Add = prm.lp * (qdd * yp - qd * qd * xp);
    const Vec3 xad = (st.v - Ad) / prm.la;
    const Vec3 xadd = (st.a - Add) / prm.la;
    // Arm.
    const Vec3 Sp_dd = com_p_frac * Add;
    const Vec3 wp = qd * z, wpd = qdd * z;
    G += prm.mp * Jb.JSp[i].transpose() * (Sp_dd - g);
    G += Jb.Jwp[i].transpose() * (perp_inertia_times(prm.Ip(), xp, wpd) + wp.cross(perp_inertia_times(prm.Ip(), xp, wp)));
    // Rod.
    const Vec3 Sa_dd = Add + com_a_frac * (st.a - Add);
    const Vec3 wa = xa.cross(xad), wad = xa.cross(xadd);
    G += prm.ma * Jb.JSa[i].transpose() * (Sa_dd - g);
    G += Jb.Jwa[i].transpose() * (perp_inertia_times(prm.Ia(), xa, wad) + wa.cross(perp_inertia_times(prm.Ia(), xa, wa)));
    // Actuator.
    G(i) += prm.Irot * qdd + prm.fv * qd + prm.fc * sign0(qd);
    // Elbow and tip (platform does not rotate).
    G += prm.fs * (Jb.Jwa[i] - Jb.Jwp[i]).transpose() * (wa - wp);
    G += prm.fs * Jb.Jwa[i].transpose() * wa;
  }
  return G;
}

// ---------------------------------------------------------------------------
// Deterministic helpers
// ---------------------------------------------------------------------------
inline double uniform(std::mt19937& rng, double lo, double hi) {
  const std::uint64_t a = rng(), b = rng();
  const double u = static_cast<double>(((a << 32) | b) >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

inline DeltaParams perturbed_params(std::mt19937& rng, double r = 0.3, const DeltaParams& base = DeltaParams{}) {
  double a[n_params];
  base.to_array(a);
  for (double& v : a) v *= uniform(rng, 1.0 - r, 1.0 + r);
  return DeltaParams::from_array(a);
}

// A random consistent state: p in a box around home, away from both
// singularities, random v (|components| <= vmax) and a (<= amax).
inline bool random_state(std::mt19937& rng, const DeltaParams& prm, DeltaState& st, double vmax = 1.0,
                         double amax = 10.0, double min_cond = 0.15) {
  for (int attempt = 0; attempt < 100000; ++attempt) {
    const Vec3 p(uniform(rng, -0.15, 0.15), uniform(rng, -0.15, 0.15), uniform(rng, -0.60, -0.35));
    const Vec3 v(uniform(rng, -vmax, vmax), uniform(rng, -vmax, vmax), uniform(rng, -vmax, vmax));
    const Vec3 a(uniform(rng, -amax, amax), uniform(rng, -amax, amax), uniform(rng, -amax, amax));
    if (!inverse_kinematics(p, v, a, prm, st)) continue;
    if (st.leg_cond[0] < min_cond || st.leg_cond[1] < min_cond || st.leg_cond[2] < min_cond ||
        st.platform_cond < min_cond)
      continue;
    return true;
  }
  return false;
}

// 8th-order central differences (finite_difference.hpp)
using kedyn_physics::central_diff8;
using kedyn_physics::diff8;

}  // namespace delta
}  // namespace kedyn_physics
