// The Orthoglide kernel along trajectories THROUGH its two kinds of
// singularity (docs/kernel-api.md; the machinery is singular_path.hpp):
//  * leg singular: leg 1 is driven in joint space: slider d1(t) and the bar
//    direction x_1 = cos ψ (cos χ e_y + sin χ e_z) + sin ψ u_1 with ψ(t)
//    through 0 (the bar crosses the plane perpendicular to its slider,
//    κ = x_1·u_1 = 0, passing from the forward to the backward root); the
//    platform follows from leg 1's forward kinematics, legs 2 and 3 from their
//    own inverse kinematics (forward root), all in jets (exact rates and
//    accelerations, also at ψ = 0 where leg 1's velocity closure fails);
//  * platform singular: the platform moves along the diagonal p = s (1, 1, −1)
//    through s* = −L/√6, where the bars are (2, −1, −1)/√6 and its permutations
//    in the frame (e_x, e_y, −e_z): they sum to 0, so they are coplanar
//    (det A = 0 with rank 2, a simple root); states from the model's inverse
//    kinematics, the bars regular (κ = 2/√6).
// Measures computed here from the state arrays: leg |κ|/‖g‖ = |x_i·u_i|/|u_i|
// (g = u_i, the slider direction); platform |det(x_1, x_2, x_3)| of the
// unit-norm columns (A's columns are x_i/κ_i).
#include "orthoglide_kernel_access.hpp"
#include "orthoglide_model.hpp"

#include <catch2/catch.hpp>

#include "singular_path.hpp"

#include <cmath>

using namespace kedyn_physics::orthoglide;
namespace sp = kedyn_physics::singular_path;
using sp::J2;
using sp::V3;

namespace {

V3 jv(const Vec3& a) { return sp::vec(a.x(), a.y(), a.z()); }
Vec3 bar(const OrthoglideState& st, int i) {
  return Vec3(st.s[off_x(i)], st.s[off_x(i) + 1], st.s[off_x(i) + 2]);
}

void measures(const OrthoglideState& st, double& m_leg, double& m_plat) {
  m_leg = HUGE_VAL;
  Mat3 C;
  for (int i = 0; i < 3; ++i) {
    m_leg = std::min(m_leg, std::abs(bar(st, i).dot(axis(i))) / axis(i).norm());
    C.col(i) = bar(st, i).normalized();
  }
  m_plat = std::abs(C.determinant());
}

double signed_det(const OrthoglideState& st) {
  Mat3 C;
  for (int i = 0; i < 3; ++i) C.col(i) = bar(st, i).normalized();
  return C.determinant();
}

void evaluate(const OrthoglideState& st, sp::Eval<3>& e) {
  const OrthoglideParams p{};
  measures(st, e.m_leg, e.m_plat);
  e.st_cpp = kernel_idm(st, p, e.g);
  e.st_c = kernel_idm_c(st, p, e.gc);
  e.st_ref = reference_idm_state(st, p, e.gr);
}

// Leg i's inverse kinematics in jets from the platform position (sphere–line
// intersection, forward root d = t − √h², as the model).
bool leg_ik(int i, const V3& pos, const OrthoglideParams& p, OrthoglideState& st) {
  const V3 u = jv(axis(i));
  const V3 D = pos + jv(attach(i)) - jv(base(i));
  const J2 t = sp::dot(u, D);
  const J2 h2 = J2(p.L * p.L) - (sp::dot(D, D) - t * t);
  if (!(h2.v > 0.0)) return false;
  const J2 d = t - sp::sqrt(h2);
  sp::put1(st, off_d(i), d);
  sp::put3(st, off_x(i), sp::inv(J2(p.L)) * (D - d * u));
  return true;
}

// Leg-singular path: t = 0 has bar 1 perpendicular to its slider.
bool leg_path_state(double t, OrthoglideState& st) {
  const OrthoglideParams p{};
  st = OrthoglideState{};
  const J2 T = sp::param(t);
  const J2 d1 = sp::poly(T, 0.664, 0.1, 0.2);
  const J2 chi = sp::poly(T, 2.35, 0.3);
  const J2 psi = sp::poly(T, 0.0, 1.0, -0.3);
  const V3 x1 = sp::cos(psi) * (sp::cos(chi) * sp::vec(0, 1, 0) + sp::sin(chi) * sp::vec(0, 0, 1)) +
                sp::sin(psi) * jv(axis(0));
  const V3 pos = jv(base(0)) + d1 * jv(axis(0)) + J2(p.L) * x1 - jv(attach(0));
  sp::put1(st, off_d(0), d1);
  sp::put3(st, off_x(0), x1);
  sp::put3(st, off_pos, pos);
  return leg_ik(1, pos, p, st) && leg_ik(2, pos, p, st);
}

// Platform-singular path along the diagonal (1, 1, −1), with a transverse bend.
bool platform_path_state(double t, OrthoglideState& st) {
  const OrthoglideParams p{};
  const double s0 = -p.L / std::sqrt(6.0);
  const Vec3 dir(1.0, 1.0, -1.0), bend(0.1, -0.2, 0.05);
  const Vec3 pos = (s0 + 0.15 * t) * dir + t * t * bend;
  const Vec3 v = 0.15 * dir + 2.0 * t * bend, a = 2.0 * bend;
  return inverse_kinematics(pos, v, a, p, st);
}

}  // namespace

TEST_CASE("orthoglide kernel: a trajectory through a leg singularity (bar 1 perpendicular to its slider)",
          "[physics][orthoglide][status][singular_path]") {
  sp::PathSpec spec;
  spec.label = "orthoglide, bar 1 perpendicular to slider 1";
  // Beyond this interval leg 2 loses reach (t < -0.27) or the bars become
  // coplanar (t ≈ 0.24): the path stays clear of both.
  spec.t_lo = -0.2;
  spec.t_hi = 0.15;
  spec.t_star = 0.0;
  spec.kind = 1;
  sp::check_path<3>(spec, [](double t, sp::Eval<3>& e) {
    OrthoglideState st;
    e.built = leg_path_state(t, st);
    if (e.built) evaluate(st, e);
  });
  const OrthoglideParams p{};
  for (int k = 0; k <= 100; ++k) {
    OrthoglideState st;
    REQUIRE(leg_path_state(-0.2 + 0.0035 * k, st));
    double ml, mp;
    measures(st, ml, mp);
    CHECK(mp > 0.1);
    const Vec3 pos(st.s[off_pos], st.s[off_pos + 1], st.s[off_pos + 2]);
    const Vec3 v(st.sd[off_pos], st.sd[off_pos + 1], st.sd[off_pos + 2]);
    for (int i = 0; i < 3; ++i) {
      const Vec3 xd(st.sd[off_x(i)], st.sd[off_x(i) + 1], st.sd[off_x(i) + 2]);
      // closure and velocity closure of every leg (consistent state)
      CHECK((base(i) + st.s[off_d(i)] * axis(i) + p.L * bar(st, i) - pos - attach(i)).norm() < 1e-14);
      CHECK((st.sd[off_d(i)] * axis(i) + p.L * xd - v).norm() < 1e-13);
      if (i > 0) CHECK(std::abs(bar(st, i).dot(axis(i))) > 0.3);  // legs 2, 3 regular
    }
  }
}

TEST_CASE("orthoglide kernel: a trajectory through a platform singularity (bars coplanar)",
          "[physics][orthoglide][status][singular_path]") {
  auto f = [](double t) {
    OrthoglideState st;
    REQUIRE(platform_path_state(t, st));
    return signed_det(st);
  };
  sp::PathSpec spec;
  spec.label = "orthoglide, bars coplanar on the diagonal";
  spec.t_lo = -0.3;
  spec.t_hi = 0.3;
  spec.t_star = sp::bisect_root(f, -0.1, 0.1);
  spec.kind = 2;
  CHECK(std::abs(spec.t_star) < 1e-14);  // s* = −L/√6 analytically
  sp::check_path<3>(spec, [](double t, sp::Eval<3>& e) {
    OrthoglideState st;
    e.built = platform_path_state(t, st);
    if (e.built) evaluate(st, e);
  });
  for (int k = 0; k <= 100; ++k) {
    OrthoglideState st;
    REQUIRE(platform_path_state(-0.3 + 0.006 * k, st));
    double ml, mp;
    measures(st, ml, mp);
    CHECK(ml > 0.1);
  }
}
