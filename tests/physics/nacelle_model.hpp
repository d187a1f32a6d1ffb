// Independent physics model of the nacelle robots (docs/robot-file.md, "The nacelle"; robots/h4.yaml,
// robots/quattro.yaml): four Delta-like legs (actuated revolute arm p_i,
// forearm rod a_i with spherical ends) on an articulated nacelle of two
// translating parts joined by one (H4) or two parallel (Quattro) links that
// turn about z, with a tool rotor geared to the links at ratio k.
//
// This header is an ORACLE for the generated kernels: it shares no code with
// the generator and it does not follow the method's projection of the leg
// closures. It contains
//   * Desc: one robot's full description (every parameter of the robot file
//     with its default, and the file's literals), h4_desc() and
//     quattro_desc(); to_array() writes the parameters in the robot file's
//     order (the C ABI's params array);
//   * inverse kinematics from the pose (p, ψ), x = (cos ψ, sin ψ, 0), and its
//     first and second time derivatives: the arm angles in closed form
//     (a cos q + b sin q = K, branch of `home: branches:`), rates and
//     accelerations analytic (chain rule on the closure |B − A(q)|² = la²),
//     written into the kernel's arrays;
//   * kinetic and potential energy and the friction power from the bodies'
//     positions and velocities (angles, cos/sin, rod end points);
//   * reference_idm() (reference_balance() without the solve): Kane's equations in the minimal task coordinates
//     X = (p, ψ): J_qᵀ Γ = Σ_bodies [G_bᵀ m (S̈ − g) + H_bᵀ (I ω̇ + ω × I ω)]
//     + friction − W, with the partial velocities G_b = ∂Ṡ/∂Ẋ,
//     H_b = ∂ω/∂Ẋ and J_q = ∂q/∂Ẋ (q̇ = J_q Ẋ), solved by a 4×4 LU;
//   * small deterministic helpers (uniform numbers, random consistent
//     states near home, trajectories, 8th-order central differences).
//
// Conventions (generated <robot>_idm.hpp): s = [p1.x, a1.x, …, p4.x, a4.x,
// platform.p, platform.x] (3 each), ṡ and s̈ the same layout (ẋ, v, ẋ_nacelle;
// ẍ, a, ẍ_nacelle). Γ = torques of p1..p4 about their normalised joint axes
// z_i (right-hand rule). Arm angle q_i: x_p = cos q u_i + sin q w_i with
// u_i = z_i × e_z (radially outwards), w_i = z_i × u_i (= −e_z); q > 0 lowers
// the arm. Branch b_i = sign(z_i·((B − P) × x_p)) (docs/robot-file.md, "home");
// −1 is the Delta's "arms outward" (q = atan2(cb, ca) − acos(K/r)).
// Nacelle twist Ẋ = (v, θ̇), θ̇ = ψ̇ = z·(x × ẋ); wrench W = (f at p, moment
// about z), power W·Ẋ.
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
namespace nacelle {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;
using Mat34 = Eigen::Matrix<double, 3, 4>;

inline constexpr int n_legs = 4;
inline constexpr int n_actuators = 4;
inline constexpr int n_state = 30;
inline constexpr int n_rate = 30;
inline constexpr int n_xdd = 6;
inline constexpr int off_p = 24;  // platform.p / platform.v / a
inline constexpr int off_x = 27;  // platform.x / platform.x_dot / x_ddot
inline constexpr double pi = 3.14159265358979323846;
inline constexpr double threshold = 1e-9;  // documented status thresholds

inline int off_arm(int i) { return 6 * i; }
inline int off_rod(int i) { return 6 * i + 3; }

inline double sign0(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

// ---------------------------------------------------------------------------
// Description
// ---------------------------------------------------------------------------
struct Desc {
  const char* name = "";
  bool quattro = false;  // the quattro file: parameters mc2 and kt, two links

  // Parameters (robot file names). h4 has no mc2 / kt (one link, ratio 1).
  double g0 = 9.81, lp = 0.30, la = 0.80, Ln = 0.12, mp = 0.45, ma = 0.20, mpart = 0.25;
  double mc = 0.15, mc2 = 0.0, It = 2.0e-4, kt = 1.0, Irot = 6.0e-4;
  double fv = 0.03, fc = 0.08, fs = 0.001, fn = 0.002, fcn = 0.005;

  // Literals of the file.
  int n_links = 1;
  Vec3 link2_offset = Vec3::Zero();  // o_2 (world); o_1 = 0
  double com_p_frac = 0.4;           // arm part: com 0.4*lp
  double com_a_frac = 0.5;           // rod: com la/2
  Vec3 base[n_legs];
  Vec3 axis_raw[n_legs];
  Vec3 attach[n_legs];               // b_i (world), from the part's joint of link 1
  int part[n_legs] = {1, 1, -1, -1}; // σ: right +1, left −1
  int branch[n_legs] = {-1, -1, -1, -1};
  Vec3 home_p = Vec3(0.0, 0.0, -0.70);
  double home_psi = pi / 4.0;

  int n_params() const { return quattro ? 17 : 15; }
  void to_array(double* a) const {
    int k = 0;
    a[k++] = g0; a[k++] = lp; a[k++] = la; a[k++] = Ln; a[k++] = mp; a[k++] = ma; a[k++] = mpart;
    a[k++] = mc;
    if (quattro) a[k++] = mc2;
    a[k++] = It;
    if (quattro) a[k++] = kt;
    a[k++] = Irot; a[k++] = fv; a[k++] = fc; a[k++] = fs; a[k++] = fn; a[k++] = fcn;
  }
  // Pointers to the parameters in file order (for perturbations).
  int param_ptrs(double** q) {
    int k = 0;
    q[k++] = &g0; q[k++] = &lp; q[k++] = &la; q[k++] = &Ln; q[k++] = &mp; q[k++] = &ma; q[k++] = &mpart;
    q[k++] = &mc;
    if (quattro) q[k++] = &mc2;
    q[k++] = &It;
    if (quattro) q[k++] = &kt;
    q[k++] = &Irot; q[k++] = &fv; q[k++] = &fc; q[k++] = &fs; q[k++] = &fn; q[k++] = &fcn;
    return k;
  }
  Desc without_friction() const {
    Desc d = *this;
    d.fv = d.fc = d.fs = d.fn = d.fcn = 0.0;
    return d;
  }
  Desc without_rotor() const {
    Desc d = *this;
    d.Irot = 0.0;
    return d;
  }

  Vec3 axis(int i) const { return axis_raw[i].normalized(); }
  Vec3 radial(int i) const { return axis(i).cross(Vec3::UnitZ()).normalized(); }
  Vec3 down_dir(int i) const { return axis(i).cross(radial(i)); }
  double Ip() const { return mp * lp * lp / 12.0; }
  double Ia() const { return ma * la * la / 12.0; }
  double link_mass() const { return mc + (n_links > 1 ? mc2 : 0.0); }
  // Σ I_j (links, mc*Ln^2/12 and mc2*Ln^2/12) + k² I_t (the geared tool).
  double rot_inertia() const {
    double I = mc * Ln * Ln / 12.0;
    if (n_links > 1) I += mc2 * Ln * Ln / 12.0;
    const double k = quattro ? kt : 1.0;
    return I + k * k * It;
  }
  double tool_ratio() const { return quattro ? kt : 1.0; }
  double total_mass() const { return 4.0 * (mp + ma) + 2.0 * mpart + link_mass(); }
};

inline void set_legs(Desc& d) {
  const double rb = 0.275, ra = 0.06;
  d.base[0] = Vec3(rb, 0, 0);  d.axis_raw[0] = Vec3(0, 1, 0);  d.attach[0] = Vec3(ra, 0, 0);
  d.base[1] = Vec3(0, rb, 0);  d.axis_raw[1] = Vec3(-1, 0, 0); d.attach[1] = Vec3(0, ra, 0);
  d.base[2] = Vec3(-rb, 0, 0); d.axis_raw[2] = Vec3(0, -1, 0); d.attach[2] = Vec3(-ra, 0, 0);
  d.base[3] = Vec3(0, -rb, 0); d.axis_raw[3] = Vec3(1, 0, 0);  d.attach[3] = Vec3(0, -ra, 0);
  d.part[0] = d.part[1] = 1;   // right
  d.part[2] = d.part[3] = -1;  // left
  for (int& b : d.branch) b = -1;
  d.home_p = Vec3(0.0, 0.0, -0.70);
  d.home_psi = std::atan2(0.707106781186548, 0.707106781186548);
}

// robots/h4.yaml
inline Desc h4_desc() {
  Desc d;
  d.name = "h4";
  d.quattro = false;
  d.g0 = 9.81; d.lp = 0.30; d.la = 0.80; d.Ln = 0.12; d.mp = 0.45; d.ma = 0.20; d.mpart = 0.25;
  d.mc = 0.15; d.mc2 = 0.0; d.It = 2.0e-4; d.kt = 1.0; d.Irot = 6.0e-4;
  d.fv = 0.03; d.fc = 0.08; d.fs = 0.001; d.fn = 0.002; d.fcn = 0.005;
  d.n_links = 1;
  set_legs(d);
  return d;
}

// robots/quattro.yaml
inline Desc quattro_desc() {
  Desc d;
  d.name = "quattro";
  d.quattro = true;
  d.g0 = 9.81; d.lp = 0.30; d.la = 0.80; d.Ln = 0.12; d.mp = 0.45; d.ma = 0.20; d.mpart = 0.25;
  d.mc = 0.12; d.mc2 = 0.10; d.It = 2.0e-4; d.kt = 4.0; d.Irot = 6.0e-4;
  d.fv = 0.03; d.fc = 0.08; d.fs = 0.001; d.fn = 0.002; d.fcn = 0.005;
  d.n_links = 2;
  d.link2_offset = Vec3(0.0, 0.05, 0.0);
  set_legs(d);
  return d;
}

// The two robots as types whose default construction is the robot file's
// description (for tables that write `Params{}`).
struct H4Desc : Desc {
  H4Desc() : Desc(h4_desc()) {}
  explicit H4Desc(const Desc& d) : Desc(d) {}
};
struct QuattroDesc : Desc {
  QuattroDesc() : Desc(quattro_desc()) {}
  explicit QuattroDesc(const Desc& d) : Desc(d) {}
};

// ---------------------------------------------------------------------------
// Pose motion and inverse kinematics
// ---------------------------------------------------------------------------
struct PoseMotion {
  Vec3 p = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();
  double psi = 0.0, psid = 0.0, psidd = 0.0;
};

inline Vec3 dir_x(double psi) { return Vec3(std::cos(psi), std::sin(psi), 0.0); }
inline Vec3 dir_t(double psi) { return Vec3(-std::sin(psi), std::cos(psi), 0.0); }  // z × x

struct State {
  std::array<double, n_state> s{};
  std::array<double, n_rate> sd{};
  std::array<double, n_rate> sdd{};
  PoseMotion m;
  double q[n_legs] = {}, qd[n_legs] = {}, qdd[n_legs] = {};
  double leg_cond[n_legs] = {};  // |x_a · y_p| = |κ|/‖g‖
  double platform_cond = 0.0;    // |det| of A with unit-norm columns
  double min_cond() const {
    double c = platform_cond;
    for (double l : leg_cond) c = std::min(c, l);
    return c;
  }
};

template <class S>
void put3(S& a, int o, const Vec3& v) {
  for (int c = 0; c < 3; ++c) a[o + c] = v(c);
}
inline Vec3 load3(const double* a, int o) { return Vec3(a[o], a[o + 1], a[o + 2]); }

// Tip of leg i and its first two derivatives.
inline void tip_motion(const Desc& d, int i, const PoseMotion& m, Vec3& B, Vec3& Bd, Vec3& Bdd) {
  const double h = 0.5 * d.Ln * d.part[i];
  const Vec3 x = dir_x(m.psi), t = dir_t(m.psi);
  B = m.p + h * x + d.attach[i];
  Bd = m.v + h * m.psid * t;
  Bdd = m.a + h * (m.psidd * t - m.psid * m.psid * x);
}

// The documented platform measure from the rods' directions and the nacelle
// direction: A's column i is C_iᵀ x_a,i / κ_i = (x_a, σ (L/2) t·x_a) / κ_i;
// |det| of the columns scaled to unit norm.
inline double platform_measure(const Desc& d, const Vec3 xa[n_legs], const Vec3& t) {
  Mat4 C;
  for (int i = 0; i < n_legs; ++i) {
    Vec4 c;
    c << xa[i], 0.5 * d.Ln * d.part[i] * t.dot(xa[i]);
    C.col(i) = c.normalized();
  }
  return std::abs(C.determinant());
}

// Returns false if some tip is out of reach.
inline bool inverse_kinematics(const Desc& d, const PoseMotion& m, State& st) {
  st.m = m;
  const double lp = d.lp, la = d.la;
  Vec3 xa_all[n_legs];
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 z = d.axis(i), u = d.radial(i), w = d.down_dir(i);
    const Vec3 P = d.base[i];
    Vec3 B, Bd, Bdd;
    tip_motion(d, i, m, B, Bd, Bdd);
    const Vec3 D = B - P;
    const double ca = D.dot(u), cb = D.dot(w);
    const double K = (D.squaredNorm() + lp * lp - la * la) / (2.0 * lp);
    const double r = std::hypot(ca, cb);
    if (!(std::abs(K) < r)) return false;
    const double q = std::atan2(cb, ca) + d.branch[i] * std::acos(K / r);
    const Vec3 xp = std::cos(q) * u + std::sin(q) * w;
    const Vec3 yp = z.cross(xp);
    const Vec3 A = P + lp * xp;
    const Vec3 xa = (B - A).normalized();
    const double kap = xa.dot(yp);
    const double qd = xa.dot(Bd) / (lp * kap);
    const Vec3 Ad = lp * qd * yp;
    const Vec3 xad = (Bd - Ad) / la;
    const double qdd = (xa.dot(Bdd) + lp * qd * qd * xa.dot(xp) + la * xad.squaredNorm()) / (lp * kap);
    const Vec3 xpd = qd * yp;
    const Vec3 xpdd = qdd * yp - qd * qd * xp;
    const Vec3 xadd = (Bdd - lp * xpdd) / la;
    put3(st.s, off_arm(i), xp);
    put3(st.s, off_rod(i), xa);
    put3(st.sd, off_arm(i), xpd);
    put3(st.sd, off_rod(i), xad);
    put3(st.sdd, off_arm(i), xpdd);
    put3(st.sdd, off_rod(i), xadd);
    st.q[i] = q;
    st.qd[i] = qd;
    st.qdd[i] = qdd;
    st.leg_cond[i] = std::abs(kap);
    xa_all[i] = xa;
  }
  const Vec3 x = dir_x(m.psi), t = dir_t(m.psi);
  put3(st.s, off_p, m.p);
  put3(st.sd, off_p, m.v);
  put3(st.sdd, off_p, m.a);
  put3(st.s, off_x, x);
  put3(st.sd, off_x, m.psid * t);
  put3(st.sdd, off_x, m.psidd * t - m.psid * m.psid * x);
  st.platform_cond = platform_measure(d, xa_all, t);
  return true;
}

inline bool pose_state(const Desc& d, const Vec3& p, double psi, State& st) {
  PoseMotion m;
  m.p = p;
  m.psi = psi;
  return inverse_kinematics(d, m, st);
}

// ---------------------------------------------------------------------------
// Energies and dissipation from the bodies (angles, rod end points)
// ---------------------------------------------------------------------------
struct Energies {
  double T = 0.0, V = 0.0;
};

struct LegBodies {
  Vec3 Sp, vSp, wp, Sa, vSa, wa;
};

inline LegBodies leg_bodies(const Desc& d, const State& st, int i) {
  LegBodies b;
  const Vec3 z = d.axis(i), u = d.radial(i), w = d.down_dir(i);
  const double cq = std::cos(st.q[i]), sq = std::sin(st.q[i]);
  const Vec3 P = d.base[i];
  const Vec3 A = P + d.lp * (cq * u + sq * w);
  const Vec3 Ad = d.lp * st.qd[i] * (-sq * u + cq * w);
  Vec3 B, Bd, Bdd;
  tip_motion(d, i, st.m, B, Bd, Bdd);
  b.Sp = P + d.com_p_frac * (A - P);
  b.vSp = d.com_p_frac * Ad;
  b.wp = st.qd[i] * z;
  b.Sa = A + d.com_a_frac * (B - A);
  b.vSa = Ad + d.com_a_frac * (Bd - Ad);
  const Vec3 r = B - A, rd = Bd - Ad;
  b.wa = r.cross(rd) / r.squaredNorm();  // rod without spin
  return b;
}

inline Energies energies(const Desc& d, const State& st) {
  Energies e;
  const PoseMotion& m = st.m;
  const Vec3 x = dir_x(m.psi), t = dir_t(m.psi);
  const double h = 0.5 * d.Ln;
  // Parts (point masses at their joints), links (at p + o_j), tool rotor.
  const Vec3 JL = m.p - h * x, JR = m.p + h * x;
  const Vec3 vL = m.v - h * m.psid * t, vR = m.v + h * m.psid * t;
  e.T += 0.5 * d.mpart * (vL.squaredNorm() + vR.squaredNorm());
  e.V += d.mpart * d.g0 * (JL.z() + JR.z());
  e.T += 0.5 * d.mc * m.v.squaredNorm();
  e.V += d.mc * d.g0 * m.p.z();
  if (d.n_links > 1) {
    e.T += 0.5 * d.mc2 * m.v.squaredNorm();
    e.V += d.mc2 * d.g0 * (m.p + d.link2_offset).z();
  }
  e.T += 0.5 * d.rot_inertia() * m.psid * m.psid;
  for (int i = 0; i < n_legs; ++i) {
    const LegBodies b = leg_bodies(d, st, i);
    e.T += 0.5 * d.mp * b.vSp.squaredNorm() + 0.5 * (d.Ip() + d.Irot) * st.qd[i] * st.qd[i];
    e.T += 0.5 * d.ma * b.vSa.squaredNorm() + 0.5 * d.Ia() * b.wa.squaredNorm();
    e.V += d.g0 * (d.mp * b.Sp.z() + d.ma * b.Sa.z());
  }
  return e;
}

// Friction power (>= 0): actuators, elbows (ω_a − ω_p), tips (−ω_a: the part
// does not rotate), two revolutes per link (ψ̇).
inline double dissipated_power(const Desc& d, const State& st) {
  double P = 0.0;
  for (int i = 0; i < n_legs; ++i) {
    const LegBodies b = leg_bodies(d, st, i);
    P += d.fv * st.qd[i] * st.qd[i] + d.fc * std::abs(st.qd[i]);
    P += d.fs * (b.wa - b.wp).squaredNorm() + d.fs * b.wa.squaredNorm();
  }
  const double w = st.m.psid;
  P += 2.0 * d.n_links * (d.fn * w * w + d.fcn * std::abs(w));
  return P;
}

inline double input_power(const double* gamma, const State& st) {
  double P = 0.0;
  for (int i = 0; i < n_legs; ++i) P += gamma[i] * st.qd[i];
  return P;
}

// Power of the environment's wrench on the nacelle: f·v + m ψ̇.
inline double wrench_power(const double* w, const State& st) {
  return w[0] * st.m.v.x() + w[1] * st.m.v.y() + w[2] * st.m.v.z() + w[3] * st.m.psid;
}

// ---------------------------------------------------------------------------
// Reference inverse dynamics: Kane's equations in X = (p, ψ)
// ---------------------------------------------------------------------------
// Reads the kernel's arrays: per leg x_p, ẋ_p, ẍ_p, x_a (the arm angle's rates
// q̇ = z·(x_p × ẋ_p), q̈ = z·(x_p × ẍ_p)), and the nacelle's p-rates and x, ẋ, ẍ
// (ψ̇ = z·(x × ẋ), ψ̈ = z·(x × ẍ)). The rod's motion follows from its end
// points: r = la x_a, ṙ = Ḃ − Ȧ, r̈ = B̈ − Ä, ω_a = r × ṙ / la², ω̇_a = r × r̈ / la².
// wrench: (f at p, moment about z) applied by the environment, or nullptr.
// Returns 0, 1 (some |x_a·y_p| < threshold) or 2 (platform measure < threshold).
// reference_balance() gives J_q and the right-hand side Q of J_qᵀ Γ = Q (no
// solve; also at a platform singularity), reference_idm() solves it.
inline int reference_balance(const double* s, const double* sd, const double* sdd, const Desc& d, Mat4& Jq, Vec4& Q,
                             const double* wrench = nullptr) noexcept {
  const Vec3 g(0.0, 0.0, -d.g0);
  const Vec3 ez = Vec3::UnitZ();
  const double h = 0.5 * d.Ln;
  const Vec3 a = load3(sdd, off_p), v = load3(sd, off_p);
  Vec3 x = load3(s, off_x);
  x.z() = 0.0;
  x.normalize();
  const Vec3 t = ez.cross(x);
  const double psid = ez.dot(x.cross(load3(sd, off_x)));
  const double psidd = ez.dot(x.cross(load3(sdd, off_x)));

  Q = Vec4::Zero();  // J_qᵀ Γ; Jq: q̇ = Jq Ẋ
  Vec3 xa_all[n_legs];
  Vec3 yp_all[n_legs], Add_all[n_legs], xp_all[n_legs];
  double qd_all[n_legs], qdd_all[n_legs];
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 z = d.axis(i);
    const Vec3 xp = load3(s, off_arm(i));
    const Vec3 xa = load3(s, off_rod(i)).normalized();
    const Vec3 yp = z.cross(xp);
    const double kap = xa.dot(yp);
    if (!(std::abs(kap) >= threshold * yp.norm())) return 1;
    const double sg = d.part[i];
    Vec4 row;
    row << xa, sg * h * t.dot(xa);
    Jq.row(i) = row.transpose() / (d.lp * kap);
    xa_all[i] = xa;
    yp_all[i] = yp;
    xp_all[i] = xp;
    qd_all[i] = z.dot(xp.cross(load3(sd, off_arm(i))));
    qdd_all[i] = z.dot(xp.cross(load3(sdd, off_arm(i))));
    Add_all[i] = d.lp * (qdd_all[i] * yp - qd_all[i] * qd_all[i] * xp);
  }
  const int status = platform_measure(d, xa_all, t) >= threshold ? 0 : 2;

  for (int i = 0; i < n_legs; ++i) {
    const Vec3 z = d.axis(i);
    const double sg = d.part[i];
    const Vec3 xa = xa_all[i], yp = yp_all[i];
    const double qd = qd_all[i], qdd = qdd_all[i];
    const Eigen::RowVector4d Ji = Jq.row(i);
    // Tip: Ḃ = C_B Ẋ, C_B = [I₃, σ h t].
    Mat34 CB;
    CB.leftCols<3>() = Mat3::Identity();
    CB.col(3) = sg * h * t;
    const Vec3 Bd = v + sg * h * psid * t;
    const Vec3 Bdd = a + sg * h * (psidd * t - psid * psid * x);
    // Arm: Ṡ_p = c lp q̇ y_p, ω_p = q̇ z, I ω = I_p q̇ z (z ⟂ x_p), ω × I ω = 0.
    const Vec3 Ad = d.lp * qd * yp, Add = Add_all[i];
    const Vec3 Spdd = d.com_p_frac * Add;
    const double arm_q = d.mp * d.com_p_frac * d.lp * yp.dot(Spdd - g) + (d.Ip() + d.Irot) * qdd + d.fv * qd +
                         d.fc * sign0(qd);
    Q += Ji.transpose() * arm_q;
    // Rod: Ṡ_a = Ȧ + c (Ḃ − Ȧ); ω_a = r × (Ḃ − Ȧ)/la².
    const Mat34 dA = d.lp * yp * Ji;  // ∂Ȧ/∂Ẋ
    const Mat34 Ga = dA + d.com_a_frac * (CB - dA);
    const Vec3 r = d.la * xa;
    Mat3 rx;
    rx << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
    const Mat34 Ha = rx * (CB - dA) / (d.la * d.la);
    const Mat34 Hp = z * Ji;
    const Vec3 Sadd = Add + d.com_a_frac * (Bdd - Add);
    const Vec3 wa = r.cross(Bd - Ad) / (d.la * d.la);
    const Vec3 wad = r.cross(Bdd - Add) / (d.la * d.la);
    const Vec3 wp = qd * z;
    Q += Ga.transpose() * (d.ma * (Sadd - g));
    Q += Ha.transpose() * (d.Ia() * (wad - xa * xa.dot(wad)) + wa.cross(d.Ia() * (wa - xa * xa.dot(wa))));
    // Elbow (ω_a − ω_p) and tip (−ω_a) viscous friction.
    Q += d.fs * (Ha - Hp).transpose() * (wa - wp);
    Q += d.fs * Ha.transpose() * wa;
  }
  // Parts: S̈_σ = a + σ h (ψ̈ t − ψ̇² x), G = [I₃, σ h t].
  for (int sg = -1; sg <= 1; sg += 2) {
    const Vec3 Sdd = a + sg * h * (psidd * t - psid * psid * x);
    const Vec3 f = d.mpart * (Sdd - g);
    Q.head<3>() += f;
    Q(3) += sg * h * t.dot(f);
  }
  // Links (translate with p; turn at ψ̇) and the tool rotor (k ψ̇).
  Q.head<3>() += d.link_mass() * (a - g);
  Q(3) += d.rot_inertia() * psidd + 2.0 * d.n_links * (d.fn * psid + d.fcn * sign0(psid));
  if (wrench != nullptr) {
    Q.head<3>() -= Vec3(wrench[0], wrench[1], wrench[2]);
    Q(3) -= wrench[3];
  }
  return status;
}

inline int reference_idm(const double* s, const double* sd, const double* sdd, const Desc& d, double* gamma,
                         const double* wrench = nullptr) noexcept {
  Mat4 Jq;
  Vec4 Q;
  const int status = reference_balance(s, sd, sdd, d, Jq, Q, wrench);
  if (status != 0) {
    for (int k = 0; k < n_actuators; ++k) gamma[k] = 0.0;
    return status;
  }
  const Vec4 G = Jq.transpose().partialPivLu().solve(Q);
  for (int k = 0; k < n_actuators; ++k) gamma[k] = G(k);
  return 0;
}

inline int reference_idm_state(const State& st, const Desc& d, double* gamma, const double* w = nullptr) {
  return reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), d, gamma, w);
}

// The oracle's Γ from the pose motion directly.
inline int oracle_idm(const Desc& d, const PoseMotion& m, double* gamma, const double* w = nullptr) {
  State st;
  if (!inverse_kinematics(d, m, st)) return -1;
  return reference_idm_state(st, d, gamma, w);
}

// The joint-rate Jacobian q̇ = J Ẋ from the oracle's angles (rows: legs).
inline Mat4 joint_jacobian(const Desc& d, const State& st) {
  Mat4 J;
  const Vec3 t = dir_t(st.m.psi);
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 xp = load3(st.s.data(), off_arm(i)), xa = load3(st.s.data(), off_rod(i));
    const Vec3 yp = d.axis(i).cross(xp);
    Vec4 row;
    row << xa, 0.5 * d.Ln * d.part[i] * t.dot(xa);
    J.row(i) = row.transpose() / (d.lp * xa.dot(yp));
  }
  return J;
}

// ---------------------------------------------------------------------------
// Trajectories and helpers
// ---------------------------------------------------------------------------
inline double uniform(std::mt19937& rng, double lo, double hi) {
  const std::uint64_t a = rng(), b = rng();
  const double u = static_cast<double>(((a << 32) | b) >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

// A smooth 4-D Lissajous motion of (p, ψ) around home.
struct Lissajous4 {
  double c[4] = {0.0, 0.0, -0.70, pi / 4.0};
  double amp[4] = {0.08, 0.07, 0.06, 0.35};
  double w[4] = {3.0, 2.0, 4.0, 5.0};
  double ph[4] = {0.3, 1.1, 0.7, 0.2};
  PoseMotion eval(double t) const {
    double y[4], yd[4], ydd[4];
    for (int k = 0; k < 4; ++k) {
      const double sn = std::sin(w[k] * t + ph[k]), cs = std::cos(w[k] * t + ph[k]);
      y[k] = c[k] + amp[k] * sn;
      yd[k] = amp[k] * w[k] * cs;
      ydd[k] = -amp[k] * w[k] * w[k] * sn;
    }
    PoseMotion m;
    m.p = Vec3(y[0], y[1], y[2]);
    m.v = Vec3(yd[0], yd[1], yd[2]);
    m.a = Vec3(ydd[0], ydd[1], ydd[2]);
    m.psi = y[3];
    m.psid = yd[3];
    m.psidd = ydd[3];
    return m;
  }
  double period() const { return 2.0 * pi / std::min({w[0], w[1], w[2], w[3]}); }
  bool state(const Desc& d, double t, State& st) const { return inverse_kinematics(d, eval(t), st); }
};

// A random consistent state near home, away from both singularities.
inline bool random_state(std::mt19937& rng, const Desc& d, State& st, double vmax = 1.0, double amax = 10.0,
                         double min_cond = 0.02, double psi_range = 0.5) {
  for (int attempt = 0; attempt < 100000; ++attempt) {
    PoseMotion m;
    m.p = d.home_p + Vec3(uniform(rng, -0.12, 0.12), uniform(rng, -0.12, 0.12), uniform(rng, -0.10, 0.10));
    m.psi = d.home_psi + uniform(rng, -psi_range, psi_range);
    m.v = Vec3(uniform(rng, -vmax, vmax), uniform(rng, -vmax, vmax), uniform(rng, -vmax, vmax));
    m.a = Vec3(uniform(rng, -amax, amax), uniform(rng, -amax, amax), uniform(rng, -amax, amax));
    m.psid = uniform(rng, -3.0 * vmax, 3.0 * vmax);
    m.psidd = uniform(rng, -3.0 * amax, 3.0 * amax);
    if (!inverse_kinematics(d, m, st)) continue;
    if (st.min_cond() < min_cond) continue;
    return true;
  }
  return false;
}

// Every parameter of the robot scaled by a factor in [1 − r, 1 + r].
inline Desc perturbed(std::mt19937& rng, const Desc& base, double r = 0.3) {
  Desc d = base;
  double* q[32];
  const int n = d.param_ptrs(q);
  for (int k = 0; k < n; ++k) *q[k] *= uniform(rng, 1.0 - r, 1.0 + r);
  return d;
}

// 8th-order central differences (finite_difference.hpp)
using kedyn_physics::central_diff8;
using kedyn_physics::diff8;

// The pose of st moved by dx along twist component k (k < 3: p + dx e_k;
// k = 3: ψ + dx), at rest, rebuilt by the inverse kinematics.
inline bool moved_pose(const Desc& d, const State& st, int k, double dx, State& out) {
  PoseMotion m;
  m.p = st.m.p;
  m.psi = st.m.psi;
  if (k < 3) m.p(k) += dx;
  else m.psi += dx;
  return inverse_kinematics(d, m, out);
}

// J_fd(i, k) = ∂q_i/∂X_k and ∇_X V by 8th-order central differences of the
// arm angles and of the potential energy (angles, body positions) along the
// pose coordinates, steps h (m) and h (rad).
inline bool fd_statics(const Desc& d, const State& st, double h, Mat4& J, Vec4& gradV) {
  for (int k = 0; k < 4; ++k) {
    double fq[n_legs][2][4], fV[2][4];
    for (int j = 1; j <= 4; ++j)
      for (int side = 0; side < 2; ++side) {
        State y;
        if (!moved_pose(d, st, k, (side == 0 ? 1.0 : -1.0) * j * h, y)) return false;
        for (int i = 0; i < n_legs; ++i) fq[i][side][j - 1] = y.q[i] - st.q[i];
        fV[side][j - 1] = energies(d, y).V;
      }
    for (int i = 0; i < n_legs; ++i) J(i, k) = diff8(fq[i][0], fq[i][1], h);
    gradV(k) = diff8(fV[0], fV[1], h);
  }
  return true;
}

// ‖a − b‖∞ / ‖b‖∞ (b the reference); NaN-safe.
inline double rel_dev(const double* a, const double* b, int n) {
  double dmax = 0.0, m = 0.0;
  for (int k = 0; k < n; ++k) {
    const double e = std::abs(a[k] - b[k]);
    if (!(e == e)) return HUGE_VAL;
    dmax = std::max(dmax, e);
    m = std::max(m, std::abs(b[k]));
  }
  return dmax / (m > 0.0 ? m : 1.0);
}

}  // namespace nacelle
}  // namespace kedyn_physics
