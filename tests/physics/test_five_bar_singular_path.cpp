// The five-bar kernel along trajectories THROUGH its two kinds of
// singularity (docs/kernel-api.md; the machinery is singular_path.hpp):
//  * leg singular: leg 1 is driven in joint space (q1(t), elbow angle
//    e(t) = φ1 − q1 through 0: the distal link a1 aligned with p1, elbow
//    stretched), the end effector follows by forward kinematics of leg 1 and
//    leg 2 by its own inverse kinematics, all in jets (exact rates and
//    accelerations, also at the stretched pose where the velocity closure of
//    leg 1 cannot be solved);
//  * platform singular: the end effector on a parabola E(t) crossing the
//    curve where the two distal links are aligned (A1, E, A2 collinear, E
//    below the elbows), states from the model's inverse kinematics.
// Measures computed here from the state arrays: leg |κ|/‖g‖ = |x_a·(z × x_p)|/|x_p|,
// platform |det| of A with unit-norm columns = |x_a1 × x_a2| / (|x_a1| |x_a2|).
#include "kernel_access.hpp"
#include "five_bar_model.hpp"

#include <catch2/catch.hpp>

#include "singular_path.hpp"

#include <cmath>

using namespace kedyn_physics::five_bar;
namespace sp = kedyn_physics::singular_path;
using sp::J2;
using sp::V3;

namespace {

double cross2(const double* a, const double* b) { return a[0] * b[1] - a[1] * b[0]; }
double norm2(const double* a) { return std::hypot(a[0], a[1]); }

// The test's own measures, from the state arrays only.
void measures(const FiveBarState& st, double& m_leg, double& m_plat) {
  m_leg = HUGE_VAL;
  for (int i = 0; i < 2; ++i) {
    const double* xp = &st.s[6 * i];
    const double* xa = &st.s[6 * i + 3];
    m_leg = std::min(m_leg, std::abs(cross2(xp, xa)) / norm2(xp));
  }
  m_plat = std::abs(cross2(&st.s[3], &st.s[9])) / (norm2(&st.s[3]) * norm2(&st.s[9]));
}

void evaluate(const FiveBarState& st, sp::Eval<2>& e) {
  const FiveBarParams p{};
  measures(st, e.m_leg, e.m_plat);
  e.st_cpp = kernel_idm(st, p, e.g);
  e.st_c = kernel_idm_c(st, p, e.gc);
  e.st_ref = reference_idm_state(st, p, e.gr);
}

// Leg i's closed-form inverse kinematics in jets (circle intersection; the
// same elbow branches as the model: leg 1 +1, leg 2 −1).
bool leg_ik(int i, const V3& E, const FiveBarParams& p, FiveBarState& st) {
  const V3 P = sp::vec(base_x[i], base_y[i], 0.0);
  const V3 D = E - P;
  const J2 r = sp::norm(D);
  if (!(r.v < p.lp + p.la) || !(r.v > std::abs(p.la - p.lp))) return false;
  const J2 a = (J2(p.lp * p.lp - p.la * p.la) + r * r) / (2.0 * r);
  const J2 h = sp::sqrt(J2(p.lp * p.lp) - a * a);
  const V3 u = sp::inv(r) * D;
  const V3 n = {-u.y, u.x, J2(0.0)};
  const V3 A = P + a * u + (default_branch[i] * h) * n;
  sp::put3(st, 6 * i, sp::inv(J2(p.lp)) * (A - P));
  sp::put3(st, 6 * i + 3, sp::inv(J2(p.la)) * (E - A));
  return true;
}

// Leg-singular path: t = 0 is the stretched leg 1.
bool leg_path_state(double t, FiveBarState& st) {
  const FiveBarParams p{};
  st = FiveBarState{};
  const J2 T = sp::param(t);
  const J2 q1 = sp::poly(T, 1.0, -0.3, 0.3);
  const J2 e = sp::poly(T, 0.0, 1.0, -0.5, 0.2);
  const J2 phi1 = q1 + e;
  const V3 xp{sp::cos(q1), sp::sin(q1), J2(0.0)};
  const V3 xa{sp::cos(phi1), sp::sin(phi1), J2(0.0)};
  const V3 E = sp::vec(base_x[0], base_y[0], 0.0) + J2(p.lp) * xp + J2(p.la) * xa;
  sp::put3(st, 0, xp);
  sp::put3(st, 3, xa);
  return leg_ik(1, E, p, st);
}

// Platform-singular path: a parabola through the aligned-distal-links curve.
bool platform_path_state(double t, FiveBarState& st) {
  const FiveBarParams p{};
  const Vec2 E(0.02 + 0.05 * t + 0.1 * t * t, 0.112 - 0.1 * t + 0.2 * t * t);
  const Vec2 Ed(0.05 + 0.2 * t, -0.1 + 0.4 * t);
  const Vec2 Edd(0.2, 0.4);
  return inverse_kinematics(E, Ed, Edd, p, st);
}

}  // namespace

TEST_CASE("five_bar kernel: a trajectory through a leg singularity (stretched elbow of leg 1)",
          "[physics][five_bar][status][singular_path]") {
  sp::PathSpec spec;
  spec.label = "five_bar, leg 1 stretched (x_a1 = x_p1)";
  spec.t_lo = -0.3;
  spec.t_hi = 0.3;
  spec.t_star = 0.0;
  spec.kind = 1;
  const auto s = sp::check_path<2>(spec, [](double t, sp::Eval<2>& e) {
    FiveBarState st;
    e.built = leg_path_state(t, st);
    if (e.built) evaluate(st, e);
  });
  // Along the path, only leg 1 approaches its singularity: the platform stays regular.
  for (int k = 0; k <= 100; ++k) {
    FiveBarState st;
    REQUIRE(leg_path_state(-0.3 + 0.006 * k, st));
    double ml, mp;
    measures(st, ml, mp);
    CHECK(mp > 0.05);
    CHECK(std::abs(cross2(&st.s[6], &st.s[9])) > 0.05);  // leg 2 regular
  }
  CHECK(s.singular > 0);
}

TEST_CASE("five_bar kernel: a trajectory through a platform singularity (distal links aligned)",
          "[physics][five_bar][status][singular_path]") {
  auto signed_det = [](double t) {
    FiveBarState st;
    REQUIRE(platform_path_state(t, st));
    return cross2(&st.s[3], &st.s[9]);
  };
  sp::PathSpec spec;
  spec.label = "five_bar, distal links aligned (x_a1 || x_a2)";
  spec.t_lo = -0.25;
  spec.t_hi = 0.25;
  spec.t_star = sp::bisect_root(signed_det, -0.1, 0.1);
  spec.kind = 2;
  sp::check_path<2>(spec, [](double t, sp::Eval<2>& e) {
    FiveBarState st;
    e.built = platform_path_state(t, st);
    if (e.built) evaluate(st, e);
  });
  for (int k = 0; k <= 100; ++k) {
    FiveBarState st;
    REQUIRE(platform_path_state(-0.25 + 0.005 * k, st));
    double ml, mp;
    measures(st, ml, mp);
    CHECK(ml > 0.05);  // both legs regular along the path
  }
}
