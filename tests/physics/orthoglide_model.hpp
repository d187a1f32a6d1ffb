// Independent physics model of the Orthoglide (robots/orthoglide.yaml).
//
// This header is an ORACLE for the generated kernel: it shares no code with
// the generator. It contains
//   * OrthoglideParams (the robot file's `parameters:` with their defaults, file order);
//   * inverse kinematics of each leg from the platform motion p, v, a to the
//     kernel's state arrays s, ṡ, s̈ (slider positions by the sphere–line
//     intersection, rates and accelerations from the velocity closure, no
//     differences);
//   * a smooth trajectory of the platform around the home pose;
//   * kinetic / potential energies and dissipated power computed from the
//     bodies' positions and velocities (carriage on its axis, bar between its
//     two ends), not from the method;
//   * reference_idm(): the paper's method (docs/method.md, translating
//     platform) written by hand with fixed-size Eigen types and no allocation;
//   * virtual_work_idm() / static_force(): the classic minimal-coordinate
//     route (platform position as coordinates, actuator rates ḋ = J v from the
//     differentiated leg constraints |B − A|² = L², Jacobian transpose), used
//     to prove the reference;
//   * random consistent states.
//
// Robot (literals of the file): leg i has a fixed linear axis from the base
// point P_i along u_i (x, y, −z), an actuated slider s_i (telescopic, fixed
// direction, carriage = output part with com 0 at A_i = P_i + d_i u_i, rotor
// mass mrot, viscous fv, Coulomb fc on ḋ_i) and a bar b_i of length L (the
// lumped parallelogram; universal joint with viscous fu at the carriage,
// universal tip with viscous fu at the platform, part mass mb at L/2 with
// perp inertia mb L²/12). The platform translates; tips B_i = p + b_i (b_i in
// the world frame); platform mass mP at p. Gravity (0, 0, −g0).
//
// Conventions (docs/kernel-api.md, header generated/orthoglide/orthoglide_idm.hpp):
//   s  = [s1.d, b1.x (3), s2.d, b2.x (3), s3.d, b3.x (3), platform.p (3)]
//   ṡ  = [ḋ1, ẋ1 (3), ḋ2, ẋ2 (3), ḋ3, ẋ3 (3), platform.v (3)], s̈ likewise.
// Γ = (F_s1, F_s2, F_s3), positive when it extends d.
#pragma once

#include "rrr3_orthoglide_util.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <Eigen/LU>        // fixed-size 3x3 inverse / determinant

#include <array>
#include <cmath>
#include <random>

namespace kedyn_physics {
namespace orthoglide {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Row3 = Eigen::Matrix<double, 1, 3>;
using common::sign0;
using common::uniform;
using common::diff8;
using common::central_diff8;

inline constexpr int n_state = 15;
inline constexpr int n_rate = 15;
inline constexpr int n_actuators = 3;
inline constexpr int n_params = 9;

// Offsets (file order: s1, b1, s2, b2, s3, b3, then the platform); the same in s, ṡ, s̈.
inline constexpr int off_d(int leg) { return 4 * leg; }      // slider length d
inline constexpr int off_x(int leg) { return 4 * leg + 1; }  // bar direction x
inline constexpr int off_pos = 12;                            // platform.p / v / a

// Literals of the file: base points, slider directions, attachment points (world frame).
inline constexpr double base_pt[3][3] = {{-0.80, 0.0, 0.0}, {0.0, -0.80, 0.0}, {0.0, 0.0, 0.80}};
inline constexpr double axis_dir[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, -1.0}};
inline constexpr double attach_pt[3][3] = {{-0.03, 0.0, 0.0}, {0.0, -0.03, 0.0}, {0.0, 0.0, 0.03}};

inline Vec3 base(int i) { return Vec3(base_pt[i][0], base_pt[i][1], base_pt[i][2]); }
inline Vec3 axis(int i) { return Vec3(axis_dir[i][0], axis_dir[i][1], axis_dir[i][2]); }
inline Vec3 attach(int i) { return Vec3(attach_pt[i][0], attach_pt[i][1], attach_pt[i][2]); }

// ---------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------
struct OrthoglideParams {
  double g0 = 9.81;
  double L = 0.31;
  double mc = 0.80;
  double mb = 0.15;
  double mP = 0.40;
  double mrot = 0.5;
  double fv = 2.0;
  double fc = 1.5;
  double fu = 0.001;

  // Central inertia of the bar perpendicular to its axis (inertia: {perp: mb*L^2/12}).
  double Ib() const { return mb * L * L / 12.0; }

  void to_array(double out[n_params]) const {
    out[0] = g0; out[1] = L; out[2] = mc; out[3] = mb; out[4] = mP;
    out[5] = mrot; out[6] = fv; out[7] = fc; out[8] = fu;
  }
  static OrthoglideParams from_array(const double in[n_params]) {
    OrthoglideParams p;
    p.g0 = in[0]; p.L = in[1]; p.mc = in[2]; p.mb = in[3]; p.mP = in[4];
    p.mrot = in[5]; p.fv = in[6]; p.fc = in[7]; p.fu = in[8];
    return p;
  }
  OrthoglideParams without_friction() const {
    OrthoglideParams p = *this;
    p.fv = p.fc = p.fu = 0.0;
    return p;
  }
  OrthoglideParams without_rotor() const {
    OrthoglideParams p = *this;
    p.mrot = 0.0;
    return p;
  }
};

template <class KP>
void assign_params(KP& kp, const OrthoglideParams& p) {
  kp.g0 = p.g0; kp.L = p.L; kp.mc = p.mc; kp.mb = p.mb; kp.mP = p.mP;
  kp.mrot = p.mrot; kp.fv = p.fv; kp.fc = p.fc; kp.fu = p.fu;
}

inline Vec3 file_gravity(const OrthoglideParams& p) { return Vec3(0.0, 0.0, -p.g0); }

// ---------------------------------------------------------------------------
// Inverse kinematics
// ---------------------------------------------------------------------------
struct OrthoglideState {
  std::array<double, n_state> s{};
  std::array<double, n_rate> sd{};
  std::array<double, n_rate> sdd{};
  Vec3 p = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();
  double d[3] = {0, 0, 0}, dd[3] = {0, 0, 0}, ddd[3] = {0, 0, 0};
  Vec3 x[3], xd[3], xdd[3];
  // κ_i = x_i · u_i (cosine between bar and axis): distance from the leg singularity.
  double leg_cond[3] = {0, 0, 0};
  // |det(x1, x2, x3)|: distance from the parallel singularity (coplanar bars).
  double platform_cond = 0;
};

// The root with the bar pointing forward along the axis (x·u > 0; at home
// the bars are parallel to their axes). Returns false if out of reach.
inline bool inverse_kinematics(const Vec3& p, const Vec3& v, const Vec3& a, const OrthoglideParams& prm,
                               OrthoglideState& st) {
  st = OrthoglideState{};
  st.p = p; st.v = v; st.a = a;
  const double L = prm.L;
  Mat3 X;
  for (int i = 0; i < 3; ++i) {
    const Vec3 u = axis(i);
    const Vec3 D = p + attach(i) - base(i);  // tip relative to the base point
    const double t = u.dot(D);
    const double h2 = L * L - (D.squaredNorm() - t * t);
    if (!(h2 > 0.0)) return false;
    const double d = t - std::sqrt(h2);
    const Vec3 x = (D - d * u) / L;
    const double kappa = x.dot(u);
    // Velocity closure ḋ u + L ẋ = v, projected on x (x·ẋ = 0); then its derivative
    // d̈ u + L ẍ = a with x·ẍ = −|ẋ|².
    const double dd = x.dot(v) / kappa;
    const Vec3 xd = (v - dd * u) / L;
    const double ddd = (x.dot(a) + L * xd.squaredNorm()) / kappa;
    const Vec3 xdd = (a - ddd * u) / L;
    st.d[i] = d; st.dd[i] = dd; st.ddd[i] = ddd;
    st.x[i] = x; st.xd[i] = xd; st.xdd[i] = xdd;
    st.leg_cond[i] = kappa;
    X.col(i) = x;
    st.s[off_d(i)] = d; st.sd[off_d(i)] = dd; st.sdd[off_d(i)] = ddd;
    for (int c = 0; c < 3; ++c) {
      st.s[off_x(i) + c] = x(c);
      st.sd[off_x(i) + c] = xd(c);
      st.sdd[off_x(i) + c] = xdd(c);
    }
  }
  for (int c = 0; c < 3; ++c) {
    st.s[off_pos + c] = p(c);
    st.sd[off_pos + c] = v(c);
    st.sdd[off_pos + c] = a(c);
  }
  st.platform_cond = std::abs(X.determinant());
  return true;
}

// ---------------------------------------------------------------------------
// Trajectory
// ---------------------------------------------------------------------------
struct PlatformTrajectory {
  Vec3 c = Vec3::Zero();
  double ax = 0.05, ay = 0.04, az = 0.05;      // m
  double wx = 3.0, wy = 2.0, wz = 2.5;         // rad/s
  double phx = 0.3, phy = 1.1, phz = 0.7;

  void eval(double t, Vec3& p, Vec3& v, Vec3& a) const {
    const double sx = std::sin(wx * t + phx), cxs = std::cos(wx * t + phx);
    const double sy = std::sin(wy * t + phy), cys = std::cos(wy * t + phy);
    const double sz = std::sin(wz * t + phz), czs = std::cos(wz * t + phz);
    p = c + Vec3(ax * sx, ay * sy, az * sz);
    v = Vec3(ax * wx * cxs, ay * wy * cys, az * wz * czs);
    a = Vec3(-ax * wx * wx * sx, -ay * wy * wy * sy, -az * wz * wz * sz);
  }
  bool state(double t, const OrthoglideParams& prm, OrthoglideState& st) const {
    Vec3 p, v, a;
    eval(t, p, v, a);
    return inverse_kinematics(p, v, a, prm, st);
  }
  double period() const { return 2.0 * common::pi / std::min({wx, wy, wz}); }
  PlatformTrajectory scaled_speed(double k) const {
    PlatformTrajectory l = *this;
    l.wx *= k; l.wy *= k; l.wz *= k;
    return l;
  }
};

// ---------------------------------------------------------------------------
// Energies and dissipation, from body positions and velocities
// ---------------------------------------------------------------------------
// Carriage at A = P + d u (velocity ḋ u); bar between A and B = p + b, its
// centre of mass the midpoint, its angular velocity ω = e × ė / L², e = B − A
// (no spin about the bar: the lumped parallelogram); platform at p.
struct BodyMotion {
  Vec3 S_c[3], v_c[3], S_b[3], v_b[3], w_b[3];
};

inline BodyMotion body_motion(const OrthoglideState& st, const OrthoglideParams& p) {
  BodyMotion b;
  for (int i = 0; i < 3; ++i) {
    const Vec3 A = base(i) + st.d[i] * axis(i), Ad = st.dd[i] * axis(i);
    const Vec3 B = st.p + attach(i), Bd = st.v;
    b.S_c[i] = A;
    b.v_c[i] = Ad;
    b.S_b[i] = 0.5 * (A + B);
    b.v_b[i] = 0.5 * (Ad + Bd);
    b.w_b[i] = (B - A).cross(Bd - Ad) / (p.L * p.L);
  }
  return b;
}

inline double kinetic_energy(const OrthoglideState& st, const OrthoglideParams& p) {
  const BodyMotion b = body_motion(st, p);
  double T = 0.5 * p.mP * st.v.squaredNorm();
  for (int i = 0; i < 3; ++i) {
    T += 0.5 * (p.mc + p.mrot) * st.dd[i] * st.dd[i];  // carriage + reflected rotor mass
    T += 0.5 * p.mb * b.v_b[i].squaredNorm() + 0.5 * p.Ib() * b.w_b[i].squaredNorm();
  }
  return T;
}

inline double potential_energy(const OrthoglideState& st, const OrthoglideParams& p, const Vec3& g) {
  const BodyMotion b = body_motion(st, p);
  double V = -p.mP * g.dot(st.p);
  for (int i = 0; i < 3; ++i) V -= p.mc * g.dot(b.S_c[i]) + p.mb * g.dot(b.S_b[i]);
  return V;
}
inline double potential_energy(const OrthoglideState& st, const OrthoglideParams& p) {
  return potential_energy(st, p, file_gravity(p));
}

// Power dissipated by friction (>= 0): actuators fv ḋ² + fc |ḋ|; the universal
// joint carriage–bar (the carriage does not rotate) and the universal tip
// bar–platform (the platform does not rotate): fu |ω_b|² each.
inline double dissipated_power(const OrthoglideState& st, const OrthoglideParams& p) {
  const BodyMotion b = body_motion(st, p);
  double P = 0.0;
  for (int i = 0; i < 3; ++i) {
    P += p.fv * st.dd[i] * st.dd[i] + p.fc * std::abs(st.dd[i]);
    const Vec3 w_joint = b.w_b[i] - Vec3::Zero();  // bar relative to the carriage
    const Vec3 w_tip = Vec3::Zero() - b.w_b[i];    // platform relative to the bar
    P += p.fu * w_joint.squaredNorm() + p.fu * w_tip.squaredNorm();
  }
  return P;
}

inline double input_power(const double gamma[3], const OrthoglideState& st) {
  return gamma[0] * st.dd[0] + gamma[1] * st.dd[1] + gamma[2] * st.dd[2];
}

// ---------------------------------------------------------------------------
// Reference implementation of the paper's method (docs/method.md)
// ---------------------------------------------------------------------------
// Translating platform: Ẋ = v (3), C = I₃. Per leg, the scalar rate is the
// slider's ḋ (u = ḋ_1, g = x_1 = u_i), the last element is the bar.
// Status as in docs/kernel-api.md: 0 ok, 1 leg singular, 2 platform singular (gamma = 0).
inline constexpr double reference_threshold = 1e-9;

// wrench: what the environment applies to the platform (world frame: f_x,
// f_y, f_z, then the moment about p), or nullptr for none. The platform
// translates: the moment is carried by the structure and not read.
inline int reference_idm(const double* s, const double* sd, const double* sdd, const OrthoglideParams& p,
                         const Vec3& g, double* gamma, const double* wrench = nullptr) noexcept {
  const double L = p.L;
  const double Ib = p.mb * L * L / 12.0;
  const Vec3 aP(sdd[off_pos], sdd[off_pos + 1], sdd[off_pos + 2]);

  Vec3 b = p.mP * (g - aP);  // platform: m (g − a); its torques are carried (translating)
  if (wrench != nullptr) b += Vec3(wrench[0], wrench[1], wrench[2]);  // the environment's force
  Mat3 A;
  for (int i = 0; i < 3; ++i) {
    const Vec3 u = axis(i);
    const double dd = sd[off_d(i)], ddd = sdd[off_d(i)];
    const Vec3 x(s[off_x(i)], s[off_x(i) + 1], s[off_x(i) + 2]);
    const Vec3 xd(sd[off_x(i)], sd[off_x(i) + 1], sd[off_x(i) + 2]);
    const Vec3 xdd(sdd[off_x(i)], sdd[off_x(i) + 1], sdd[off_x(i) + 2]);

    // Element kinematics: the slider has constant x_1 = u (ẋ_1 = 0); the bar
    // ω = x × ẋ (no spin), ω̇ = x × ẍ.
    const Vec3 w = x.cross(xd), wd = x.cross(xdd);
    // Parts: carriage = output part of the slider, c = 0: S = P + d u, S̈ = d̈ u;
    // bar input part, c = L/2: S = A_2 + (L/2) x, S̈ = d̈ u + (L/2) ẍ.
    const Vec3 Sc_dd = ddd * u;
    const Vec3 Sb_dd = ddd * u + 0.5 * L * xdd;
    const Vec3 f_c = p.mc * (g - Sc_dd);
    const Vec3 f_b = p.mb * (g - Sb_dd);
    const Vec3 tau_b = -(Ib * (wd - x * x.dot(wd)) + w.cross(Ib * (w - x * x.dot(w))));
    // Universal joint carriage–bar: ω_rel = ω_b − 0, −fu ω_rel on the bar (its
    // opposite on the carriage, carried by the guide). Universal tip: ω_rel =
    // ω_P − ω_b = −ω_b, +fu ω_rel on the bar (its opposite on the platform,
    // carried: the platform translates).
    const Vec3 w_joint = w;
    const Vec3 w_tip = -w;
    const Vec3 tb = tau_b - p.fu * w_joint + p.fu * w_tip;

    // Dynamic coordinates: F_ẋ2 = (L/2) f_b + τ × x (bar); F_ḋ1 = u·f_c + u·f_b
    // + actuator terms without Γ (rotor mass, viscous, Coulomb on ḋ).
    const Vec3 F_x = 0.5 * L * f_b + tb.cross(x);
    const double F_d = u.dot(f_c) + u.dot(f_b) - p.mrot * ddd - p.fv * dd - p.fc * sign0(dd);

    // Motion constraint by projection on x (39-43): u = ḋ, g = u, κ = x·u.
    const double kappa = x.dot(u);
    if (!(std::abs(kappa) >= reference_threshold * u.norm())) {
      gamma[0] = gamma[1] = gamma[2] = 0.0;
      return 1;
    }
    // docs/method.md: w = x (F_u − g·F_ẋn/d_n)/κ + F_ẋn/d_n, with F_u = F_d + Γ_i.
    b += x * ((F_d - u.dot(F_x) / L) / kappa) + F_x / L;
    A.col(i) = x / kappa;
  }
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

inline int reference_idm(const double* s, const double* sd, const double* sdd, const OrthoglideParams& p,
                         double* gamma, const double* wrench = nullptr) noexcept {
  return reference_idm(s, sd, sdd, p, file_gravity(p), gamma, wrench);
}

// ---------------------------------------------------------------------------
// Minimal-coordinate route: platform position as coordinates, virtual work
// ---------------------------------------------------------------------------
// Leg constraint |B − A|² = L², B = p + b, A = P + d u, differentiated:
// e·(v − ḋ u) = 0, e = B − A, so ḋ = J_i v with J_i = eᵀ / (e·u).
// Body velocities: carriage ḋ u = u J_i v; bar centre ½(u J_i + I) v; bar
// ω = e × (v − u ḋ)/L² = [e]× (I − u J_i) v / L².
struct OrthoglideJacobians {
  Mat3 J;          // ḋ = J v (actuator rates)
  Mat3 JSb[3];     // bar centre-of-mass velocity
  Mat3 Jw[3];      // bar angular velocity
  Vec3 e[3];       // B − A
};

inline Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

inline OrthoglideJacobians orthoglide_jacobians(const OrthoglideState& st, const OrthoglideParams& p) {
  OrthoglideJacobians Jk;
  for (int i = 0; i < 3; ++i) {
    const Vec3 u = axis(i);
    const Vec3 e = st.p + attach(i) - base(i) - st.d[i] * u;
    const Row3 Ji = e.transpose() / e.dot(u);
    Jk.J.row(i) = Ji;
    Jk.JSb[i] = 0.5 * (u * Ji + Mat3::Identity());
    Jk.Jw[i] = skew(e) * (Mat3::Identity() - u * Ji) / (p.L * p.L);
    Jk.e[i] = e;
  }
  return Jk;
}

// Static force at rest, Jᵀ Γ = −Σ J_Sᵀ m g: the carriage's own weight along
// its axis plus the share of the bars' halves and the platform,
//   Γ_i = −(mc + mb/2) u_i·g − [J⁻ᵀ (3 mb/2 + mP) g]_i.
inline Vec3 static_force(const OrthoglideState& st, const OrthoglideParams& p, const Vec3& g) {
  const OrthoglideJacobians Jk = orthoglide_jacobians(st, p);
  Vec3 G = -(Jk.J.transpose().inverse() * ((1.5 * p.mb + p.mP) * g));
  for (int i = 0; i < 3; ++i) G(i) -= (p.mc + 0.5 * p.mb) * axis(i).dot(g);
  return G;
}

// Full inverse dynamics by virtual work on v:
//   Jᵀ Γ = Σ_i [ J_iᵀ (mc + mrot) d̈_i − J_iᵀ mc u_i·g + J_Sbᵀ mb (S̈_b − g) + J_ωᵀ Ib ω̇_b ]
//          + Σ_i J_iᵀ (fv ḋ_i + fc sign ḋ_i) + Σ_i 2 fu J_ωᵀ ω_b + mP (a − g),
// with the bar momentum Ib ω_b (ω_b ⊥ bar, so dH/dt = Ib ω̇_b),
// S̈_b = ½(d̈ u + a), ω̇_b = e × (a − d̈ u)/L² (ė × ė = 0).
inline Vec3 virtual_work_idm(const OrthoglideState& st, const OrthoglideParams& p, const Vec3& g) {
  const OrthoglideJacobians Jk = orthoglide_jacobians(st, p);
  Vec3 Q = p.mP * (st.a - g);
  for (int i = 0; i < 3; ++i) {
    const Vec3 u = axis(i), e = Jk.e[i];
    const Row3 Ji = Jk.J.row(i);
    const double dd = st.dd[i], ddd = st.ddd[i];
    const Vec3 Sb_dd = 0.5 * (ddd * u + st.a);
    const Vec3 w_b = e.cross(st.v - dd * u) / (p.L * p.L);
    const Vec3 wd_b = e.cross(st.a - ddd * u) / (p.L * p.L);
    Q += Ji.transpose() * ((p.mc + p.mrot) * ddd - p.mc * u.dot(g));
    Q += Jk.JSb[i].transpose() * (p.mb * (Sb_dd - g));
    Q += Jk.Jw[i].transpose() * (p.Ib() * wd_b);
    Q += Ji.transpose() * (p.fv * dd + p.fc * sign0(dd));
    Q += Jk.Jw[i].transpose() * (2.0 * p.fu * w_b);
  }
  return Jk.J.transpose().inverse() * Q;
}

// ---------------------------------------------------------------------------
// Deterministic helpers
// ---------------------------------------------------------------------------
inline OrthoglideParams perturbed_params(std::mt19937& rng, double r = 0.3,
                                         const OrthoglideParams& base_p = OrthoglideParams{}) {
  double a[n_params];
  base_p.to_array(a);
  for (double& v : a) v *= uniform(rng, 1.0 - r, 1.0 + r);
  return OrthoglideParams::from_array(a);
}

// A random consistent state: p in a cube of half-side 0.08 m around home,
// well away from both singularities, random v (|components| <= vmax) and a.
inline bool random_state(std::mt19937& rng, const OrthoglideParams& prm, OrthoglideState& st,
                         double vmax = 1.0, double amax = 10.0, double min_leg = 0.5,
                         double min_platform = 0.3) {
  for (int attempt = 0; attempt < 100000; ++attempt) {
    const Vec3 p(uniform(rng, -0.08, 0.08), uniform(rng, -0.08, 0.08), uniform(rng, -0.08, 0.08));
    const Vec3 v(uniform(rng, -vmax, vmax), uniform(rng, -vmax, vmax), uniform(rng, -vmax, vmax));
    const Vec3 a(uniform(rng, -amax, amax), uniform(rng, -amax, amax), uniform(rng, -amax, amax));
    if (!inverse_kinematics(p, v, a, prm, st)) continue;
    if (st.leg_cond[0] < min_leg || st.leg_cond[1] < min_leg || st.leg_cond[2] < min_leg ||
        st.platform_cond < min_platform)
      continue;
    return true;
  }
  return false;
}

}  // namespace orthoglide
}  // namespace kedyn_physics
