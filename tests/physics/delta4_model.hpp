// Independent physics model of the 4-axis Delta (robots/delta4.yaml; SPEC §13):
// Clavel's three actuated arms p_i (revolute about z_i, rotor Irot) with
// lumped forearm rods a_i (spherical ends) on a translating platform, and a
// fourth leg R-U-P-U-R: a base motor about z at O turns the tool (axis z on
// the platform, angle ψ) through a telescopic splined shaft s4 with a cardan
// at each end, the two cardans in phase.
//
// This header is an ORACLE for the generated kernel: it shares no code with
// the generator and it uses neither the method's projection of the leg
// closures nor METHOD §8's spin formulas. The shaft is modelled with an
// explicit orientation:
//   t   = (cos ψ, sin ψ, 0)            the tool cardan's tool-side pin,
//   x   = (Q − O)/|Q − O|              the shaft axis, Q = p + attach,
//   s_p = (x × t)/|x × t|              the shaft-side pin of both cardans
//                                      (⊥ x, ⊥ the tool pin t),
//   R_s = [s_p, x × s_p, x]            the shaft's orientation,
//   ω_s = ½ Σ_i e_i × ė_i              (= vee(Ṙ_s R_sᵀ)), ω̇_s = ½ Σ e_i × ë_i,
// ė_i, ë_i by differentiating R_s analytically. The base cardan's motor-side
// pin is m = z × s_p (⊥ z, ⊥ s_p); the motor angle is φ = atan2(m_y, m_x)
// (m oriented to match t at home), its rate φ̇ = z·(m × ṁ)/|m|². That φ = ψ
// (a homokinetic double cardan) is checked numerically by the self test, not
// assumed: the motor's Kane row uses ∂φ̇/∂Ẋ as computed.
//
// Contents
//   * Desc: every parameter of robots/delta4.yaml with its default, in file
//     order (to_array / from_array / param_ptrs), and the file's literals;
//   * inverse kinematics from the pose (p, ψ) and its first and second time
//     derivatives: the arm angles in closed form (a cos q + b sin q = K, the
//     branch of `home: branches:`), rates and accelerations analytic (chain
//     rule on |B − A(q)|² = la²), the shaft from Q − O, written into the
//     kernel's arrays (SPEC §5, §13);
//   * body kinematics (positions, velocities, accelerations, angular
//     velocities and accelerations) of every body as functions of
//     (X, Ẋ, Ẍ), X = (p, ψ): velocities are linear in Ẋ, so the partial
//     velocities are the velocities of the unit rates;
//   * kinetic and potential energy and the friction power from the bodies;
//   * reference_idm(): Kane's equations in the task coordinates X = (p, ψ):
//       J_qᵀ Γ = Σ_bodies [G_bᵀ m (S̈ − g) + H_bᵀ (I ω̇ + ω × I ω)]
//                + Σ_rotors I_r q̈_r ∂q̇_r/∂Ẋ + friction,
//     G_b = ∂Ṡ/∂Ẋ, H_b = ∂ω/∂Ẋ, J_q = ∂(q̇1, q̇2, q̇3, φ̇)/∂Ẋ, solved by a 4×4
//     LU with partial pivoting;
//   * strut_rotor_idm(): the same robot with the shaft modelled as a plain
//     telescopic strut (ω = x × ẋ, no spin, axial inertia ignored) plus a
//     motor rotor geared 1:1 to the tool: what the full model must equal when
//     I1a = I2a = 0;
//   * static_gamma_virtual_work(): statics from central differences of V(X);
//   * deterministic helpers: uniform numbers, random consistent states near
//     home, a smooth trajectory, 8th-order central differences.
//
// Kernel layout (SPEC §5, §13): s = [p1.x, a1.x, p2.x, a2.x, p3.x, a3.x,
// s4.x (3), s4.d (1), platform.p (3), platform.t (3)] (28); sd the same with
// ẋ, ḋ, v, ṫ; sdd with ẍ, d̈, a, ẗ. Γ = (p1.tau, p2.tau, p3.tau, s4.tau), the
// arm torques about the normalised z_i and the motor torque about z, by the
// right-hand rule. Arm angle q_i: x_p = cos q u_i + sin q w_i,
// u_i = z_i × e_z (radially outwards), w_i = z_i × u_i (= −e_z). Branch
// b_i = sign(z_i·((B − P) × (A − P))) (SPEC §4 "Home"); −1 is "arms outward".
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
namespace delta4 {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;
using Mat34 = Eigen::Matrix<double, 3, 4>;

inline constexpr int n_arms = 3;
inline constexpr int n_actuators = 4;
inline constexpr int n_state = 28;
inline constexpr int n_rate = 28;
inline constexpr int n_params = 24;
inline constexpr int n_xdd = 6;   // (a, t_ddot)
inline constexpr int off_x4 = 18;  // s4.x / s4.x_dot / s4.x_ddot
inline constexpr int off_d4 = 21;  // s4.d / s4.d_dot / s4.d_ddot
inline constexpr int off_p = 22;   // platform.p / platform.v / a
inline constexpr int off_tool = 25;   // platform.t / platform.t_dot / t_ddot
inline constexpr double pi = 3.14159265358979323846;
inline constexpr double threshold = 1e-9;  // the reference's status thresholds

inline int off_arm(int i) { return 6 * i; }
inline int off_rod(int i) { return 6 * i + 3; }

inline double sign0(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }
inline Vec3 load3(const double* a, int o) { return Vec3(a[o], a[o + 1], a[o + 2]); }
template <class S>
void put3(S& a, int o, const Vec3& v) {
  for (int c = 0; c < 3; ++c) a[o + c] = v(c);
}

// ---------------------------------------------------------------------------
// Description (robots/delta4.yaml)
// ---------------------------------------------------------------------------
struct Desc {
  // Parameters, file order.
  double g0 = 9.81, lp = 0.35, la = 0.80, mp = 1.20, ma = 0.40, mP = 0.80;
  double Irot = 2.5e-3, fv = 0.05, fc = 0.15, fs = 0.002;
  double It = 2.0e-4, fvt = 0.002, Im = 1.2e-4, fv4 = 0.004, fc4 = 0.02, fvs = 0.5;
  double m1 = 0.35, c1 = 0.21, I1p = 5.2e-3, I1a = 4.0e-5;
  double m2 = 0.25, c2 = 0.20, I2p = 3.3e-3, I2a = 1.2e-5;

  // Literals of the file.
  Vec3 base[n_arms] = {Vec3(0.20, 0.0, 0.0), Vec3(-0.10, 0.173205080756888, 0.0),
                       Vec3(-0.10, -0.173205080756888, 0.0)};
  Vec3 attach[n_arms] = {Vec3(0.05, 0.0, 0.0), Vec3(-0.025, 0.0433012701892219, 0.0),
                         Vec3(-0.025, -0.0433012701892219, 0.0)};
  Vec3 axis_raw[n_arms] = {Vec3(0.0, 1.0, 0.0), Vec3(-0.866025403784439, -0.5, 0.0),
                           Vec3(0.866025403784439, -0.5, 0.0)};
  int branch[n_arms] = {-1, -1, -1};  // home: branches (leg4's 1: a strut has one solution)
  Vec3 base4 = Vec3(0.0, 0.0, -0.02);   // O, the base cardan's centre
  Vec3 attach4 = Vec3(0.0, 0.0, 0.03);  // Q − p, the tool cardan's centre
  Vec3 motor_axis = Vec3(0.0, 0.0, 1.0);
  Vec3 tool_axis = Vec3(0.0, 0.0, 1.0);
  double com_p_frac = 0.4;  // arm part: com 0.4*lp
  double com_a_frac = 0.5;  // rod: com la/2
  Vec3 home_p = Vec3(0.0, 0.0, -0.70);
  double home_psi = 0.0;  // t = (1, 0, 0)

  void to_array(double* a) const {
    int k = 0;
    a[k++] = g0; a[k++] = lp; a[k++] = la; a[k++] = mp; a[k++] = ma; a[k++] = mP;
    a[k++] = Irot; a[k++] = fv; a[k++] = fc; a[k++] = fs;
    a[k++] = It; a[k++] = fvt; a[k++] = Im; a[k++] = fv4; a[k++] = fc4; a[k++] = fvs;
    a[k++] = m1; a[k++] = c1; a[k++] = I1p; a[k++] = I1a;
    a[k++] = m2; a[k++] = c2; a[k++] = I2p; a[k++] = I2a;
  }
  int param_ptrs(double** q) {
    int k = 0;
    q[k++] = &g0; q[k++] = &lp; q[k++] = &la; q[k++] = &mp; q[k++] = &ma; q[k++] = &mP;
    q[k++] = &Irot; q[k++] = &fv; q[k++] = &fc; q[k++] = &fs;
    q[k++] = &It; q[k++] = &fvt; q[k++] = &Im; q[k++] = &fv4; q[k++] = &fc4; q[k++] = &fvs;
    q[k++] = &m1; q[k++] = &c1; q[k++] = &I1p; q[k++] = &I1a;
    q[k++] = &m2; q[k++] = &c2; q[k++] = &I2p; q[k++] = &I2a;
    return k;
  }
  static Desc from_array(const double* a) {
    Desc d;
    double* q[n_params];
    d.param_ptrs(q);
    for (int k = 0; k < n_params; ++k) *q[k] = a[k];
    return d;
  }
  Desc without_friction() const {
    Desc d = *this;
    d.fv = d.fc = d.fs = d.fvt = d.fv4 = d.fc4 = d.fvs = 0.0;
    return d;
  }
  Desc without_coulomb() const {
    Desc d = *this;
    d.fc = d.fc4 = 0.0;
    return d;
  }
  Desc without_rotor() const {
    Desc d = *this;
    d.Irot = d.Im = 0.0;
    return d;
  }
  Desc without_axial() const {
    Desc d = *this;
    d.I1a = d.I2a = 0.0;
    return d;
  }

  Vec3 axis(int i) const { return axis_raw[i].normalized(); }
  Vec3 radial(int i) const { return axis(i).cross(Vec3::UnitZ()).normalized(); }
  Vec3 down_dir(int i) const { return axis(i).cross(radial(i)); }
  double Ip() const { return mp * lp * lp / 12.0; }
  double Ia() const { return ma * la * la / 12.0; }
};

// ---------------------------------------------------------------------------
// Pose motion X = (p, ψ) and its derivatives
// ---------------------------------------------------------------------------
struct PoseMotion {
  Vec3 p = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();
  double psi = 0.0, psid = 0.0, psidd = 0.0;
  Vec4 Xd() const { return Vec4(v.x(), v.y(), v.z(), psid); }
  Vec4 Xdd() const { return Vec4(a.x(), a.y(), a.z(), psidd); }
};

inline Vec3 tool_dir(double psi) { return Vec3(std::cos(psi), std::sin(psi), 0.0); }
inline Vec3 tool_perp(double psi) { return Vec3(-std::sin(psi), std::cos(psi), 0.0); }  // z × t

// An orthonormal frame and its first two time derivatives (columns e_i).
struct Frame {
  Vec3 e[3], ed[3], edd[3];
  Vec3 omega() const { return 0.5 * (e[0].cross(ed[0]) + e[1].cross(ed[1]) + e[2].cross(ed[2])); }
  Vec3 omega_dot() const { return 0.5 * (e[0].cross(edd[0]) + e[1].cross(edd[1]) + e[2].cross(edd[2])); }
  Mat3 R() const {
    Mat3 R;
    R << e[0], e[1], e[2];
    return R;
  }
};

// s = n/|n| and its derivatives from n, ṅ, n̈.
inline void unit_derivs(const Vec3& n, const Vec3& nd, const Vec3& ndd, Vec3& s, Vec3& sd, Vec3& sdd) {
  const double nu = n.norm();
  s = n / nu;
  const double nud = s.dot(nd);
  const double nudd = (nd.squaredNorm() + n.dot(ndd) - nud * nud) / nu;
  sd = nd / nu - n * nud / (nu * nu);
  sdd = ndd / nu - 2.0 * nd * nud / (nu * nu) - n * nudd / (nu * nu) + 2.0 * n * nud * nud / (nu * nu * nu);
}

// The shaft's frame R_s = [s_p, x × s_p, x], s_p = (x × t)/|x × t|.
inline Frame shaft_frame(const Vec3& x, const Vec3& xd, const Vec3& xdd, const Vec3& t, const Vec3& td,
                         const Vec3& tdd) {
  Frame f;
  const Vec3 n = x.cross(t);
  const Vec3 nd = xd.cross(t) + x.cross(td);
  const Vec3 ndd = xdd.cross(t) + 2.0 * xd.cross(td) + x.cross(tdd);
  Vec3 s, sd, sdd;
  unit_derivs(n, nd, ndd, s, sd, sdd);
  f.e[0] = s; f.ed[0] = sd; f.edd[0] = sdd;
  f.e[1] = x.cross(s);
  f.ed[1] = xd.cross(s) + x.cross(sd);
  f.edd[1] = xdd.cross(s) + 2.0 * xd.cross(sd) + x.cross(sdd);
  f.e[2] = x; f.ed[2] = xd; f.edd[2] = xdd;
  return f;
}

// ---------------------------------------------------------------------------
// Kinematics of every body from (X, Ẋ, Ẍ)
// ---------------------------------------------------------------------------
struct ArmKin {
  double q = 0, qd = 0, qdd = 0;
  Vec3 xp, yp, A, Ad, Add;           // arm direction, z × x_p, elbow and its derivatives
  Vec3 B, xa, xad, xadd;             // tip, rod direction and its derivatives
  Vec3 Sp, vSp, aSp, wp, wpd;        // arm part
  Vec3 Sa, vSa, aSa, wa, wad;        // rod
  Vec3 Dq;                           // ∂q̇/∂v (q̇ = Dq·v)
  double cond = 0;                   // |x_a·y_p|
};

struct ShaftKin {
  Vec3 O, Q, x, xd, xdd;
  double d = 0, dd = 0, ddd = 0;
  Frame F;
  Vec3 w, wd;                        // ω_s, ω̇_s
  Vec3 S1, vS1, aS1, S2, vS2, aS2;   // part centres of mass
  Vec3 m;                            // the motor-side pin z × s_p (unnormalised)
  double phi = 0, phid = 0, phidd = 0;
  double cond = 0;                   // |x·z|
};

struct Kin {
  bool reachable = false;
  ArmKin arm[n_arms];
  ShaftKin sh;
  Vec3 t, td, tdd;
  PoseMotion m;
};

// Arm solutions: the branch of SPEC §4, sign(z·((B − P) × (A − P))) = b_i.
inline bool arm_angle(const Desc& d, int i, const Vec3& B, double& q) {
  const Vec3 z = d.axis(i), u = d.radial(i), w = d.down_dir(i);
  const Vec3 P = d.base[i];
  const Vec3 D = B - P;
  const double ca = D.dot(u), cb = D.dot(w);
  const double K = (D.squaredNorm() + d.lp * d.lp - d.la * d.la) / (2.0 * d.lp);
  const double r = std::hypot(ca, cb);
  if (!(std::abs(K) < r)) return false;
  const double base_angle = std::atan2(cb, ca), half = std::acos(K / r);
  for (int sgn : {-1, 1}) {
    const double qq = base_angle + sgn * half;
    const Vec3 xp = std::cos(qq) * u + std::sin(qq) * w;
    const double b = sign0(z.dot(D.cross(d.lp * xp)));
    if (b == d.branch[i]) {
      q = qq;
      return true;
    }
  }
  return false;
}

// Full kinematics: the tool and the shaft first (defined for any p with
// Q ≠ O), then the arms (reachable = false if some arm cannot reach its tip).
// With unit rates and zero accelerations the velocity entries are the
// partial velocities.
inline Kin kinematics(const Desc& d, const PoseMotion& m) {
  Kin k;
  k.m = m;
  const double lp = d.lp, la = d.la;
  // Tool.
  k.t = tool_dir(m.psi);
  const Vec3 tp = tool_perp(m.psi);
  k.td = m.psid * tp;
  k.tdd = m.psidd * tp - m.psid * m.psid * k.t;
  // Shaft: r = Q − O = d x.
  ShaftKin& S = k.sh;
  S.O = d.base4;
  S.Q = m.p + d.attach4;
  const Vec3 r = S.Q - S.O;
  S.d = r.norm();
  S.x = r / S.d;
  S.dd = S.x.dot(m.v);
  S.xd = (m.v - S.dd * S.x) / S.d;
  S.ddd = S.x.dot(m.a) + S.d * S.xd.squaredNorm();
  S.xdd = (m.a - S.ddd * S.x - 2.0 * S.dd * S.xd) / S.d;
  S.cond = std::abs(S.x.dot(d.motor_axis));
  S.F = shaft_frame(S.x, S.xd, S.xdd, k.t, k.td, k.tdd);
  S.w = S.F.omega();
  S.wd = S.F.omega_dot();
  S.S1 = S.O + d.c1 * S.x;
  S.vS1 = d.c1 * S.xd;
  S.aS1 = d.c1 * S.xdd;
  S.S2 = S.Q - d.c2 * S.x;
  S.vS2 = m.v - d.c2 * S.xd;
  S.aS2 = m.a - d.c2 * S.xdd;
  // Motor-side pin of the base cardan: ⊥ z (the motor's yoke), ⊥ s_p.
  const Vec3 zm = d.motor_axis;
  S.m = zm.cross(S.F.e[0]);
  const Vec3 mdv = zm.cross(S.F.ed[0]), mddv = zm.cross(S.F.edd[0]);
  const double m2n = S.m.squaredNorm();
  // Orient the pin like t at home (x·z < 0 there): m ∥ −(x·z) t.
  const double orient = S.x.dot(zm) < 0.0 ? 1.0 : -1.0;
  S.phi = std::atan2(orient * S.m.y(), orient * S.m.x());
  S.phid = zm.dot(S.m.cross(mdv)) / m2n;
  S.phidd = zm.dot(S.m.cross(mddv)) / m2n - 2.0 * S.phid * S.m.dot(mdv) / m2n;
  for (int i = 0; i < n_arms; ++i) {
    ArmKin& A = k.arm[i];
    const Vec3 z = d.axis(i), u = d.radial(i), w = d.down_dir(i);
    const Vec3 P = d.base[i];
    A.B = m.p + d.attach[i];
    if (!arm_angle(d, i, A.B, A.q)) return k;  // unreachable (the shaft entries are filled)
    A.xp = std::cos(A.q) * u + std::sin(A.q) * w;
    A.yp = z.cross(A.xp);
    A.A = P + lp * A.xp;
    const Vec3 D = A.B - A.A;  // = la x_a
    A.xa = D / la;
    A.cond = std::abs(A.xa.dot(A.yp));
    // |D|² = la²: D·(v − lp q̇ y_p) = 0.
    A.Dq = D / (lp * D.dot(A.yp));
    A.qd = A.Dq.dot(m.v);
    A.Ad = lp * A.qd * A.yp;
    const Vec3 Dd = m.v - A.Ad;
    // D·(a − Ä) + |Ḋ|² = 0, Ä = lp (q̈ y_p − q̇² x_p).
    A.qdd = (D.dot(m.a) + lp * A.qd * A.qd * D.dot(A.xp) + Dd.squaredNorm()) / (lp * D.dot(A.yp));
    A.Add = lp * (A.qdd * A.yp - A.qd * A.qd * A.xp);
    const Vec3 Ddd = m.a - A.Add;
    A.xad = Dd / la;
    A.xadd = Ddd / la;
    A.Sp = P + d.com_p_frac * lp * A.xp;
    A.vSp = d.com_p_frac * A.Ad;
    A.aSp = d.com_p_frac * A.Add;
    A.wp = A.qd * z;
    A.wpd = A.qdd * z;
    A.Sa = A.A + d.com_a_frac * D;
    A.vSa = A.Ad + d.com_a_frac * Dd;
    A.aSa = A.Add + d.com_a_frac * Ddd;
    // Rod without spin: ω = D × Ḋ/|D|², ω̇ = D × D̈/|D|² (|D| constant).
    A.wa = D.cross(Dd) / D.squaredNorm();
    A.wad = D.cross(Ddd) / D.squaredNorm();
  }
  k.reachable = true;
  return k;
}

// ---------------------------------------------------------------------------
// State (the kernel's arrays and the model's coordinates)
// ---------------------------------------------------------------------------
struct State {
  std::array<double, n_state> s{};
  std::array<double, n_rate> sd{};
  std::array<double, n_rate> sdd{};
  PoseMotion m;
  double q[n_arms] = {}, qd[n_arms] = {}, qdd[n_arms] = {};
  double phi = 0, phid = 0, phidd = 0;  // motor angle (from the base cardan's pin)
  double d = 0, dd = 0, ddd = 0;        // shaft length
  double leg_cond[n_arms] = {};         // |x_a·y_p|
  double shaft_cond = 0;                // |x·z|
  double platform_cond = 0;             // |det(x_a1, x_a2, x_a3)|
  double min_cond() const {
    return std::min({leg_cond[0], leg_cond[1], leg_cond[2], shaft_cond, platform_cond});
  }
  // Actuator rates (q̇1, q̇2, q̇3, φ̇).
  Vec4 actuator_rates() const { return Vec4(qd[0], qd[1], qd[2], phid); }
};

inline bool inverse_kinematics(const Desc& d, const PoseMotion& m, State& st) {
  const Kin k = kinematics(d, m);
  if (!k.reachable) return false;
  st.m = m;
  for (int i = 0; i < n_arms; ++i) {
    const ArmKin& A = k.arm[i];
    put3(st.s, off_arm(i), A.xp);
    put3(st.sd, off_arm(i), A.qd * A.yp);
    put3(st.sdd, off_arm(i), A.qdd * A.yp - A.qd * A.qd * A.xp);
    put3(st.s, off_rod(i), A.xa);
    put3(st.sd, off_rod(i), A.xad);
    put3(st.sdd, off_rod(i), A.xadd);
    st.q[i] = A.q; st.qd[i] = A.qd; st.qdd[i] = A.qdd;
    st.leg_cond[i] = A.cond;
  }
  const ShaftKin& S = k.sh;
  put3(st.s, off_x4, S.x);
  put3(st.sd, off_x4, S.xd);
  put3(st.sdd, off_x4, S.xdd);
  st.s[off_d4] = S.d; st.sd[off_d4] = S.dd; st.sdd[off_d4] = S.ddd;
  put3(st.s, off_p, m.p);
  put3(st.sd, off_p, m.v);
  put3(st.sdd, off_p, m.a);
  put3(st.s, off_tool, k.t);
  put3(st.sd, off_tool, k.td);
  put3(st.sdd, off_tool, k.tdd);
  st.phi = S.phi; st.phid = S.phid; st.phidd = S.phidd;
  st.d = S.d; st.dd = S.dd; st.ddd = S.ddd;
  st.shaft_cond = S.cond;
  st.platform_cond = std::abs(k.arm[0].xa.dot(k.arm[1].xa.cross(k.arm[2].xa)));
  return true;
}

inline bool pose_state(const Desc& d, const Vec3& p, double psi, State& st) {
  PoseMotion m;
  m.p = p;
  m.psi = psi;
  return inverse_kinematics(d, m, st);
}

// The pose motion read back from kernel arrays (platform entries only):
// ψ = atan2(t_y, t_x), ψ̇ = z·(t × ṫ), ψ̈ = z·(t × ẗ).
inline PoseMotion pose_from_arrays(const double* s, const double* sd, const double* sdd) {
  PoseMotion m;
  m.p = load3(s, off_p);
  m.v = load3(sd, off_p);
  const Vec3 t = load3(s, off_tool), td = load3(sd, off_tool);
  m.psi = std::atan2(t.y(), t.x());
  m.psid = Vec3::UnitZ().dot(t.cross(td));
  if (sdd != nullptr) {
    m.a = load3(sdd, off_p);
    m.psidd = Vec3::UnitZ().dot(t.cross(load3(sdd, off_tool)));
  }
  return m;
}

// ---------------------------------------------------------------------------
// Energies and dissipation
// ---------------------------------------------------------------------------
struct Energies {
  double T = 0.0, V = 0.0;
};

inline Vec3 axisym_times(double Ip, double Ia, const Vec3& x, const Vec3& w) {
  return Ip * (w - x * x.dot(w)) + Ia * x * x.dot(w);
}

inline Energies energies(const Desc& d, const Kin& k) {
  Energies e;
  const double g0 = d.g0;
  const PoseMotion& m = k.m;
  e.T = 0.5 * d.mP * m.v.squaredNorm();
  e.V = d.mP * g0 * m.p.z();
  for (int i = 0; i < n_arms; ++i) {
    const ArmKin& A = k.arm[i];
    e.T += 0.5 * d.mp * A.vSp.squaredNorm() + 0.5 * A.wp.dot(axisym_times(d.Ip(), 0.0, A.xp, A.wp));
    e.T += 0.5 * d.Irot * A.qd * A.qd;
    e.T += 0.5 * d.ma * A.vSa.squaredNorm() + 0.5 * A.wa.dot(axisym_times(d.Ia(), 0.0, A.xa, A.wa));
    e.V += g0 * (d.mp * A.Sp.z() + d.ma * A.Sa.z());
  }
  e.T += 0.5 * d.It * m.psid * m.psid;             // tool about z
  e.T += 0.5 * d.Im * k.sh.phid * k.sh.phid;       // motor rotor (and yoke) about z
  const ShaftKin& S = k.sh;
  e.T += 0.5 * d.m1 * S.vS1.squaredNorm() + 0.5 * S.w.dot(axisym_times(d.I1p, d.I1a, S.x, S.w));
  e.T += 0.5 * d.m2 * S.vS2.squaredNorm() + 0.5 * S.w.dot(axisym_times(d.I2p, d.I2a, S.x, S.w));
  e.V += g0 * (d.m1 * S.S1.z() + d.m2 * S.S2.z());
  return e;
}

inline Energies energies(const Desc& d, const PoseMotion& m) { return energies(d, kinematics(d, m)); }

// Shaft spin energy ½ (I1a + I2a) (ω·x)².
inline double spin_energy(const Desc& d, const Kin& k) {
  const double th = k.sh.w.dot(k.sh.x);
  return 0.5 * (d.I1a + d.I2a) * th * th;
}

// Friction power (>= 0): arm motors on q̇, elbows (ω_a − ω_p) and tips
// (0 − ω_a) spherical, motor 4 on φ̇, tool bearing on ψ̇, spline on ḋ.
inline double dissipated_power(const Desc& d, const Kin& k) {
  double P = 0.0;
  for (int i = 0; i < n_arms; ++i) {
    const ArmKin& A = k.arm[i];
    P += d.fv * A.qd * A.qd + d.fc * std::abs(A.qd);
    P += d.fs * (A.wa - A.wp).squaredNorm() + d.fs * A.wa.squaredNorm();
  }
  P += d.fv4 * k.sh.phid * k.sh.phid + d.fc4 * std::abs(k.sh.phid);
  P += d.fvt * k.m.psid * k.m.psid;
  P += d.fvs * k.sh.dd * k.sh.dd;
  return P;
}

inline double input_power(const double gamma[n_actuators], const State& st) {
  return gamma[0] * st.qd[0] + gamma[1] * st.qd[1] + gamma[2] * st.qd[2] + gamma[3] * st.phid;
}

// ---------------------------------------------------------------------------
// Kane's equations in X = (p, ψ)
// ---------------------------------------------------------------------------
// Partial velocities: the velocities of the unit rates e_k (velocities are
// linear in Ẋ at a fixed configuration).
struct Partials {
  Mat34 Sp[n_arms], Sa[n_arms], wp[n_arms], wa[n_arms];
  Mat34 S1, S2, ws, wstrut, P;  // shaft parts, shaft ω, strut ω = x × ẋ, platform
  Mat4 Jq;                       // rows ∂(q̇1, q̇2, q̇3, φ̇)/∂Ẋ
  Vec4 dpsi, dd;                 // ∂ψ̇/∂Ẋ, ∂ḋ/∂Ẋ
};

inline Partials partials(const Desc& d, const PoseMotion& m0) {
  Partials J;
  for (int c = 0; c < 4; ++c) {
    PoseMotion m = m0;
    m.v = Vec3::Zero();
    m.a = Vec3::Zero();
    m.psid = m.psidd = 0.0;
    if (c < 3)
      m.v(c) = 1.0;
    else
      m.psid = 1.0;
    const Kin k = kinematics(d, m);
    for (int i = 0; i < n_arms; ++i) {
      J.Sp[i].col(c) = k.arm[i].vSp;
      J.Sa[i].col(c) = k.arm[i].vSa;
      J.wp[i].col(c) = k.arm[i].wp;
      J.wa[i].col(c) = k.arm[i].wa;
      J.Jq(i, c) = k.arm[i].qd;
    }
    J.S1.col(c) = k.sh.vS1;
    J.S2.col(c) = k.sh.vS2;
    J.ws.col(c) = k.sh.w;
    J.wstrut.col(c) = k.sh.x.cross(k.sh.xd);
    J.P.col(c) = m.v;
    J.Jq(3, c) = k.sh.phid;
    J.dpsi(c) = m.psid;
    J.dd(c) = k.sh.dd;
  }
  return J;
}

// Generalised forces on X that Γ must balance: J_qᵀ Γ = F. strut: the shaft
// as a plain strut (ω = x × ẋ, no axial inertia) and a rotor turning at ψ̇.
inline Vec4 generalized_load(const Desc& d, const Kin& k, const Partials& J, bool strut) {
  const Vec3 g(0.0, 0.0, -d.g0);
  const PoseMotion& m = k.m;
  Vec4 F = J.P.transpose() * (d.mP * (m.a - g));
  for (int i = 0; i < n_arms; ++i) {
    const ArmKin& A = k.arm[i];
    F += J.Sp[i].transpose() * (d.mp * (A.aSp - g));
    F += J.wp[i].transpose() * (axisym_times(d.Ip(), 0.0, A.xp, A.wpd) +
                                A.wp.cross(axisym_times(d.Ip(), 0.0, A.xp, A.wp)));
    F += J.Sa[i].transpose() * (d.ma * (A.aSa - g));
    F += J.wa[i].transpose() * (axisym_times(d.Ia(), 0.0, A.xa, A.wad) +
                                A.wa.cross(axisym_times(d.Ia(), 0.0, A.xa, A.wa)));
    // Rotor and arm motor friction on q̇_i.
    F += J.Jq.row(i).transpose() * (d.Irot * A.qdd + d.fv * A.qd + d.fc * sign0(A.qd));
    // Spherical elbow (ω_rel = ω_a − ω_p) and tip (ω_rel = −ω_a): fs ω_rel·∂ω_rel/∂Ẋ.
    F += d.fs * ((J.wa[i] - J.wp[i]).transpose() * (A.wa - A.wp));
    F += d.fs * (J.wa[i].transpose() * A.wa);
  }
  const ShaftKin& S = k.sh;
  F += J.S1.transpose() * (d.m1 * (S.aS1 - g));
  F += J.S2.transpose() * (d.m2 * (S.aS2 - g));
  if (!strut) {
    const double Ip = d.I1p + d.I2p, Ia = d.I1a + d.I2a;
    F += J.ws.transpose() * (axisym_times(Ip, Ia, S.x, S.wd) + S.w.cross(axisym_times(Ip, Ia, S.x, S.w)));
    // Motor rotor and motor friction on φ̇.
    F += J.Jq.row(3).transpose() * (d.Im * S.phidd + d.fv4 * S.phid + d.fc4 * sign0(S.phid));
  } else {
    const double Ip = d.I1p + d.I2p;
    const Vec3 w = S.x.cross(S.xd), wd = S.x.cross(S.xdd);
    F += J.wstrut.transpose() * (axisym_times(Ip, 0.0, S.x, wd) + w.cross(axisym_times(Ip, 0.0, S.x, w)));
    F += J.dpsi * (d.Im * m.psidd + d.fv4 * m.psid + d.fc4 * sign0(m.psid));
  }
  // Tool: inertia about z and its bearing (relative rate ψ̇).
  F += J.dpsi * (d.It * m.psidd + d.fvt * m.psid);
  // Spline.
  F += J.dd * (d.fvs * S.dd);
  return F;
}

// Status: 0 ok, 1 leg singular (an arm |x_a·y_p| or the shaft |x·z| below
// threshold), 2 platform singular (|det(x_a1, x_a2, x_a3)|), -1 unreachable.
inline int kane_idm(const Desc& d, const PoseMotion& m, double gamma[n_actuators], bool strut) {
  for (int c = 0; c < n_actuators; ++c) gamma[c] = 0.0;
  const Kin k = kinematics(d, m);
  if (!k.reachable) return -1;
  for (int i = 0; i < n_arms; ++i)
    if (!(k.arm[i].cond >= threshold)) return 1;
  if (!(k.sh.cond >= threshold)) return 1;
  if (!(std::abs(k.arm[0].xa.dot(k.arm[1].xa.cross(k.arm[2].xa))) >= threshold)) return 2;
  Partials J = partials(d, m);
  if (strut) J.Jq.row(3) = J.dpsi.transpose();
  const Vec4 F = generalized_load(d, k, J, strut);
  const Mat4 JqT = J.Jq.transpose();
  const Vec4 G = Eigen::PartialPivLU<Mat4>(JqT).solve(F);
  for (int c = 0; c < n_actuators; ++c) gamma[c] = G(c);
  return 0;
}

inline int reference_idm(const Desc& d, const PoseMotion& m, double gamma[n_actuators]) {
  return kane_idm(d, m, gamma, false);
}
inline int reference_idm(const State& st, const Desc& d, double gamma[n_actuators]) {
  return kane_idm(d, st.m, gamma, false);
}
// From kernel arrays (only the platform entries are read; the legs follow
// from the oracle's inverse kinematics).
inline int reference_idm(const double* s, const double* sd, const double* sdd, const Desc& d,
                         double gamma[n_actuators]) {
  return kane_idm(d, pose_from_arrays(s, sd, sdd), gamma, false);
}
inline int reference_idm_state(const State& st, const Desc& d, double gamma[n_actuators]) {
  return reference_idm(st, d, gamma);
}

// The shaft as a plain telescopic strut plus a rotor: ω_s = x × ẋ, the motor
// rotor at ψ̇, the motor's row of J_q the tool's (φ̇ = ψ̇).
inline int strut_rotor_idm(const State& st, const Desc& d, double gamma[n_actuators]) {
  return kane_idm(d, st.m, gamma, true);
}

// Closed form of the strut model's motor torque: the shaft carries no torque
// along itself beyond what the tool needs.
inline double strut_motor_torque(const State& st, const Desc& d) {
  return (d.Im + d.It) * st.m.psidd + (d.fv4 + d.fvt) * st.m.psid + d.fc4 * sign0(st.m.psid);
}

// Statics by virtual work: J_qᵀ Γ = ∂V/∂X, ∂V/∂X by 8th-order central
// differences of the potential energy (step h in m and rad).
inline Vec4 static_gamma_virtual_work(const Desc& d, const Vec3& p, double psi, double h = 1e-4) {
  static constexpr double c[4] = {4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0};
  Vec4 dV = Vec4::Zero();
  for (int j = 0; j < 4; ++j) {
    for (int n = 1; n <= 4; ++n) {
      PoseMotion mp_, mm_;
      mp_.p = mm_.p = p;
      mp_.psi = mm_.psi = psi;
      if (j < 3) {
        mp_.p(j) += n * h;
        mm_.p(j) -= n * h;
      } else {
        mp_.psi += n * h;
        mm_.psi -= n * h;
      }
      dV(j) += c[n - 1] * (energies(d, mp_).V - energies(d, mm_).V);
    }
    dV(j) /= h;
  }
  PoseMotion m;
  m.p = p;
  m.psi = psi;
  const Partials J = partials(d, m);
  return Mat4(J.Jq.transpose()).partialPivLu().solve(dV);
}

// ---------------------------------------------------------------------------
// Deterministic helpers
// ---------------------------------------------------------------------------
inline double uniform(std::mt19937& rng, double lo, double hi) {
  const std::uint64_t a = rng(), b = rng();
  const double u = static_cast<double>(((a << 32) | b) >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

inline Desc perturbed(std::mt19937& rng, double r = 0.3, const Desc& base = Desc{}) {
  Desc d = base;
  double* q[n_params];
  d.param_ptrs(q);
  for (int k = 0; k < n_params; ++k) *q[k] *= uniform(rng, 1.0 - r, 1.0 + r);
  return d;
}

// A random consistent state: p in a box around home, ψ anywhere, random
// rates (|v_i| <= vmax, |ψ̇| <= wmax) and accelerations, away from the
// singularities (every condition >= min_cond).
inline bool random_state(std::mt19937& rng, const Desc& d, State& st, double vmax = 1.0, double amax = 10.0,
                         double wmax = 6.0, double alpha_max = 60.0, double min_cond = 0.15) {
  for (int attempt = 0; attempt < 100000; ++attempt) {
    PoseMotion m;
    m.p = d.home_p + Vec3(uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2), uniform(rng, -0.15, 0.15));
    m.psi = uniform(rng, -pi, pi);
    m.v = Vec3(uniform(rng, -vmax, vmax), uniform(rng, -vmax, vmax), uniform(rng, -vmax, vmax));
    m.a = Vec3(uniform(rng, -amax, amax), uniform(rng, -amax, amax), uniform(rng, -amax, amax));
    m.psid = uniform(rng, -wmax, wmax);
    m.psidd = uniform(rng, -alpha_max, alpha_max);
    if (!inverse_kinematics(d, m, st)) continue;
    if (st.min_cond() < min_cond) continue;
    return true;
  }
  return false;
}

// A smooth trajectory: a 3-D Lissajous of the platform around home and a
// swinging tool angle.
struct Trajectory {
  Vec3 c = Vec3(0.0, 0.0, -0.70);
  double amp[3] = {0.12, 0.10, 0.08};
  double w[3] = {3.0, 2.0, 4.0};
  double ph[3] = {0.3, 1.1, 0.7};
  double psi0 = 0.4, psi_amp = 1.5, psi_w = 5.0, psi_ph = 0.2;

  PoseMotion eval(double t) const {
    PoseMotion m;
    for (int k = 0; k < 3; ++k) {
      const double sn = std::sin(w[k] * t + ph[k]), cs = std::cos(w[k] * t + ph[k]);
      m.p(k) = c(k) + amp[k] * sn;
      m.v(k) = amp[k] * w[k] * cs;
      m.a(k) = -amp[k] * w[k] * w[k] * sn;
    }
    const double sn = std::sin(psi_w * t + psi_ph), cs = std::cos(psi_w * t + psi_ph);
    m.psi = psi0 + psi_amp * sn;
    m.psid = psi_amp * psi_w * cs;
    m.psidd = -psi_amp * psi_w * psi_w * sn;
    return m;
  }
  bool state(const Desc& d, double t, State& st) const { return inverse_kinematics(d, eval(t), st); }
  Trajectory scaled_speed(double k) const {
    Trajectory r = *this;
    for (double& x : r.w) x *= k;
    r.psi_w *= k;
    return r;
  }
};

// 8th-order central differences (finite_difference.hpp)
using kedyn_physics::central_diff8;
using kedyn_physics::diff8;

// The same for a matrix-valued function (R_s along a trajectory).
template <class F>
Mat3 central_diff8_mat(const F& f, double t, double h) {
  const double* c = central_diff8_weights;
  Mat3 r = Mat3::Zero();
  for (int k = 1; k <= 4; ++k) r += c[k - 1] * (f(t + k * h) - f(t - k * h));
  return r / h;
}

}  // namespace delta4
}  // namespace kedyn_physics
