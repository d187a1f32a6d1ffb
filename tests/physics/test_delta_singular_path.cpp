// The Delta kernel along trajectories THROUGH its two kinds of singularity
// (docs/kernel-api.md; the machinery is singular_path.hpp):
//  * leg singular: leg 1 is driven in joint space: arm angle q1(t) and the rod
//    direction x_a1 = cos ψ (cos χ x_p + sin χ z) + sin ψ y_p with ψ(t)
//    through 0 (the rod crosses the plane spanned by the arm and the joint
//    axis z, i.e. x_a ⟂ y_p = z × x_p, κ = lp x_a·y_p = 0); the platform
//    follows from leg 1's forward kinematics, legs 2 and 3 from their own
//    inverse kinematics (elbow outside), all in jets (exact rates and
//    accelerations, also at ψ = 0 where the velocity closure of leg 1 fails);
//  * platform singular: a parabola p(t) through the pose where the three rods
//    are vertical (parallel: rank A = 1, so the measure vanishes like t²),
//    legs on the elbow-inside branch, jets.
// Measures computed here from the state arrays: leg |κ|/‖g‖ = |x_a·(z × x_p)|/|z × x_p|,
// platform |det(x_a1, x_a2, x_a3)| of the unit-norm columns (A's columns are x_a_i/κ_i).
#include "delta_kernel_access.hpp"
#include "delta_model.hpp"

#include <catch2/catch.hpp>

#include "singular_path.hpp"

#include <cmath>

using namespace kedyn_physics::delta;
namespace sp = kedyn_physics::singular_path;
using sp::J2;
using sp::V3;

namespace {

V3 jv(const Vec3& a) { return sp::vec(a.x(), a.y(), a.z()); }

void measures(const DeltaState& st, double& m_leg, double& m_plat) {
  m_leg = HUGE_VAL;
  Mat3 C;
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 xp = load3(st.s.data(), 6 * i), xa = load3(st.s.data(), 6 * i + 3);
    const Vec3 yp = axis(i).cross(xp);
    m_leg = std::min(m_leg, std::abs(xa.dot(yp)) / yp.norm());
    C.col(i) = xa.normalized();
  }
  m_plat = std::abs(C.determinant());
}

void evaluate(const DeltaState& st, sp::Eval<3>& e) {
  const DeltaParams p{};
  measures(st, e.m_leg, e.m_plat);
  e.st_cpp = kernel_idm(st, p, e.g);
  e.st_c = kernel_idm_c(st, p, e.gc);
  e.st_ref = reference_idm_state(st, p, e.gr);
}

// Leg i's inverse kinematics in jets from its tip B: x_p = cos α ê + σ sin α ê⊥
// in the arm plane (u_i, w_i), cos α = K/r. σ = +1 is the model's elbow-outside
// branch (q = atan2(cb, ca) − acos(K/r)).
bool leg_ik(int i, const V3& B, double sigma, const DeltaParams& p, DeltaState& st) {
  const V3 u = jv(radial(i)), w = jv(down_dir(i));
  const V3 D = B - jv(base_point(i));
  const J2 ca = sp::dot(D, u), cb = sp::dot(D, w);
  const J2 K = (sp::dot(D, D) + J2(p.lp * p.lp - p.la * p.la)) / (2.0 * p.lp);
  const J2 r = sp::sqrt(ca * ca + cb * cb);
  const J2 c = K / r;
  if (!(std::abs(c.v) < 1.0)) return false;
  const J2 s = sp::sqrt(J2(1.0) - c * c);
  const V3 e = sp::inv(r) * (ca * u + cb * w);
  const V3 eperp = sp::inv(r) * (cb * u - ca * w);
  const V3 xp = c * e + (sigma * s) * eperp;
  sp::put3(st, 6 * i, xp);
  sp::put3(st, 6 * i + 3, sp::inv(J2(p.la)) * (D - J2(p.lp) * xp));
  return true;
}

// Leg-singular path: t = 0 has the rod of leg 1 in the plane (x_p, z).
bool leg_path_state(double t, DeltaState& st) {
  const DeltaParams p{};
  st = DeltaState{};
  const J2 T = sp::param(t);
  const J2 q = sp::poly(T, 1.0, 0.2, 0.1);
  const J2 chi = sp::poly(T, 1.75, -0.1);
  const J2 psi = sp::poly(T, 0.0, 1.0, -0.4);
  const V3 z = jv(axis(0));
  const V3 xp = sp::cos(q) * jv(radial(0)) + sp::sin(q) * jv(down_dir(0));
  const V3 yp = sp::cross(z, xp);
  const V3 xa = sp::cos(psi) * (sp::cos(chi) * xp + sp::sin(chi) * z) + sp::sin(psi) * yp;
  const V3 pos = jv(base_point(0)) + J2(p.lp) * xp + J2(p.la) * xa - jv(attach(0));
  sp::put3(st, 0, xp);
  sp::put3(st, 3, xa);
  sp::put3(st, 18, pos);
  return leg_ik(1, pos + jv(attach(1)), +1.0, p, st) && leg_ik(2, pos + jv(attach(2)), +1.0, p, st);
}

// The pose with the three rods vertical (cos q = −(rb − rp)/lp on every leg).
Vec3 parallel_rods_pose(const DeltaParams& p) {
  const double cq = -0.15 / p.lp, sq = std::sqrt(1.0 - cq * cq);
  return Vec3(0.0, 0.0, -(p.lp * sq + p.la));
}
constexpr double inside = -1.0;  // elbow-inside branch reaches the parallel-rods pose

bool platform_path_state(double t, DeltaState& st) {
  const DeltaParams p{};
  st = DeltaState{};
  const Vec3 p0 = parallel_rods_pose(p);
  const J2 T = sp::param(t);
  const V3 pos{sp::poly(T, p0.x(), 0.10, 0.3), sp::poly(T, p0.y(), 0.05, -0.2), sp::poly(T, p0.z(), 0.15, 0.4)};
  sp::put3(st, 18, pos);
  for (int i = 0; i < n_legs; ++i)
    if (!leg_ik(i, pos + jv(attach(i)), inside, p, st)) return false;
  return true;
}

}  // namespace

TEST_CASE("delta kernel: a trajectory through a leg singularity (rod of leg 1 perpendicular to y_p)",
          "[physics][delta][status][singular_path]") {
  sp::PathSpec spec;
  spec.label = "delta, rod 1 perpendicular to y_p1 (x_a1 in the plane of x_p1 and z1)";
  spec.t_lo = -0.15;  // below about -0.24 legs 2, 3 no longer reach
  spec.t_hi = 0.3;
  spec.t_star = 0.0;
  spec.kind = 1;
  sp::check_path<3>(spec, [](double t, sp::Eval<3>& e) {
    DeltaState st;
    e.built = leg_path_state(t, st);
    if (e.built) evaluate(st, e);
  });
  // The jets give a closed, consistent state: every leg closes and the
  // velocity closure of the regular legs holds.
  for (int k = 0; k <= 100; ++k) {
    DeltaState st;
    REQUIRE(leg_path_state(-0.15 + 0.0045 * k, st));
    double ml, mp;
    measures(st, ml, mp);
    CHECK(mp > 0.05);
    const DeltaParams p{};
    const Vec3 pos = load3(st.s.data(), 18), v = load3(st.sd.data(), 18);
    for (int i = 0; i < n_legs; ++i) {
      const Vec3 xp = load3(st.s.data(), 6 * i), xa = load3(st.s.data(), 6 * i + 3);
      const Vec3 xpd = load3(st.sd.data(), 6 * i), xad = load3(st.sd.data(), 6 * i + 3);
      CHECK((base_point(i) + p.lp * xp + p.la * xa - pos - attach(i)).norm() < 1e-14);
      CHECK((p.lp * xpd + p.la * xad - v).norm() < 1e-13);
      if (i > 0) CHECK(std::abs(xa.dot(axis(i).cross(xp))) > 0.2);  // legs 2, 3 regular
    }
  }
}

TEST_CASE("delta kernel: a trajectory through a platform singularity (three rods parallel)",
          "[physics][delta][status][singular_path]") {
  const DeltaParams p{};
  {
    // The path's t = 0 is the parallel-rods pose of the elbow-inside branch.
    DeltaState st;
    REQUIRE(platform_path_state(0.0, st));
    const double cq = -0.15 / p.lp, sq = std::sqrt(1.0 - cq * cq);
    for (int i = 0; i < n_legs; ++i) {
      CHECK((load3(st.s.data(), 6 * i) - (cq * radial(i) + sq * down_dir(i))).norm() < 1e-14);
      CHECK((load3(st.s.data(), 6 * i + 3) + Vec3::UnitZ()).norm() < 1e-14);
    }
  }
  sp::PathSpec spec;
  spec.label = "delta, rods parallel (vertical), rank A = 1";
  spec.t_lo = -0.3;
  spec.t_hi = 0.3;
  spec.t_star = 0.0;
  spec.kind = 2;
  sp::check_path<3>(spec, [](double t, sp::Eval<3>& e) {
    DeltaState st;
    e.built = platform_path_state(t, st);
    if (e.built) evaluate(st, e);
  });
  for (int k = 0; k <= 100; ++k) {
    DeltaState st;
    REQUIRE(platform_path_state(-0.3 + 0.006 * k, st));
    double ml, mp;
    measures(st, ml, mp);
    CHECK(ml > 0.1);
  }
}
