// Independent physics model of the Gough–Stewart 6-UPS platform
// (robots/gough_stewart.yaml).
//
// This header is an ORACLE for the generated kernel: it shares no code with
// the generator. It contains
//   * GoughStewartParams (the robot file's `parameters:` with their
//     defaults, file order) and the file's literals (base and attach points);
//   * a platform pose with analytic rates: p, v, a of the centre of mass and
//     R(t) = Rz(ψ) Ry(θ) Rx(φ) with the world-frame ω and α;
//   * inverse kinematics of each strut from the pose (directions and lengths
//     are direct: L = p + R b − P, d = |L|, x = L/d; rates and accelerations
//     from differentiating L = d x), written into the kernel's arrays;
//   * a smooth trajectory around home that translates and rotates (roll,
//     pitch and yaw oscillations);
//   * kinetic / potential energies and dissipated power from the bodies
//     (cylinder from the base point, rod back from the tip B, rotor ½ m ḋ²,
//     platform ½ m v² + ½ ωᵀ R I Rᵀ ω), computed from the pose, not from
//     the state arrays;
//   * reference_idm(): the paper's method (docs/method.md) written by hand
//     with fixed-size Eigen types and no allocation (6×6 PartialPivLU);
//   * kane_idm() / static_force(): Kane's equations in the platform twist
//     t = (v, ω) with the strut-rate map ḋ = K t (virtual work: Γ = K⁻ᵀ Q),
//     used to prove the reference;
//   * small deterministic helpers.
//
// Conventions (docs/kernel-api.md): s = [s1.x, s1.d, …, s6.x, s6.d, platform.p,
// platform.R (row-major, world-from-platform)], ṡ = [ẋ, ḋ per strut, v,
// ω (world)], s̈ likewise. Γ = strut forces, positive when extending d.
// Gravity (0, 0, −g0). p is the platform's centre of mass; tips B = p + R b.
#pragma once

#include "finite_difference.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>

namespace kedyn_physics {
namespace gough_stewart {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat36 = Eigen::Matrix<double, 3, 6>;

inline constexpr int n_state = 36;
inline constexpr int n_rate = 30;
inline constexpr int n_actuators = 6;
inline constexpr int n_params = 19;
inline constexpr int n_legs = 6;
inline constexpr int off_p = 24, off_R = 27;   // state offsets of the platform
inline constexpr int off_v = 24, off_w = 27;   // rate offsets of the platform

// Literals of the robot file (not parameters).
inline constexpr double base_pt[6][3] = {
    {0.489073800367, -0.103955845409, 0.0},  {0.489073800367, 0.103955845409, 0.0},
    {-0.154508497187, 0.475528258148, 0.0},  {-0.334565303179, 0.371572412739, 0.0},
    {-0.334565303179, -0.371572412739, 0.0}, {-0.154508497187, -0.475528258148, 0.0}};
inline constexpr double attach_pt[6][3] = {
    {0.200739181908, -0.222943447643, 0.0}, {0.200739181908, 0.222943447643, 0.0},
    {0.0927050983125, 0.285316954889, 0.0}, {-0.29344428022, 0.0623735072453, 0.0},
    {-0.29344428022, -0.0623735072453, 0.0}, {0.0927050983125, -0.285316954889, 0.0}};
inline constexpr double home_p[3] = {0.0, 0.0, 0.7};

inline Vec3 base_point(int i) { return Vec3(base_pt[i][0], base_pt[i][1], base_pt[i][2]); }
inline Vec3 attach(int i) { return Vec3(attach_pt[i][0], attach_pt[i][1], attach_pt[i][2]); }

inline Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// ---------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------
struct GoughStewartParams {
  double g0 = 9.81;
  double mcyl = 1.6;
  double ccyl = 0.20;
  double Icyl = 0.025;
  double mrod = 0.9;
  double crod = 0.22;
  double Irod = 0.015;
  double mP = 12.0;
  double Ixx = 0.45;
  double Iyy = 0.52;
  double Izz = 0.80;
  double Ixy = 0.02;
  double Ixz = -0.015;
  double Iyz = 0.01;
  double mrot = 0.3;
  double fv = 15.0;
  double fc = 4.0;
  double fu = 0.01;
  double ft = 0.01;

  // Platform inertia about its centre of mass, platform frame.
  Mat3 I_body() const {
    Mat3 I;
    I << Ixx, Ixy, Ixz, Ixy, Iyy, Iyz, Ixz, Iyz, Izz;
    return I;
  }

  void to_array(double o[n_params]) const {
    o[0] = g0; o[1] = mcyl; o[2] = ccyl; o[3] = Icyl; o[4] = mrod; o[5] = crod; o[6] = Irod;
    o[7] = mP; o[8] = Ixx; o[9] = Iyy; o[10] = Izz; o[11] = Ixy; o[12] = Ixz; o[13] = Iyz;
    o[14] = mrot; o[15] = fv; o[16] = fc; o[17] = fu; o[18] = ft;
  }
  static GoughStewartParams from_array(const double in[n_params]) {
    GoughStewartParams p;
    p.g0 = in[0]; p.mcyl = in[1]; p.ccyl = in[2]; p.Icyl = in[3]; p.mrod = in[4]; p.crod = in[5];
    p.Irod = in[6]; p.mP = in[7]; p.Ixx = in[8]; p.Iyy = in[9]; p.Izz = in[10]; p.Ixy = in[11];
    p.Ixz = in[12]; p.Iyz = in[13]; p.mrot = in[14]; p.fv = in[15]; p.fc = in[16]; p.fu = in[17];
    p.ft = in[18];
    return p;
  }
  GoughStewartParams without_friction() const {
    GoughStewartParams p = *this;
    p.fv = p.fc = p.fu = p.ft = 0.0;
    return p;
  }
  GoughStewartParams without_rotor() const {
    GoughStewartParams p = *this;
    p.mrot = 0.0;
    return p;
  }
};

template <class KP>
void assign_params(KP& kp, const GoughStewartParams& p) {
  kp.g0 = p.g0; kp.mcyl = p.mcyl; kp.ccyl = p.ccyl; kp.Icyl = p.Icyl; kp.mrod = p.mrod;
  kp.crod = p.crod; kp.Irod = p.Irod; kp.mP = p.mP; kp.Ixx = p.Ixx; kp.Iyy = p.Iyy;
  kp.Izz = p.Izz; kp.Ixy = p.Ixy; kp.Ixz = p.Ixz; kp.Iyz = p.Iyz; kp.mrot = p.mrot;
  kp.fv = p.fv; kp.fc = p.fc; kp.fu = p.fu; kp.ft = p.ft;
}

inline double sign0(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

// ---------------------------------------------------------------------------
// Platform pose with analytic rates
// ---------------------------------------------------------------------------
struct PoseMotion {
  Vec3 p = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  Vec3 w = Vec3::Zero(), al = Vec3::Zero();  // ω, α (world frame)
};

// R = Rz(ψ) Ry(θ) Rx(φ) from the angles and their first two derivatives:
//   ω = ψ̇ e_z + θ̇ Rz e_y + φ̇ Rz Ry e_x,
//   α = ψ̈ e_z + θ̈ Rz e_y + φ̈ Rz Ry e_x + θ̇ ψ̇ e_z × Rz e_y
//       + φ̇ (ψ̇ e_z + θ̇ Rz e_y) × Rz Ry e_x.
inline void euler_zyx(const double ang[3], const double angd[3], const double angdd[3], PoseMotion& m) {
  const double phi = ang[0], th = ang[1], psi = ang[2];
  const Mat3 Rx = Eigen::AngleAxisd(phi, Vec3::UnitX()).toRotationMatrix();
  const Mat3 Ry = Eigen::AngleAxisd(th, Vec3::UnitY()).toRotationMatrix();
  const Mat3 Rz = Eigen::AngleAxisd(psi, Vec3::UnitZ()).toRotationMatrix();
  m.R = Rz * Ry * Rx;
  const Vec3 ez = Vec3::UnitZ();
  const Vec3 ey1 = Rz * Vec3::UnitY();
  const Vec3 ex2 = Rz * Ry * Vec3::UnitX();
  m.w = angd[2] * ez + angd[1] * ey1 + angd[0] * ex2;
  const Vec3 w_zy = angd[2] * ez + angd[1] * ey1;
  m.al = angdd[2] * ez + angdd[1] * ey1 + angdd[0] * ex2 + angd[1] * angd[2] * ez.cross(ey1) +
         angd[0] * w_zy.cross(ex2);
}

// ---------------------------------------------------------------------------
// Inverse kinematics
// ---------------------------------------------------------------------------
struct GoughStewartState {
  std::array<double, n_state> s{};
  std::array<double, n_rate> sd{};
  std::array<double, n_rate> sdd{};
  PoseMotion pose;
  double d[6] = {0, 0, 0, 0, 0, 0}, dd[6] = {0, 0, 0, 0, 0, 0}, ddd[6] = {0, 0, 0, 0, 0, 0};
  // |det A| with unit-norm columns (x_i, r_i × x_i): distance from the parallel singularity.
  double platform_cond = 0;
};

inline Vec3 load3(const double* a, int o) { return Vec3(a[o], a[o + 1], a[o + 2]); }
inline Mat3 load_R(const double* s) {
  Mat3 R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = s[off_R + 3 * i + j];
  return R;
}

// with_cond = false skips platform_cond (a 6×6 LU), for difference stencils.
inline bool inverse_kinematics(const PoseMotion& m, GoughStewartState& st, bool with_cond = true) {
  st.pose = m;
  Mat6 A;
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 r = m.R * attach(i);
    const Vec3 L = m.p + r - base_point(i);
    const double d = L.norm();
    if (!(d > 1e-3)) return false;
    const Vec3 x = L / d;
    const Vec3 Bd = m.v + m.w.cross(r);
    const Vec3 Bdd = m.a + m.al.cross(r) + m.w.cross(m.w.cross(r));
    const double dd = x.dot(Bd);
    const Vec3 xd = (Bd - dd * x) / d;
    const double ddd = x.dot(Bdd) + d * xd.squaredNorm();
    const Vec3 xdd = (Bdd - ddd * x - 2.0 * dd * xd) / d;
    const int o = 4 * i;
    for (int c = 0; c < 3; ++c) {
      st.s[o + c] = x(c);
      st.sd[o + c] = xd(c);
      st.sdd[o + c] = xdd(c);
    }
    st.s[o + 3] = d; st.sd[o + 3] = dd; st.sdd[o + 3] = ddd;
    st.d[i] = d; st.dd[i] = dd; st.ddd[i] = ddd;
    if (with_cond) {
      A.col(i).head<3>() = x;
      A.col(i).tail<3>() = r.cross(x);
      A.col(i).normalize();
    }
  }
  for (int c = 0; c < 3; ++c) {
    st.s[off_p + c] = m.p(c);
    st.sd[off_v + c] = m.v(c);
    st.sdd[off_v + c] = m.a(c);
    st.sd[off_w + c] = m.w(c);
    st.sdd[off_w + c] = m.al(c);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) st.s[off_R + 3 * i + j] = m.R(i, j);
  st.platform_cond = with_cond ? std::abs(A.partialPivLu().determinant()) : 0.0;
  return true;
}

// ---------------------------------------------------------------------------
// Trajectory: translation and roll/pitch/yaw oscillations around home
// ---------------------------------------------------------------------------
struct PoseTrajectory {
  double c[3] = {home_p[0], home_p[1], home_p[2]};
  double amp[3] = {0.05, 0.04, 0.04};
  double w[3] = {3.0, 2.0, 4.0};
  double ph[3] = {0.3, 1.1, 0.7};
  double aamp[3] = {0.08, 0.06, 0.10};  // roll, pitch, yaw [rad]
  double aw[3] = {2.0, 3.0, 1.0};
  double aph[3] = {0.5, 0.2, 1.3};

  void eval(double t, PoseMotion& m) const {
    double ang[3], angd[3], angdd[3];
    for (int k = 0; k < 3; ++k) {
      const double sn = std::sin(w[k] * t + ph[k]), cs = std::cos(w[k] * t + ph[k]);
      m.p(k) = c[k] + amp[k] * sn;
      m.v(k) = amp[k] * w[k] * cs;
      m.a(k) = -amp[k] * w[k] * w[k] * sn;
      const double sa = std::sin(aw[k] * t + aph[k]), ca = std::cos(aw[k] * t + aph[k]);
      ang[k] = aamp[k] * sa;
      angd[k] = aamp[k] * aw[k] * ca;
      angdd[k] = -aamp[k] * aw[k] * aw[k] * sa;
    }
    euler_zyx(ang, angd, angdd, m);
  }
  double period() const {
    return 2.0 * 3.14159265358979323846 / std::min({w[0], w[1], w[2], aw[0], aw[1], aw[2]});
  }
  bool state(double t, GoughStewartState& st, bool with_cond = true) const {
    PoseMotion m;
    eval(t, m);
    return inverse_kinematics(m, st, with_cond);
  }
  PoseTrajectory scaled_speed(double k) const {
    PoseTrajectory l = *this;
    for (double& x : l.w) x *= k;
    for (double& x : l.aw) x *= k;
    return l;
  }
};

// ---------------------------------------------------------------------------
// Energies and dissipation, from the bodies (computed from the pose)
// ---------------------------------------------------------------------------
struct BodyMotion {
  Vec3 S_c[6], S_r[6], v_c[6], v_r[6], w_s[6];
  double d_dot[6];
};

inline BodyMotion body_motion(const GoughStewartState& st, const GoughStewartParams& prm) {
  BodyMotion b;
  const PoseMotion& m = st.pose;
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 P = base_point(i);
    const Vec3 r = m.R * attach(i);
    const Vec3 B = m.p + r;
    const Vec3 Bd = m.v + m.w.cross(r);
    const Vec3 L = B - P;
    const double d2 = L.squaredNorm(), d = std::sqrt(d2);
    const Vec3 x = L / d;
    // ẋ = (I − x xᵀ) Ḃ / d; the strut does not spin: ω = L × L̇ / |L|².
    const Vec3 xd = (Bd - x * x.dot(Bd)) / d;
    b.S_c[i] = P + prm.ccyl * x;   // cylinder, c from the base point A = P
    b.v_c[i] = prm.ccyl * xd;
    b.S_r[i] = B - prm.crod * x;   // rod, c back from B
    b.v_r[i] = Bd - prm.crod * xd;
    b.w_s[i] = L.cross(Bd) / d2;
    b.d_dot[i] = x.dot(Bd);
  }
  return b;
}

struct Energies {
  double T = 0.0, V = 0.0;
};

// Kinetic and potential energy of all bodies (one pass over the bodies).
inline Energies energies(const GoughStewartState& st, const GoughStewartParams& prm) {
  const BodyMotion b = body_motion(st, prm);
  const PoseMotion& m = st.pose;
  const Vec3 Rtw = m.R.transpose() * m.w;  // ω in the platform frame: ½ ωᵀ R I Rᵀ ω
  Energies e;
  e.T = 0.5 * prm.mP * m.v.squaredNorm() + 0.5 * Rtw.dot(prm.I_body() * Rtw);
  e.V = prm.mP * prm.g0 * m.p.z();
  for (int i = 0; i < n_legs; ++i) {
    e.T += 0.5 * prm.mcyl * b.v_c[i].squaredNorm() + 0.5 * prm.Icyl * b.w_s[i].squaredNorm();
    e.T += 0.5 * prm.mrod * b.v_r[i].squaredNorm() + 0.5 * prm.Irod * b.w_s[i].squaredNorm();
    e.T += 0.5 * prm.mrot * b.d_dot[i] * b.d_dot[i];
    e.V += prm.g0 * (prm.mcyl * b.S_c[i].z() + prm.mrod * b.S_r[i].z());
  }
  return e;
}

inline double kinetic_energy(const GoughStewartState& st, const GoughStewartParams& prm) { return energies(st, prm).T; }
inline double potential_energy(const GoughStewartState& st, const GoughStewartParams& prm) { return energies(st, prm).V; }

// Power dissipated by friction (>= 0): actuators (fv, fc on ḋ), base
// universal joints (fu on ω_strut) and tips (ft on ω_platform − ω_strut).
inline double dissipated_power(const GoughStewartState& st, const GoughStewartParams& prm) {
  const BodyMotion b = body_motion(st, prm);
  double P = 0.0;
  for (int i = 0; i < n_legs; ++i) {
    const double u = b.d_dot[i];
    P += prm.fv * u * u + prm.fc * std::abs(u);
    P += prm.fu * b.w_s[i].squaredNorm();
    P += prm.ft * (st.pose.w - b.w_s[i]).squaredNorm();
  }
  return P;
}

inline double input_power(const double gamma[6], const GoughStewartState& st) {
  double P = 0.0;
  for (int i = 0; i < n_legs; ++i) P += gamma[i] * st.dd[i];
  return P;
}

// ---------------------------------------------------------------------------
// Reference implementation of the paper's method (docs/method.md)
// ---------------------------------------------------------------------------
inline constexpr double reference_threshold = 1e-9;

inline Vec3 perp_inertia_times(double Iperp, const Vec3& x, const Vec3& w) {
  return Iperp * (w - x * x.dot(w));
}

// wrench: what the environment applies to the platform (world frame: the
// force f at p, then the moment m about p), or nullptr for none.
inline int reference_idm(const double* s, const double* sd, const double* sdd, const GoughStewartParams& prm,
                         double* gamma, const double* wrench = nullptr) noexcept {
  const Vec3 g(0.0, 0.0, -prm.g0);
  const Mat3 R = load_R(s);
  const Vec3 wP = load3(sd, off_w), aP = load3(sdd, off_v), alP = load3(sdd, off_w);
  const Mat3 IwP = R * prm.I_body() * R.transpose();

  // Platform (docs/method.md: p is its centre of mass): m (g − a), −(I α + ω × I ω) + tip torques.
  Vec6 b;
  b.head<3>() = prm.mP * (g - aP);
  b.tail<3>().setZero();  // the platform torque is added after the tip friction of every leg
  Vec3 tauP = -(IwP * alP + wP.cross(IwP * wP));
  if (wrench != nullptr) {  // the environment's wrench
    b.head<3>() += load3(wrench, 0);
    tauP += load3(wrench, 3);
  }
  Mat6 A;
  for (int i = 0; i < n_legs; ++i) {
    const int o = 4 * i;
    const Vec3 x = load3(s, o), xd = load3(sd, o), xdd = load3(sdd, o);
    const double d = s[o + 3], dd = sd[o + 3], ddd = sdd[o + 3];
    const Vec3 r = R * attach(i);
    // Element kinematics (11-15): ω = x × ẋ, ω̇ = x × ẍ (no spin).
    const Vec3 w = x.cross(xd), wd = x.cross(xdd);
    // Part accelerations (27-33), A = P fixed: cylinder c from A, rod c back from B.
    const Vec3 Sc_dd = prm.ccyl * xdd;
    const Vec3 Sr_dd = ddd * x + 2.0 * dd * xd + (d - prm.crod) * xdd;
    // Forces (Table 2).
    const Vec3 f_c = prm.mcyl * (g - Sc_dd);
    const Vec3 f_r = prm.mrod * (g - Sr_dd);
    const Vec3 tau_c = -(perp_inertia_times(prm.Icyl, x, wd) + w.cross(perp_inertia_times(prm.Icyl, x, w)));
    const Vec3 tau_r = -(perp_inertia_times(prm.Irod, x, wd) + w.cross(perp_inertia_times(prm.Irod, x, w)));
    // Universal joint at the base: −fu ω on the strut. Tip: ω_rel = ω_P − ω,
    // −ft ω_rel on the platform, +ft ω_rel on the strut.
    const Vec3 w_rel = wP - w;
    const Vec3 tau_s = tau_c + tau_r - prm.fu * w + prm.ft * w_rel;
    tauP -= prm.ft * w_rel;
    // Dynamic coordinates (52-53).
    const Vec3 F_x = prm.ccyl * f_c + (d - prm.crod) * f_r + tau_s.cross(x);
    const double F_d_tilde = x.dot(f_r) - prm.mrot * ddd - prm.fv * dd - prm.fc * sign0(dd);  // + Γ
    // Motion constraint (u = ḋ, g = x, κ = 1) and generalised force on the tip (docs/method.md).
    const Vec3 w_tip = x * (F_d_tilde - x.dot(F_x) / d) + F_x / d;
    b.head<3>() += w_tip;
    b.tail<3>() += r.cross(w_tip);
    A.col(i).head<3>() = x;
    A.col(i).tail<3>() = r.cross(x);
  }
  b.tail<3>() += tauP;
  // Solve (58-59): A Γ + b = 0, fixed-size LU with partial pivoting.
  const Eigen::PartialPivLU<Mat6> lu(A);
  double scale = 1.0;
  for (int i = 0; i < n_legs; ++i) scale *= A.col(i).norm();
  if (!(std::abs(lu.determinant()) >= reference_threshold * scale)) {
    for (int k = 0; k < n_actuators; ++k) gamma[k] = 0.0;
    return 2;
  }
  const Vec6 G = -lu.solve(b);
  for (int k = 0; k < n_actuators; ++k) gamma[k] = G(k);
  return 0;
}

// ---------------------------------------------------------------------------
// Kane's equations in the platform twist t = (v, ω) (virtual work)
// ---------------------------------------------------------------------------
// Strut i: Ḃ = C t, C = [I₃, −[r]×]; ḋ = xᵀ C t (row i of K);
// ẋ = (I₃ − x xᵀ) C t / d; cylinder Ṡ_c = c ẋ; rod Ṡ_r = Ḃ − c ẋ;
// ω_s = [x]× C t / d. Platform: v = [I₃ 0] t, ω = [0 I₃] t.
// Kᵀ Γ = Q, Q = Σ_bodies Jᵀ (inertia − gravity) + friction and rotor terms.
struct TwistJacobians {
  Mat6 K;  // ḋ = K t
  Mat36 JSc[6], JSr[6], Jws[6];
  Vec3 r[6], x[6];
  double d[6];
};

inline TwistJacobians twist_jacobians(const PoseMotion& m, const GoughStewartParams& prm) {
  TwistJacobians J;
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 r = m.R * attach(i);
    const Vec3 L = m.p + r - base_point(i);
    const double d = L.norm();
    const Vec3 x = L / d;
    Mat36 C;
    C.leftCols<3>() = Mat3::Identity();
    C.rightCols<3>() = -skew(r);
    const Mat36 Jxd = (Mat3::Identity() - x * x.transpose()) * C / d;
    J.K.row(i) = x.transpose() * C;
    J.JSc[i] = prm.ccyl * Jxd;
    J.JSr[i] = C - prm.crod * Jxd;
    J.Jws[i] = skew(x) * C / d;
    J.r[i] = r; J.x[i] = x; J.d[i] = d;
  }
  return J;
}

// Γ at rest: Kᵀ Γ = −Σ m Jᵀ g.
inline Vec6 static_force(const PoseMotion& m, const GoughStewartParams& prm) {
  const TwistJacobians J = twist_jacobians(m, prm);
  const Vec3 g(0.0, 0.0, -prm.g0);
  Vec6 Q = Vec6::Zero();
  Q.head<3>() = -prm.mP * g;
  for (int i = 0; i < n_legs; ++i) Q -= J.JSc[i].transpose() * (prm.mcyl * g) + J.JSr[i].transpose() * (prm.mrod * g);
  return J.K.transpose().fullPivLu().solve(Q);
}

// Full inverse dynamics. Accelerations from the pose: B̈ = a + α × r + ω × (ω × r),
// strut ẍ, d̈ from differentiating L = d x; S̈_c = c ẍ, S̈_r = B̈ − c ẍ.
inline Vec6 kane_idm(const PoseMotion& m, const GoughStewartParams& prm) {
  const TwistJacobians J = twist_jacobians(m, prm);
  const Vec3 g(0.0, 0.0, -prm.g0);
  const Mat3 Iw = m.R * prm.I_body() * m.R.transpose();
  Vec6 Q = Vec6::Zero();
  Q.head<3>() = prm.mP * (m.a - g);
  Q.tail<3>() = Iw * m.al + m.w.cross(Iw * m.w);
  Vec6 t;
  t << m.v, m.w;
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 r = J.r[i], x = J.x[i];
    const double d = J.d[i];
    const Vec3 Bd = m.v + m.w.cross(r);
    const Vec3 Bdd = m.a + m.al.cross(r) + m.w.cross(m.w.cross(r));
    const double dd = x.dot(Bd);
    const Vec3 xd = (Bd - dd * x) / d;
    const double ddd = x.dot(Bdd) + d * xd.squaredNorm();
    const Vec3 xdd = (Bdd - ddd * x - 2.0 * dd * xd) / d;
    const Vec3 ws = x.cross(xd), wsd = x.cross(xdd);
    const Vec3 Sc_dd = prm.ccyl * xdd;
    const Vec3 Sr_dd = Bdd - prm.crod * xdd;
    Q += J.JSc[i].transpose() * (prm.mcyl * (Sc_dd - g));
    Q += J.JSr[i].transpose() * (prm.mrod * (Sr_dd - g));
    const double Is = prm.Icyl + prm.Irod;
    Q += J.Jws[i].transpose() * (perp_inertia_times(Is, x, wsd) + ws.cross(perp_inertia_times(Is, x, ws)));
    // Rotor and actuator friction on ḋ.
    Q += J.K.row(i).transpose() * (prm.mrot * ddd + prm.fv * dd + prm.fc * sign0(dd));
    // Base universal joint (ω_s) and tip (ω_P − ω_s).
    Q += prm.fu * J.Jws[i].transpose() * ws;
    Mat36 Jrel = -J.Jws[i];
    Jrel.rightCols<3>() += Mat3::Identity();
    Q += prm.ft * Jrel.transpose() * (Jrel * t);
  }
  return J.K.transpose().fullPivLu().solve(Q);
}

// ---------------------------------------------------------------------------
// Deterministic helpers
// ---------------------------------------------------------------------------
inline double uniform(std::mt19937& rng, double lo, double hi) {
  const std::uint64_t a = rng(), b = rng();
  const double u = static_cast<double>(((a << 32) | b) >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

inline GoughStewartParams perturbed_params(std::mt19937& rng, double r = 0.3,
                                           const GoughStewartParams& base = GoughStewartParams{}) {
  double a[n_params];
  base.to_array(a);
  for (double& v : a) v *= uniform(rng, 1.0 - r, 1.0 + r);
  return GoughStewartParams::from_array(a);
}

// A random pose near home: p within ±pmax, roll/pitch/yaw within ±amax,
// v, ω, a, α uniform in boxes; rejected when the platform is ill-conditioned.
inline bool random_state(std::mt19937& rng, GoughStewartState& st, double vmax = 0.5, double wmax = 1.0,
                         double accmax = 5.0, double almax = 10.0, double min_cond = 0.02) {
  for (int attempt = 0; attempt < 100000; ++attempt) {
    PoseMotion m;
    double ang[3], angd[3], angdd[3];
    for (int k = 0; k < 3; ++k) {
      m.p(k) = home_p[k] + uniform(rng, -0.08, 0.08);
      m.v(k) = uniform(rng, -vmax, vmax);
      m.a(k) = uniform(rng, -accmax, accmax);
      ang[k] = uniform(rng, -0.25, 0.25);
      angd[k] = 0.0;
      angdd[k] = 0.0;
    }
    euler_zyx(ang, angd, angdd, m);
    for (int k = 0; k < 3; ++k) {
      m.w(k) = uniform(rng, -wmax, wmax);
      m.al(k) = uniform(rng, -almax, almax);
    }
    if (!inverse_kinematics(m, st)) continue;
    if (st.platform_cond < min_cond) continue;
    return true;
  }
  return false;
}

// 8th-order central differences (finite_difference.hpp)
using kedyn_physics::central_diff8;
using kedyn_physics::diff8;

}  // namespace gough_stewart
}  // namespace kedyn_physics
