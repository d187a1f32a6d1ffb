// Independent physics model of the planar 3-RRR lying flat (robots/rrr3.yaml).
//
// This header is an ORACLE for the generated kernel: it shares no code with
// the generator. It contains
//   * RRR3Params (the robot file's `parameters:` with their defaults, file order);
//   * inverse kinematics of each leg from the platform motion (p, φ) with
//     rates and accelerations (v, ω, a, α) to the kernel's state arrays s, ṡ,
//     s̈ and to the joint angles and their rates (rates from the 2×2 velocity
//     closure of each leg, accelerations from its derivative; no differences);
//   * a smooth trajectory of the platform around the home pose;
//   * kinetic / potential energies and dissipated power computed from the
//     bodies' positions and velocities (angles, cos/sin), not from the method;
//   * reference_idm(): the paper's method (docs/method.md for a spatial
//     platform restricted by `plane: z`) written by hand with fixed-size Eigen
//     types and no allocation;
//   * virtual_work_idm() / static_torque(): the classic minimal-coordinate
//     route (platform coordinates (x, y, φ), actuated and passive angle rates
//     from the leg closures, Jacobian transpose of the actuator rates), used
//     to prove the reference;
//   * random consistent states.
//
// Robot (literals of the file): base revolutes P_i on a circle of radius 0.3
// at 90°, 210°, 330°; attachment points b_i (platform frame) at radius 0.05,
// same angles; every joint a revolute about z; the platform is a spatial body
// with p its centre of mass; gravity (0, 0, −g0) is out of the plane and is
// carried by the joints.
//
// Conventions (docs/kernel-api.md, header generated/rrr3/rrr3_idm.hpp):
//   s   = [p1.x, a1.x, p2.x, a2.x, p3.x, a3.x, platform.p (3), platform.R (9, row-major)]
//   ṡ   = [ẋ of the six bars (3 each), platform.v (3), platform.ω (3, world)]
//   s̈   = [ẍ of the six bars, platform.a (3), platform.α (3)]
// z components (and R outside its 2×2 block, ω_x, ω_y) are written as the
// structural values (0, or the identity entries of R). Γ = (τ_p1, τ_p2, τ_p3)
// about +z, right-hand rule.
//
// Angles: q_i = absolute angle of p_i (actuated joint, relative to the base);
// ψ_i = absolute angle of a_i; elbow rate ψ̇_i − q̇_i, tip rate φ̇ − ψ̇_i.
#pragma once

#include "rrr3_orthoglide_util.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <Eigen/LU>        // fixed-size 3x3 inverse / determinant

#include <array>
#include <cmath>
#include <random>

namespace kedyn_physics {
namespace rrr3 {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat2 = Eigen::Matrix2d;
using Mat3 = Eigen::Matrix3d;
using Mat23 = Eigen::Matrix<double, 2, 3>;
using Row3 = Eigen::Matrix<double, 1, 3>;
using common::sign0;
using common::uniform;
using common::diff8;
using common::central_diff8;

inline constexpr int n_state = 30;
inline constexpr int n_rate = 24;
inline constexpr int n_actuators = 3;
inline constexpr int n_params = 12;

// Offsets (file order: p1, a1, p2, a2, p3, a3, then the platform).
inline constexpr int off_p(int leg) { return 6 * leg; }      // proximal bar x (and ẋ, ẍ)
inline constexpr int off_a(int leg) { return 6 * leg + 3; }  // distal bar x
inline constexpr int off_pos = 18;                            // platform.p (s), platform.v (ṡ), a (s̈)
inline constexpr int off_R = 21;                              // platform.R (s)
inline constexpr int off_omega = 21;                          // platform.ω (ṡ), α (s̈)

// Base points P_i and attachment points b_i (platform frame): literals of the file.
inline constexpr double base_pt[3][2] = {
    {0.0, 0.30}, {-0.259807621135332, -0.15}, {0.259807621135332, -0.15}};
inline constexpr double attach_pt[3][2] = {
    {0.0, 0.05}, {-0.0433012701892219, -0.025}, {0.0433012701892219, -0.025}};

inline constexpr double platform_radius = 0.05;  // |b_i|

inline Vec2 base(int i) { return Vec2(base_pt[i][0], base_pt[i][1]); }
inline Vec2 attach(int i) { return Vec2(attach_pt[i][0], attach_pt[i][1]); }
inline Vec2 perp(const Vec2& u) { return Vec2(-u.y(), u.x()); }  // z × u
inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
inline Mat2 rot2(double phi) {
  Mat2 R;
  R << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
  return R;
}

// ---------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------
struct RRR3Params {
  double g0 = 9.81;
  double lp = 0.20;
  double la = 0.20;
  double mp = 0.40;
  double ma = 0.25;
  double mP = 0.50;
  double IP = 1.5e-3;
  double Irot = 2.0e-4;
  double fv = 0.02;
  double fc = 0.03;
  double fe = 0.002;
  double ft = 0.002;

  // Central inertias about z of the bars (inertia: {perp: m*l^2/12}).
  double Ip() const { return mp * lp * lp / 12.0; }
  double Ia() const { return ma * la * la / 12.0; }

  // The C ABI's params array, file order.
  void to_array(double out[n_params]) const {
    out[0] = g0; out[1] = lp; out[2] = la; out[3] = mp; out[4] = ma; out[5] = mP;
    out[6] = IP; out[7] = Irot; out[8] = fv; out[9] = fc; out[10] = fe; out[11] = ft;
  }
  static RRR3Params from_array(const double in[n_params]) {
    RRR3Params p;
    p.g0 = in[0]; p.lp = in[1]; p.la = in[2]; p.mp = in[3]; p.ma = in[4]; p.mP = in[5];
    p.IP = in[6]; p.Irot = in[7]; p.fv = in[8]; p.fc = in[9]; p.fe = in[10]; p.ft = in[11];
    return p;
  }
  RRR3Params without_friction() const {
    RRR3Params p = *this;
    p.fv = p.fc = p.fe = p.ft = 0.0;
    return p;
  }
  RRR3Params without_rotor() const {
    RRR3Params p = *this;
    p.Irot = 0.0;
    return p;
  }
};

// Copy into any struct with the same field names (the kernel's Params).
template <class KP>
void assign_params(KP& kp, const RRR3Params& p) {
  kp.g0 = p.g0; kp.lp = p.lp; kp.la = p.la; kp.mp = p.mp; kp.ma = p.ma; kp.mP = p.mP;
  kp.IP = p.IP; kp.Irot = p.Irot; kp.fv = p.fv; kp.fc = p.fc; kp.fe = p.fe; kp.ft = p.ft;
}

// The robot file's gravity (0, 0, −g0): out of the plane of motion.
inline Vec3 file_gravity(const RRR3Params& p) { return Vec3(0.0, 0.0, -p.g0); }

// ---------------------------------------------------------------------------
// Inverse kinematics
// ---------------------------------------------------------------------------
struct RRR3State {
  std::array<double, n_state> s{};
  std::array<double, n_rate> sd{};
  std::array<double, n_rate> sdd{};
  // Platform motion: centre of mass p, rotation angle φ about z and derivatives.
  Vec2 p = Vec2::Zero(), v = Vec2::Zero(), a = Vec2::Zero();
  double phi = 0, w = 0, wd = 0;
  // Joint angles and rates.
  double q[3] = {0, 0, 0}, qd[3] = {0, 0, 0}, qdd[3] = {0, 0, 0};
  double psi[3] = {0, 0, 0}, psid[3] = {0, 0, 0}, psidd[3] = {0, 0, 0};
  // Leg tips B_i = p + R b_i.
  Vec2 B[3], Bd[3], Bdd[3];
  // |sin(ψ_i − q_i)|: distance from the leg (serial) singularity.
  double leg_cond[3] = {0, 0, 0};
  // |det| of the 3×3 matrix whose unit-norm columns are the wrenches
  // (x_a_i, (r_i × x_a_i)_z / ρ) of the distal bars, ρ = 0.05 m the platform
  // radius: distance from the parallel singularity (the three distal lines
  // concurrent or parallel).
  double platform_cond = 0;
};

// Elbow side of leg i w.r.t. z × (B_i − P_i): +1 = left of the base→tip line
// (the same for the three legs keeps the robot's 120° symmetry).
inline constexpr double default_branch[3] = {+1.0, +1.0, +1.0};

// Returns false if a tip is out of reach.
inline bool inverse_kinematics(const Vec2& p, const Vec2& v, const Vec2& a, double phi, double w,
                               double wd, const RRR3Params& prm, RRR3State& st,
                               const double branch[3] = default_branch) {
  st = RRR3State{};
  st.p = p; st.v = v; st.a = a; st.phi = phi; st.w = w; st.wd = wd;
  const double lp = prm.lp, la = prm.la;
  const Mat2 R = rot2(phi);
  Vec2 xa_all[3], r_all[3];
  for (int i = 0; i < 3; ++i) {
    const Vec2 r = R * attach(i);
    const Vec2 B = p + r;
    const Vec2 Bd = v + w * perp(r);
    const Vec2 Bdd = a + wd * perp(r) - w * w * r;
    st.B[i] = B; st.Bd[i] = Bd; st.Bdd[i] = Bdd;

    const Vec2 P = base(i);
    const Vec2 D = B - P;
    const double dist = D.norm();
    if (!(dist < lp + la) || !(dist > std::abs(la - lp))) return false;
    const double c = (lp * lp - la * la + dist * dist) / (2.0 * dist);
    const double h = std::sqrt(std::max(lp * lp - c * c, 0.0));
    const Vec2 u = D / dist;
    const Vec2 A = P + c * u + branch[i] * h * perp(u);
    const Vec2 xp = (A - P).normalized();
    const Vec2 xa = (B - A).normalized();
    const Vec2 yp = perp(xp), ya = perp(xa);

    // [lp yp, la ya] [q̇; ψ̇] = Ḃ by Cramer's rule.
    const double det = lp * la * cross2(yp, ya);
    auto solve = [&](const Vec2& rhs, double& wp, double& wa) {
      wp = la * cross2(rhs, ya) / det;
      wa = lp * cross2(yp, rhs) / det;
    };
    double wp, wa, wpd, wad;
    solve(Bd, wp, wa);
    solve(Bdd + lp * wp * wp * xp + la * wa * wa * xa, wpd, wad);

    const Vec2 xpd = wp * yp, xad = wa * ya;
    const Vec2 xpdd = wpd * yp - wp * wp * xp;
    const Vec2 xadd = wad * ya - wa * wa * xa;
    const int op = off_p(i), oa = off_a(i);
    st.s[op] = xp.x(); st.s[op + 1] = xp.y(); st.s[op + 2] = 0.0;
    st.s[oa] = xa.x(); st.s[oa + 1] = xa.y(); st.s[oa + 2] = 0.0;
    st.sd[op] = xpd.x(); st.sd[op + 1] = xpd.y(); st.sd[op + 2] = 0.0;
    st.sd[oa] = xad.x(); st.sd[oa + 1] = xad.y(); st.sd[oa + 2] = 0.0;
    st.sdd[op] = xpdd.x(); st.sdd[op + 1] = xpdd.y(); st.sdd[op + 2] = 0.0;
    st.sdd[oa] = xadd.x(); st.sdd[oa + 1] = xadd.y(); st.sdd[oa + 2] = 0.0;

    st.q[i] = std::atan2(xp.y(), xp.x());
    st.psi[i] = std::atan2(xa.y(), xa.x());
    st.qd[i] = wp; st.qdd[i] = wpd;
    st.psid[i] = wa; st.psidd[i] = wad;
    st.leg_cond[i] = std::abs(cross2(xp, xa));
    xa_all[i] = xa;
    r_all[i] = r;
  }
  // Platform: p, R (rotation about z; the rest of R is the identity), v, ω, a, α.
  st.s[off_pos] = p.x(); st.s[off_pos + 1] = p.y(); st.s[off_pos + 2] = 0.0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      st.s[off_R + 3 * r + c] = (r < 2 && c < 2) ? R(r, c) : (r == c ? 1.0 : 0.0);
  st.sd[off_pos] = v.x(); st.sd[off_pos + 1] = v.y(); st.sd[off_pos + 2] = 0.0;
  st.sd[off_omega] = 0.0; st.sd[off_omega + 1] = 0.0; st.sd[off_omega + 2] = w;
  st.sdd[off_pos] = a.x(); st.sdd[off_pos + 1] = a.y(); st.sdd[off_pos + 2] = 0.0;
  st.sdd[off_omega] = 0.0; st.sdd[off_omega + 1] = 0.0; st.sdd[off_omega + 2] = wd;

  Mat3 Wr;
  for (int i = 0; i < 3; ++i) {
    Wr.col(i) = Vec3(xa_all[i].x(), xa_all[i].y(), cross2(r_all[i], xa_all[i]) / platform_radius).normalized();
  }
  st.platform_cond = std::abs(Wr.determinant());
  return true;
}

// ---------------------------------------------------------------------------
// Trajectory
// ---------------------------------------------------------------------------
// Platform centre of mass on a Lissajous curve around home, rotation angle φ
// sinusoidal; analytic derivatives.
struct PlatformTrajectory {
  double cx = 0.0, cy = 0.0, cphi = 0.0;
  double ax = 0.03, ay = 0.03, aphi = 0.25;  // m, m, rad
  double wx = 3.0, wy = 2.0, wphi = 2.5;     // rad/s
  double phx = 0.3, phy = 1.1, phphi = 0.7;

  void eval(double t, Vec2& p, Vec2& v, Vec2& a, double& phi, double& w, double& wd) const {
    const double sx = std::sin(wx * t + phx), cxs = std::cos(wx * t + phx);
    const double sy = std::sin(wy * t + phy), cys = std::cos(wy * t + phy);
    const double sf = std::sin(wphi * t + phphi), cf = std::cos(wphi * t + phphi);
    p = Vec2(cx + ax * sx, cy + ay * sy);
    v = Vec2(ax * wx * cxs, ay * wy * cys);
    a = Vec2(-ax * wx * wx * sx, -ay * wy * wy * sy);
    phi = cphi + aphi * sf;
    w = aphi * wphi * cf;
    wd = -aphi * wphi * wphi * sf;
  }
  bool state(double t, const RRR3Params& prm, RRR3State& st) const {
    Vec2 p, v, a;
    double phi, w, wd;
    eval(t, p, v, a, phi, w, wd);
    return inverse_kinematics(p, v, a, phi, w, wd, prm, st);
  }
  double period() const { return 2.0 * common::pi / std::min({wx, wy, wphi}); }
  PlatformTrajectory scaled_speed(double k) const {
    PlatformTrajectory l = *this;
    l.wx *= k; l.wy *= k; l.wphi *= k;
    return l;
  }
};

// ---------------------------------------------------------------------------
// Energies and dissipation, from body positions and velocities (angles)
// ---------------------------------------------------------------------------
struct BodyMotion {
  Vec2 S_p[3], S_a[3], v_p[3], v_a[3];
};

inline BodyMotion body_motion(const RRR3State& st, const RRR3Params& p) {
  BodyMotion b;
  for (int i = 0; i < 3; ++i) {
    const Vec2 P = base(i);
    const Vec2 up(std::cos(st.q[i]), std::sin(st.q[i]));
    const Vec2 ua(std::cos(st.psi[i]), std::sin(st.psi[i]));
    b.S_p[i] = P + 0.5 * p.lp * up;
    b.S_a[i] = P + p.lp * up + 0.5 * p.la * ua;
    b.v_p[i] = 0.5 * p.lp * st.qd[i] * perp(up);
    b.v_a[i] = p.lp * st.qd[i] * perp(up) + 0.5 * p.la * st.psid[i] * perp(ua);
  }
  return b;
}

inline double kinetic_energy(const RRR3State& st, const RRR3Params& p) {
  const BodyMotion b = body_motion(st, p);
  // Platform: ½ m v² + ½ ω_bᵀ I_body ω_b, ω_b = Rᵀ ω (body frame), I_body = IP·I₃.
  Mat3 R = Mat3::Identity();
  R.topLeftCorner<2, 2>() = rot2(st.phi);
  const Vec3 wb = R.transpose() * Vec3(0.0, 0.0, st.w);
  const Mat3 Ibody = p.IP * Mat3::Identity();
  double T = 0.5 * p.mP * st.v.squaredNorm() + 0.5 * wb.dot(Ibody * wb);
  for (int i = 0; i < 3; ++i) {
    T += 0.5 * p.mp * b.v_p[i].squaredNorm() + 0.5 * p.Ip() * st.qd[i] * st.qd[i];
    T += 0.5 * p.ma * b.v_a[i].squaredNorm() + 0.5 * p.Ia() * st.psid[i] * st.psid[i];
    T += 0.5 * p.Irot * st.qd[i] * st.qd[i];
  }
  return T;
}

// V = −Σ m g·S (all bodies in the plane z = 0). With the file's gravity
// (0, 0, −g0) it is identically 0: gravity does no work on a robot lying flat.
inline double potential_energy(const RRR3State& st, const RRR3Params& p, const Vec3& g) {
  const BodyMotion b = body_motion(st, p);
  auto lift = [](const Vec2& u) { return Vec3(u.x(), u.y(), 0.0); };
  double V = -p.mP * g.dot(lift(st.p));
  for (int i = 0; i < 3; ++i) V -= p.mp * g.dot(lift(b.S_p[i])) + p.ma * g.dot(lift(b.S_a[i]));
  return V;
}
inline double potential_energy(const RRR3State& st, const RRR3Params& p) {
  return potential_energy(st, p, file_gravity(p));
}

// Power dissipated by friction (>= 0): actuators (viscous + Coulomb on q̇),
// elbows (viscous fe on ψ̇ − q̇), tips (viscous ft on φ̇ − ψ̇).
inline double dissipated_power(const RRR3State& st, const RRR3Params& p) {
  double P = 0.0;
  for (int i = 0; i < 3; ++i) {
    P += p.fv * st.qd[i] * st.qd[i] + p.fc * std::abs(st.qd[i]);
    const double we = st.psid[i] - st.qd[i];
    P += p.fe * we * we;
    const double wt = st.w - st.psid[i];
    P += p.ft * wt * wt;
  }
  return P;
}

inline double input_power(const double gamma[3], const RRR3State& st) {
  return gamma[0] * st.qd[0] + gamma[1] * st.qd[1] + gamma[2] * st.qd[2];
}

// ---------------------------------------------------------------------------
// Reference implementation of the paper's method (docs/method.md)
// ---------------------------------------------------------------------------
// Spatial platform restricted by plane: z. The motion basis is
// Ẋ = (v_x, v_y, ω_z); out-of-plane rows are dropped. Only in-plane entries
// of s, ṡ, s̈ are read (and R's 2×2 block, ω_z, α_z).
// Status as in docs/kernel-api.md: 0 ok, 1 leg singular, 2 platform singular (gamma = 0).
inline constexpr double reference_threshold = 1e-9;

// General gravity vector (the oracle's self test also uses in-plane gravity).
// wrench: what the environment applies to the platform (world frame: f_x,
// f_y, f_z, then the moment m_x, m_y, m_z about p; plane: only f_x, f_y, m_z
// are read), or nullptr for none.
inline int reference_idm(const double* s, const double* sd, const double* sdd, const RRR3Params& p,
                         const Vec3& g, double* gamma, const double* wrench = nullptr) noexcept {
  const Vec3 z(0.0, 0.0, 1.0);
  const double lp = p.lp, la = p.la;
  const double Ip = p.mp * lp * lp / 12.0, Ia = p.ma * la * la / 12.0;

  // Platform (plane: only R's 2×2 block, a_x, a_y, ω_z, α_z).
  const double R00 = s[off_R + 0], R01 = s[off_R + 1], R10 = s[off_R + 3], R11 = s[off_R + 4];
  const Vec3 wP(0.0, 0.0, sd[off_omega + 2]);
  const Vec3 aP(sdd[off_pos], sdd[off_pos + 1], 0.0);
  const Vec3 alP(0.0, 0.0, sdd[off_omega + 2]);
  // I_w = R I_body Rᵀ = IP·I₃ for the file's isotropic platform inertia.
  const Mat3 IwP = p.IP * Mat3::Identity();

  Vec3 b = Vec3::Zero();          // rows (f_x, f_y, m_z) of Σ C_iᵀ w_i + W_platform without Γ
  Mat3 A = Mat3::Zero();          // coefficient of Γ
  Vec3 tau_platform_tip = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    const int op = off_p(i), oa = off_a(i);
    const Vec3 xp(s[op], s[op + 1], 0.0), xa(s[oa], s[oa + 1], 0.0);
    const Vec3 xpd(sd[op], sd[op + 1], 0.0), xad(sd[oa], sd[oa + 1], 0.0);
    const Vec3 xpdd(sdd[op], sdd[op + 1], 0.0), xadd(sdd[oa], sdd[oa + 1], 0.0);

    // Element kinematics (eq. 11-15): ω = x × ẋ, ω̇ = x × ẍ.
    const Vec3 wp = xp.cross(xpd), wpd = xp.cross(xpdd);
    const Vec3 wa = xa.cross(xad), wad = xa.cross(xadd);

    // Centre-of-mass accelerations (27-33): input parts, c = l/2.
    const Vec3 Sp_dd = 0.5 * lp * xpdd;
    const Vec3 Sa_dd = lp * xpdd + 0.5 * la * xadd;

    // Forces (Table 2): gravity + Newton-Euler inertia, axisymmetric bars.
    const Vec3 f_p = p.mp * (g - Sp_dd);
    const Vec3 f_a = p.ma * (g - Sa_dd);
    const Vec3 tau_p = -(Ip * (wpd - xp * xp.dot(wpd)) + wp.cross(Ip * (wp - xp * xp.dot(wp))));
    const Vec3 tau_a = -(Ia * (wad - xa * xa.dot(wad)) + wa.cross(Ia * (wa - xa * xa.dot(wa))));

    // Joints: actuator on p (rotor inertia, viscous, Coulomb; Γ apart), elbow
    // friction on ψ̇ − q̇, tip friction on ω_P − ω_a; equal and opposite.
    const double qd = z.dot(wp), qdd = z.dot(wpd);
    const double qe = z.dot(wa - wp);
    const double qt = z.dot(wP - wa);
    const Vec3 tp = tau_p + (-p.Irot * qdd - p.fv * qd - p.fc * sign0(qd) + p.fe * qe) * z;
    const Vec3 ta = tau_a - p.fe * qe * z + p.ft * qt * z;
    tau_platform_tip -= p.ft * qt * z;

    // Dynamic coordinates (52-53): F_ẋ = Σ (∂Ṡ/∂ẋ)ᵀ f + τ × x.
    const Vec3 F_xp = 0.5 * lp * f_p + tp.cross(xp) + lp * f_a;
    const Vec3 F_xa = 0.5 * la * f_a + ta.cross(xa);

    // Motion constraint by projection on x_a (39-43): u = q̇, g = lp y_p, κ = x_a·g.
    const Vec3 yp = z.cross(xp);
    const Vec3 gdir = lp * yp;
    const double kappa = xa.dot(gdir);
    if (!(std::abs(kappa) >= reference_threshold * gdir.norm())) {
      gamma[0] = gamma[1] = gamma[2] = 0.0;
      return 1;
    }
    // F_u = yp·F_xp + Γ_i (yp·yp): the actuator torque Γ z on p gives Γ z × x_p = Γ y_p.
    const Vec3 w_leg = xa * ((yp.dot(F_xp) - gdir.dot(F_xa) / la) / kappa) + F_xa / la;
    const Vec3 w_gam = xa * (yp.squaredNorm() / kappa);

    // Leg tip r = R b (in-plane), C_iᵀ w = (w, r × w), plane rows (x, y, z-moment).
    const Vec3 r(R00 * attach_pt[i][0] + R01 * attach_pt[i][1],
                 R10 * attach_pt[i][0] + R11 * attach_pt[i][1], 0.0);
    b += Vec3(w_leg.x(), w_leg.y(), r.cross(w_leg).z());
    A.col(i) = Vec3(w_gam.x(), w_gam.y(), r.cross(w_gam).z());
  }
  // Platform (docs/method.md): W = (m (g − a), −(I_w α + ω × I_w ω) + tip friction torques).
  const Vec3 fP = p.mP * (g - aP);
  const Vec3 tP = -(IwP * alP + wP.cross(IwP * wP)) + tau_platform_tip;
  b += Vec3(fP.x(), fP.y(), tP.z());
  if (wrench != nullptr) b += Vec3(wrench[0], wrench[1], wrench[5]);  // the environment's wrench

  // Solve (58-59): A Γ + b = 0, 3×3.
  const double det_unit = A.determinant() / (A.col(0).norm() * A.col(1).norm() * A.col(2).norm());
  if (!(std::abs(det_unit) >= reference_threshold)) {
    gamma[0] = gamma[1] = gamma[2] = 0.0;
    return 2;
  }
  const Vec3 G = -(A.inverse() * b);
  gamma[0] = G(0); gamma[1] = G(1); gamma[2] = G(2);
  return 0;
}

// The robot file's gravity (0, 0, −g0).
inline int reference_idm(const double* s, const double* sd, const double* sdd, const RRR3Params& p,
                         double* gamma, const double* wrench = nullptr) noexcept {
  return reference_idm(s, sd, sdd, p, file_gravity(p), gamma, wrench);
}

// ---------------------------------------------------------------------------
// Minimal-coordinate route: Jacobians on X = (x, y, φ) and virtual work
// ---------------------------------------------------------------------------
// Leg closure P + lp u(q) + la u(ψ) = p + R(φ) b, differentiated:
//   lp t(q) q̇ + la t(ψ) ψ̇ = v + φ̇ z × r,   t(·) = z × u(·),
// solved for (q̇, ψ̇) as rows Jq_i, Jψ_i (1×3) acting on Ẋ = (v_x, v_y, φ̇).
struct RRR3Jacobians {
  Mat3 Jq;                 // q̇ = Jq Ẋ (actuator rates)
  Mat3 Jpsi;               // ψ̇ = Jpsi Ẋ
  Mat23 JSp[3], JSa[3];    // centre-of-mass velocities of the bars
};

inline RRR3Jacobians rrr3_jacobians(const RRR3State& st, const RRR3Params& p) {
  RRR3Jacobians J;
  const Mat2 R = rot2(st.phi);
  for (int i = 0; i < 3; ++i) {
    const Vec2 tp(-std::sin(st.q[i]), std::cos(st.q[i]));
    const Vec2 ta(-std::sin(st.psi[i]), std::cos(st.psi[i]));
    const Vec2 r = R * attach(i);
    Mat23 Mb;  // Ḃ_i = Mb Ẋ
    Mb << 1.0, 0.0, -r.y(), 0.0, 1.0, r.x();
    Mat2 M;
    M.col(0) = p.lp * tp;
    M.col(1) = p.la * ta;
    const Mat23 rates = M.inverse() * Mb;
    J.Jq.row(i) = rates.row(0);
    J.Jpsi.row(i) = rates.row(1);
    J.JSp[i] = 0.5 * p.lp * tp * rates.row(0);
    J.JSa[i] = p.lp * tp * rates.row(0) + 0.5 * p.la * ta * rates.row(1);
  }
  return J;
}

// Γ = −Jq⁻ᵀ Σ J_Sᵀ m g at rest (g in the plane; its z component does no work).
inline Vec3 static_torque(const RRR3State& st, const RRR3Params& p, const Vec3& g3) {
  const RRR3Jacobians J = rrr3_jacobians(st, p);
  const Vec2 g = g3.head<2>();
  Vec3 Q = Vec3::Zero();
  Q.head<2>() -= p.mP * g;
  for (int i = 0; i < 3; ++i) Q -= p.mp * J.JSp[i].transpose() * g + p.ma * J.JSa[i].transpose() * g;
  return J.Jq.transpose().inverse() * Q;
}

// Full inverse dynamics by virtual work on X with body accelerations from the
// angles: Jqᵀ Γ = Σ_bodies [J_Sᵀ m (S̈ − g) + I θ̈ ∂θ̇/∂Ẋ] + Jqᵀ (Irot q̈ + fv q̇ + fc sign q̇)
//                + Σ_joints f q̇_rel ∂q̇_rel/∂Ẋ.
inline Vec3 virtual_work_idm(const RRR3State& st, const RRR3Params& p, const Vec3& g3) {
  const RRR3Jacobians J = rrr3_jacobians(st, p);
  const Vec2 g = g3.head<2>();
  const Row3 e_phi(0.0, 0.0, 1.0);
  Vec3 Q = Vec3::Zero();
  Q.head<2>() += p.mP * (st.a - g);
  Q += p.IP * st.wd * e_phi.transpose();
  for (int i = 0; i < 3; ++i) {
    const Vec2 up(std::cos(st.q[i]), std::sin(st.q[i])), tp = perp(up);
    const Vec2 ua(std::cos(st.psi[i]), std::sin(st.psi[i])), ta = perp(ua);
    const Vec2 accP = st.qdd[i] * tp - st.qd[i] * st.qd[i] * up;  // of the unit vector
    const Vec2 accA = st.psidd[i] * ta - st.psid[i] * st.psid[i] * ua;
    const Vec2 Sp_dd = 0.5 * p.lp * accP;
    const Vec2 Sa_dd = p.lp * accP + 0.5 * p.la * accA;
    const Row3 Jq = J.Jq.row(i), Jpsi = J.Jpsi.row(i);
    Q += J.JSp[i].transpose() * (p.mp * (Sp_dd - g));
    Q += J.JSa[i].transpose() * (p.ma * (Sa_dd - g));
    Q += (p.Ip() * st.qdd[i]) * Jq.transpose() + (p.Ia() * st.psidd[i]) * Jpsi.transpose();
    Q += (p.Irot * st.qdd[i] + p.fv * st.qd[i] + p.fc * sign0(st.qd[i])) * Jq.transpose();
    Q += p.fe * (st.psid[i] - st.qd[i]) * (Jpsi - Jq).transpose();   // elbow
    Q += p.ft * (st.w - st.psid[i]) * (e_phi - Jpsi).transpose();    // tip
  }
  return J.Jq.transpose().inverse() * Q;
}

// ---------------------------------------------------------------------------
// Deterministic helpers
// ---------------------------------------------------------------------------
// Parameters scaled each by a factor in [1 − r, 1 + r].
inline RRR3Params perturbed_params(std::mt19937& rng, double r = 0.3,
                                   const RRR3Params& base_p = RRR3Params{}) {
  double a[n_params];
  base_p.to_array(a);
  for (double& v : a) v *= uniform(rng, 1.0 - r, 1.0 + r);
  return RRR3Params::from_array(a);
}

// A random consistent state: p in a box around home, |φ| <= 0.3 rad, well
// away from both singularities, random v, ω (|ω| <= 5 vmax rad/s), a, α.
inline bool random_state(std::mt19937& rng, const RRR3Params& prm, RRR3State& st,
                         double vmax = 1.0, double amax = 10.0, double min_leg = 0.15,
                         double min_platform = 0.3) {
  for (int attempt = 0; attempt < 100000; ++attempt) {
    const Vec2 p(uniform(rng, -0.05, 0.05), uniform(rng, -0.05, 0.05));
    const double phi = uniform(rng, -0.3, 0.3);
    const Vec2 v(uniform(rng, -vmax, vmax), uniform(rng, -vmax, vmax));
    const double w = uniform(rng, -5.0 * vmax, 5.0 * vmax);
    const Vec2 a(uniform(rng, -amax, amax), uniform(rng, -amax, amax));
    const double wd = uniform(rng, -5.0 * amax, 5.0 * amax);
    if (!inverse_kinematics(p, v, a, phi, w, wd, prm, st)) continue;
    if (st.leg_cond[0] < min_leg || st.leg_cond[1] < min_leg || st.leg_cond[2] < min_leg ||
        st.platform_cond < min_platform)
      continue;
    return true;
  }
  return false;
}

}  // namespace rrr3
}  // namespace kedyn_physics
