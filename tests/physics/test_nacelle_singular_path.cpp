// The nacelle kernels (h4, quattro: one row each) along trajectories THROUGH
// their two kinds of singularity (machinery: singular_path.hpp):
//  * leg singular: leg 1 is driven in joint space, its forearm folded back
//    onto its arm: x_a1 = −cos φ x_p1 + sin φ y_p1 with φ(t) through 0 (at
//    φ = 0 the arm and the forearm are aligned, x_a1 ⟂ y_p1 = z1 × x_p1,
//    κ = lp x_a1·y_p1 = 0); the nacelle pose follows from leg 1's tip and a
//    nacelle angle ψ(t), legs 2..4 from their own inverse kinematics (branch
//    −1), all in jets (exact rates and accelerations, also at φ = 0 where the
//    velocity closure of leg 1 fails). Status 1 and zeros near φ = 0;
//  * platform singular: at the home position the oracle's 4×4 A (columns
//    (x_a, σ (L/2) t·x_a)/κ) loses rank when the nacelle is turned to
//    ψ* ≈ −46.7° (found by bisection on the signed determinant of its
//    unit-norm columns); a path p(t), ψ(t) through (home, ψ*) with smooth
//    rates and accelerations. Status 2 and zeros near ψ*, Γ equal to the
//    oracle's away from it; at ψ* fdm stays regular (its accelerations obey
//    the oracle's balance) and the Jacobian exists.
// Measures from the state arrays: leg |x_a·(z × x_p)|/|z × x_p|, platform
// |det| of A with unit-norm columns.
#include "nacelle_kernel_access.hpp"

#include <catch2/catch.hpp>

#include "singular_path.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

using namespace kedyn_physics::nacelle;
namespace sp = kedyn_physics::singular_path;
using sp::J2;
using sp::V3;

namespace {

V3 jv(const Vec3& a) { return sp::vec(a.x(), a.y(), a.z()); }

void measures(const Desc& d, const State& st, double& m_leg, double& m_plat) {
  m_leg = HUGE_VAL;
  Vec3 xa[n_legs];
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 xp = load3(st.s.data(), off_arm(i));
    xa[i] = load3(st.s.data(), off_rod(i)).normalized();
    const Vec3 yp = d.axis(i).cross(xp);
    m_leg = std::min(m_leg, std::abs(xa[i].dot(yp)) / yp.norm());
  }
  const Vec3 t = Vec3::UnitZ().cross(load3(st.s.data(), off_x)).normalized();
  m_plat = platform_measure(d, xa, t);
}

template <class K>
void evaluate(const Desc& d, const State& st, sp::Eval<4>& e) {
  measures(d, st, e.m_leg, e.m_plat);
  e.st_cpp = K::idm(st, d, e.g);
  e.st_c = K::idm_c(st, d, e.gc);
  e.st_ref = reference_idm_state(st, d, e.gr);
}

// Leg i's inverse kinematics in jets from its tip B, on the branch b of the
// robot file: x_p at the angle atan2(cb, ca) + b·acos(K/r) in the arm plane.
bool leg_ik(const Desc& d, int i, const V3& B, State& st) {
  const V3 u = jv(d.radial(i)), w = jv(d.down_dir(i));
  const V3 D = B - jv(d.base[i]);
  const J2 ca = sp::dot(D, u), cb = sp::dot(D, w);
  const J2 K = (sp::dot(D, D) + J2(d.lp * d.lp - d.la * d.la)) / (2.0 * d.lp);
  const J2 r = sp::sqrt(ca * ca + cb * cb);
  const J2 c = K / r;
  if (!(std::abs(c.v) < 1.0)) return false;
  const J2 s = sp::sqrt(J2(1.0) - c * c);
  const V3 e = sp::inv(r) * (ca * u + cb * w);       // angle atan2(cb, ca)
  const V3 eperp = sp::inv(r) * (cb * u - ca * w);   // that angle − 90°
  const V3 xp = c * e + J2(-d.branch[i]) * s * eperp;
  sp::put3(st, off_arm(i), xp);
  sp::put3(st, off_rod(i), sp::inv(J2(d.la)) * (D - J2(d.lp) * xp));
  return true;
}

V3 nacelle_x(const J2& psi) { return {sp::cos(psi), sp::sin(psi), J2(0.0)}; }

// The folded-arm pose of leg 1 (found by a scan for the best conditioned
// other legs and platform): arm angle q0, nacelle angle psi0.
constexpr double q0 = -2.54159, psi0 = -0.1146;

bool leg_path_state(const Desc& d, double t, State& st) {
  st = State{};
  const J2 T = sp::param(t);
  const J2 q = sp::poly(T, q0, 0.2, 0.1);
  const J2 phi = sp::poly(T, 0.0, 1.0, -0.4);
  const J2 psi = sp::poly(T, psi0, 0.3, 0.2);
  const V3 z = jv(d.axis(0));
  const V3 xp = sp::cos(q) * jv(d.radial(0)) + sp::sin(q) * jv(d.down_dir(0));
  const V3 yp = sp::cross(z, xp);
  const V3 xa = sp::cos(phi) * (J2(-1.0) * xp) + sp::sin(phi) * yp;
  const V3 x = nacelle_x(psi);
  const V3 B1 = jv(d.base[0]) + J2(d.lp) * xp + J2(d.la) * xa;
  const V3 pos = B1 - J2(0.5 * d.Ln * d.part[0]) * x - jv(d.attach[0]);
  sp::put3(st, off_arm(0), xp);
  sp::put3(st, off_rod(0), xa);
  sp::put3(st, off_p, pos);
  sp::put3(st, off_x, x);
  for (int i = 1; i < n_legs; ++i)
    if (!leg_ik(d, i, pos + J2(0.5 * d.Ln * d.part[i]) * x + jv(d.attach[i]), st)) return false;
  return true;
}

// The nacelle angle at home position where A is singular (signed det of the
// unit-norm columns through 0), to the last bit.
double singular_psi(const Desc& d) {
  auto sdet = [&](double psi) {
    State st;
    REQUIRE(pose_state(d, d.home_p, psi, st));
    const Vec3 t = dir_t(psi);
    Mat4 C;
    for (int i = 0; i < n_legs; ++i) {
      const Vec3 xa = load3(st.s.data(), off_rod(i));
      Vec4 c;
      c << xa, 0.5 * d.Ln * d.part[i] * t.dot(xa);
      C.col(i) = c.normalized();
    }
    return C.determinant();
  };
  return sp::bisect_root(sdet, -50.0 * pi / 180.0, -40.0 * pi / 180.0);
}

bool platform_path_state(const Desc& d, double psi_star, double t, State& st) {
  PoseMotion m;
  const Vec3 c1(0.03, -0.02, 0.04), c2(0.05, 0.04, -0.1);
  m.p = d.home_p + t * c1 + t * t * c2;
  m.v = c1 + 2.0 * t * c2;
  m.a = 2.0 * c2;
  m.psi = psi_star + 0.8 * t - 0.3 * t * t;
  m.psid = 0.8 - 0.6 * t;
  m.psidd = -0.6;
  return inverse_kinematics(d, m, st);
}

}  // namespace

TEMPLATE_TEST_CASE("nacelle kernel: a trajectory through a leg singularity (leg 1 folded)",
                   "[physics][nacelle][status][singular_path]", KEDYN_NACELLE_ROBOTS) {
  using K = TestType;
  const Desc d = K::desc();
  // The jet inverse kinematics agrees with the oracle's on a regular state.
  {
    State st, ref;
    std::mt19937 rng(3u);
    REQUIRE(random_state(rng, d, ref));
    for (int i = 0; i < n_legs; ++i) {
      Vec3 B, Bd, Bdd;
      tip_motion(d, i, ref.m, B, Bd, Bdd);
      REQUIRE(leg_ik(d, i, jv(B), st));
      CHECK((load3(st.s.data(), off_arm(i)) - load3(ref.s.data(), off_arm(i))).norm() < 1e-14);
    }
  }
  sp::PathSpec spec;
  spec.label = K::name == std::string("h4") ? "h4, leg 1 folded (x_a1 = -x_p1)" : "quattro, leg 1 folded (x_a1 = -x_p1)";
  spec.t_lo = -0.15;
  spec.t_hi = 0.25;
  spec.t_star = 0.0;
  spec.kind = 1;
  sp::check_path<4>(spec, [&](double t, sp::Eval<4>& e) {
    State st;
    e.built = leg_path_state(d, t, st);
    if (e.built) evaluate<K>(d, st, e);
  });
  // The jets give closed, consistent states; the other legs and the platform stay regular.
  double min_other = HUGE_VAL, min_plat = HUGE_VAL, worst_closure = 0.0, worst_res = 0.0;
  const typename K::KP kp = K::kparams(d);
  for (int k = 0; k <= 100; ++k) {
    State st;
    REQUIRE(leg_path_state(d, spec.t_lo + (spec.t_hi - spec.t_lo) * k / 100.0, st));
    double ml, mp;
    measures(d, st, ml, mp);
    min_plat = std::min(min_plat, mp);
    for (int i = 1; i < n_legs; ++i) {
      const Vec3 xp = load3(st.s.data(), off_arm(i)), xa = load3(st.s.data(), off_rod(i));
      min_other = std::min(min_other, std::abs(xa.dot(d.axis(i).cross(xp))));
    }
    double res[K::n_residuals];
    K::check_state(st.s.data(), st.sd.data(), kp, res);
    for (double r : res) worst_res = std::max(worst_res, std::abs(r));
    for (int i = 0; i < n_legs; ++i) {
      const Vec3 B = load3(st.s.data(), off_p) + 0.5 * d.Ln * d.part[i] * load3(st.s.data(), off_x) + d.attach[i];
      worst_closure = std::max(worst_closure, (d.base[i] + d.lp * load3(st.s.data(), off_arm(i)) +
                                               d.la * load3(st.s.data(), off_rod(i)) - B).norm());
    }
  }
  std::printf("[nacelle %s leg path] other legs |x_a.y_p| >= %.3f, platform measure >= %.4f, closure <= %.2e m, "
              "check_state <= %.2e\n",
              K::name, min_other, min_plat, worst_closure, worst_res);
  CHECK(min_other > 0.1);
  CHECK(min_plat > 1e-3);
  CHECK(worst_closure < 1e-14);
  CHECK(worst_res < 1e-13);
}

TEMPLATE_TEST_CASE("nacelle kernel: a trajectory through a platform singularity (nacelle turned to psi*)",
                   "[physics][nacelle][status][singular_path]", KEDYN_NACELLE_ROBOTS) {
  using K = TestType;
  const Desc d = K::desc();
  const double psi_star = singular_psi(d);
  std::printf("[nacelle %s platform path] singular nacelle angle at home position: psi* = %.15f rad (%.6f deg)\n",
              K::name, psi_star, psi_star * 180.0 / pi);
  sp::PathSpec spec;
  spec.label = K::name == std::string("h4") ? "h4, nacelle turned to psi* at home" : "quattro, nacelle turned to psi* at home";
  spec.t_lo = -0.3;
  spec.t_hi = 0.3;
  spec.t_star = 0.0;
  spec.kind = 2;
  sp::check_path<4>(spec, [&](double t, sp::Eval<4>& e) {
    State st;
    e.built = platform_path_state(d, psi_star, t, st);
    if (e.built) evaluate<K>(d, st, e);
  });
  double min_leg = HUGE_VAL;
  for (int k = 0; k <= 100; ++k) {
    State st;
    REQUIRE(platform_path_state(d, psi_star, -0.3 + 0.006 * k, st));
    double ml, mp;
    measures(d, st, ml, mp);
    min_leg = std::min(min_leg, ml);
  }
  CHECK(min_leg > 0.5);
  // At the singular pose idm has no solution, but the forward dynamics is
  // regular (fdm's M is the inertia seen by the nacelle, not A): fdm is ok and
  // its accelerations satisfy the oracle's balance J_qᵀ Γ = Q(s̈); the
  // Jacobian q̇ = J Ẋ exists (it is J⁻¹ that does not).
  State st;
  REQUIRE(platform_path_state(d, psi_star, 0.0, st));
  const typename K::KP kp = K::kparams(d);
  const double g[4] = {-1.5, -1.8, -1.6, -1.7};
  double xdd[6], sdd[n_rate], J[16];
  const int fs = K::fdm(st.s.data(), st.sd.data(), g, kp, xdd);
  REQUIRE(fs == 0);
  REQUIRE(K::accelerations(st.s.data(), st.sd.data(), xdd, kp, sdd) == 0);
  Mat4 Jq;
  Vec4 Q;
  CHECK(reference_balance(st.s.data(), st.sd.data(), sdd, d, Jq, Q) == 2);
  const Vec4 r = Jq.transpose() * Vec4(g[0], g[1], g[2], g[3]) - Q;
  const double rel_balance = r.cwiseAbs().maxCoeff() / Q.cwiseAbs().maxCoeff();
  const int js = K::jacobian(st.s.data(), kp, J);
  double worst_J = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) worst_J = std::max(worst_J, std::abs(J[4 * i + k] - Jq(i, k)));
  std::printf("[nacelle %s platform path] at psi*: idm status 2, fdm ok with balance residual %.3e, jacobian status "
              "%d, |J - J_oracle| %.3e\n",
              K::name, rel_balance, js, worst_J);
  CHECK(rel_balance < 1e-12);
  CHECK(js == 0);
  CHECK(worst_J < 1e-12 * Jq.cwiseAbs().maxCoeff());
}

TEMPLATE_TEST_CASE("nacelle kernel: a folded or stretched arm gives leg_singular and zeros in every entry point",
                   "[physics][nacelle][status]", KEDYN_NACELLE_ROBOTS) {
  using K = TestType;
  const Desc d = K::desc();
  const typename K::KP kp = K::kparams(d);
  std::mt19937 rng(1234u);
  for (int leg = 0; leg < n_legs; ++leg) {
    for (double sgn : {1.0, -1.0}) {
      State st;
      REQUIRE(random_state(rng, d, st));
      put3(st.s, off_rod(leg), sgn * load3(st.s.data(), off_arm(leg)));
      INFO("leg " << leg + 1 << (sgn > 0 ? " stretched" : " folded"));
      double g[4], gc[4], xdd[6], sdd[n_rate], J[16];
      std::fill(g, g + 4, std::nan(""));
      std::fill(gc, gc + 4, std::nan(""));
      std::fill(xdd, xdd + 6, std::nan(""));
      std::fill(sdd, sdd + n_rate, std::nan(""));
      std::fill(J, J + 16, std::nan(""));
      CHECK(K::idm(st, d, g) == 1);
      CHECK(K::idm_c(st, d, gc) == 1);
      const double gam[4] = {1, 2, 3, 4}, xin[6] = {0.1, 0.2, 0.3, 0.0, 0.0, 0.0};
      CHECK(K::fdm(st.s.data(), st.sd.data(), gam, kp, xdd) == 1);
      CHECK(K::accelerations(st.s.data(), st.sd.data(), xin, kp, sdd) == 1);
      CHECK(K::jacobian(st.s.data(), kp, J) == 1);
      for (double x : g) CHECK(x == 0.0);
      for (double x : gc) CHECK(x == 0.0);
      for (double x : xdd) CHECK(x == 0.0);
      for (double x : sdd) CHECK(x == 0.0);
      for (double x : J) CHECK(x == 0.0);
    }
  }
}
