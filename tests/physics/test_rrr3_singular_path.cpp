// The 3-RRR kernel along trajectories THROUGH its two kinds of singularity
// (docs/kernel-api.md; the machinery is singular_path.hpp):
//  * leg singular: leg 1 is driven in joint space (q1(t), elbow angle
//    e(t) = ψ1 − q1 through 0: the distal bar a1 aligned with p1, elbow
//    stretched) while the platform turns, φ(t); the platform position follows
//    from leg 1's forward kinematics, legs 2 and 3 from their own inverse
//    kinematics, all in jets (exact rates and accelerations, also at t = 0
//    where leg 1's velocity closure cannot be solved);
//  * platform singular: the platform rotates through the angle where the
//    three distal lines become concurrent, states from the model's inverse
//    kinematics.
// Measures computed here from the state arrays: leg |κ|/‖g‖ = |x_a·(z × x_p)|/|x_p|;
// platform: |det| of A with unit-norm columns. A's column i is
// (x_a, (r_i × x_a)_z)/κ_i in SI units (r_i = R b_i); normalising each column
// removes 1/κ_i, so the measure is |det[ĉ_1 ĉ_2 ĉ_3]|, ĉ_i = (x_a, (r_i × x_a)_z) normalised.
#include "rrr3_kernel_access.hpp"
#include "rrr3_model.hpp"

#include <catch2/catch.hpp>

#include "singular_path.hpp"

#include <cmath>

using namespace kedyn_physics::rrr3;
namespace sp = kedyn_physics::singular_path;
using sp::J2;
using sp::V3;

namespace {

double cr2(const double* a, const double* b) { return a[0] * b[1] - a[1] * b[0]; }

void measures(const RRR3State& st, double& m_leg, double& m_plat) {
  m_leg = HUGE_VAL;
  Mat3 C;
  const double* R = &st.s[off_R];
  for (int i = 0; i < 3; ++i) {
    const double* xp = &st.s[off_p(i)];
    const double* xa = &st.s[off_a(i)];
    m_leg = std::min(m_leg, std::abs(cr2(xp, xa)) / std::hypot(xp[0], xp[1]));
    const double r[2] = {R[0] * attach_pt[i][0] + R[1] * attach_pt[i][1],
                         R[3] * attach_pt[i][0] + R[4] * attach_pt[i][1]};
    C.col(i) = Vec3(xa[0], xa[1], cr2(r, xa)).normalized();
  }
  m_plat = std::abs(C.determinant());
}

double signed_platform_det(const RRR3State& st) {
  Mat3 C;
  const double* R = &st.s[off_R];
  for (int i = 0; i < 3; ++i) {
    const double* xa = &st.s[off_a(i)];
    const double r[2] = {R[0] * attach_pt[i][0] + R[1] * attach_pt[i][1],
                         R[3] * attach_pt[i][0] + R[4] * attach_pt[i][1]};
    C.col(i) = Vec3(xa[0], xa[1], cr2(r, xa)).normalized();
  }
  return C.determinant();
}

void evaluate(const RRR3State& st, sp::Eval<3>& e) {
  const RRR3Params p{};
  measures(st, e.m_leg, e.m_plat);
  e.st_cpp = kernel_idm(st, p, e.g);
  e.st_c = kernel_idm_c(st, p, e.gc);
  e.st_ref = reference_idm_state(st, p, e.gr);
}

// Leg i's closed-form inverse kinematics in jets from its tip B (the model's
// elbow branch +1).
bool leg_ik(int i, const V3& B, const RRR3Params& p, RRR3State& st) {
  const V3 P = sp::vec(base_pt[i][0], base_pt[i][1], 0.0);
  const V3 D = B - P;
  const J2 r = sp::norm(D);
  if (!(r.v < p.lp + p.la) || !(r.v > std::abs(p.la - p.lp))) return false;
  const J2 c = (J2(p.lp * p.lp - p.la * p.la) + r * r) / (2.0 * r);
  const J2 h = sp::sqrt(J2(p.lp * p.lp) - c * c);
  const V3 u = sp::inv(r) * D;
  const V3 n = {-u.y, u.x, J2(0.0)};
  const V3 A = P + c * u + (default_branch[i] * h) * n;
  sp::put3(st, off_p(i), sp::inv(J2(p.lp)) * (A - P));
  sp::put3(st, off_a(i), sp::inv(J2(p.la)) * (B - A));
  return true;
}

// The platform (p, φ) in jets into the state arrays.
void put_platform(RRR3State& st, const V3& pos, const J2& phi) {
  sp::put3(st, off_pos, pos);
  const J2 c = sp::cos(phi), s = sp::sin(phi);
  for (int k = 0; k < 9; ++k) st.s[off_R + k] = 0.0;
  st.s[off_R + 0] = c.v; st.s[off_R + 1] = -s.v;
  st.s[off_R + 3] = s.v; st.s[off_R + 4] = c.v;
  st.s[off_R + 8] = 1.0;
  for (int k = 0; k < 3; ++k) st.sd[off_omega + k] = st.sdd[off_omega + k] = 0.0;
  st.sd[off_omega + 2] = phi.d;
  st.sdd[off_omega + 2] = phi.dd;
}

// Leg-singular path: t = 0 is the stretched leg 1.
bool leg_path_state(double t, RRR3State& st) {
  const RRR3Params p{};
  st = RRR3State{};
  const J2 T = sp::param(t);
  const J2 q1 = sp::poly(T, -1.6, -0.3);
  const J2 psi1 = q1 + sp::poly(T, 0.0, 1.0, -0.5);
  const J2 phi = sp::poly(T, 0.1, 0.2, 0.1);
  const V3 xp{sp::cos(q1), sp::sin(q1), J2(0.0)};
  const V3 xa{sp::cos(psi1), sp::sin(psi1), J2(0.0)};
  const V3 B1 = sp::vec(base_pt[0][0], base_pt[0][1], 0.0) + J2(p.lp) * xp + J2(p.la) * xa;
  const J2 c = sp::cos(phi), s = sp::sin(phi);
  auto rotated = [&](int i) {  // R(φ) b_i
    return V3{c * attach_pt[i][0] - s * attach_pt[i][1], s * attach_pt[i][0] + c * attach_pt[i][1], J2(0.0)};
  };
  const V3 pos = B1 - rotated(0);
  sp::put3(st, off_p(0), xp);
  sp::put3(st, off_a(0), xa);
  put_platform(st, pos, phi);
  return leg_ik(1, pos + rotated(1), p, st) && leg_ik(2, pos + rotated(2), p, st);
}

// Platform-singular path: the platform turns through the concurrent-lines angle.
bool platform_path_state(double t, RRR3State& st) {
  const RRR3Params p{};
  const Vec2 pos(0.01 + 0.02 * t, 0.005 - 0.01 * t + 0.02 * t * t);
  const Vec2 v(0.02, -0.01 + 0.04 * t), a(0.0, 0.04);
  const double phi = -0.725 + 0.8 * t + 0.3 * t * t, w = 0.8 + 0.6 * t, wd = 0.6;
  return inverse_kinematics(pos, v, a, phi, w, wd, p, st);
}

}  // namespace

TEST_CASE("rrr3 kernel: a trajectory through a leg singularity (stretched elbow of leg 1)",
          "[physics][rrr3][status][singular_path]") {
  sp::PathSpec spec;
  spec.label = "rrr3, leg 1 stretched (x_a1 = x_p1)";
  spec.t_lo = -0.3;
  spec.t_hi = 0.3;
  spec.t_star = 0.0;
  spec.kind = 1;
  sp::check_path<3>(spec, [](double t, sp::Eval<3>& e) {
    RRR3State st;
    e.built = leg_path_state(t, st);
    if (e.built) evaluate(st, e);
  });
  // Only leg 1 approaches its singularity; legs 2, 3 and the platform stay regular.
  for (int k = 0; k <= 100; ++k) {
    RRR3State st;
    REQUIRE(leg_path_state(-0.3 + 0.006 * k, st));
    double ml, mp;
    measures(st, ml, mp);
    CHECK(mp > 0.02);
    for (int i = 1; i < 3; ++i) CHECK(std::abs(cr2(&st.s[off_p(i)], &st.s[off_a(i)])) > 0.3);
  }
}

TEST_CASE("rrr3 kernel: a trajectory through a platform singularity (distal lines concurrent)",
          "[physics][rrr3][status][singular_path]") {
  auto f = [](double t) {
    RRR3State st;
    REQUIRE(platform_path_state(t, st));
    return signed_platform_det(st);
  };
  sp::PathSpec spec;
  spec.label = "rrr3, distal lines concurrent";
  spec.t_lo = -0.3;
  spec.t_hi = 0.3;
  spec.t_star = sp::bisect_root(f, -0.1, 0.1);
  spec.kind = 2;
  sp::check_path<3>(spec, [](double t, sp::Eval<3>& e) {
    RRR3State st;
    e.built = platform_path_state(t, st);
    if (e.built) evaluate(st, e);
  });
  // At t* the three distal lines meet in one point (the geometric meaning).
  {
    RRR3State st;
    REQUIRE(platform_path_state(spec.t_star, st));
    Vec2 Bp[3], xa[3];
    for (int i = 0; i < 3; ++i) {
      Bp[i] = st.B[i];
      xa[i] = Vec2(st.s[off_a(i)], st.s[off_a(i) + 1]);
    }
    // intersection of lines 1 and 2, distance of line 3 from it
    const double s1 = cross2(Bp[1] - Bp[0], xa[1]) / cross2(xa[0], xa[1]);
    const Vec2 X = Bp[0] + s1 * xa[0];
    CHECK(std::abs(cross2(X - Bp[2], xa[2])) < 1e-12);
  }
  for (int k = 0; k <= 100; ++k) {
    RRR3State st;
    REQUIRE(platform_path_state(-0.3 + 0.006 * k, st));
    double ml, mp;
    measures(st, ml, mp);
    CHECK(ml > 0.3);
  }
}
