// The Gough–Stewart kernel along trajectories THROUGH its platform
// singularity (docs/kernel-api.md; the machinery is singular_path.hpp).
//
// No leg singularity exists on this robot: every leg is a single strut
// (u = ḋ of the last element itself), so g = x and κ = x·x = 1, and
// |κ|/‖g‖ = |x| = 1 on every consistent state. The tests therefore drive the
// platform kind only, and show that a strut never reports leg_singular, along
// the singular path and along the model's regular trajectory.
//
// Platform singular path: the yaw of a Fichter-type pose (near home) rotates
// through the angle where the 6×6 A, columns (x_i, r_i × x_i) (the transposed
// inverse Jacobian), is singular; roll, pitch and the position move too.
// States from the model's pose kinematics (euler_zyx) and strut inverse
// kinematics. Measures computed here from the state arrays: leg |x·x|/|x|;
// platform |det| of A with unit-norm columns, r_i = R b_i with R read from s.
#include "gough_stewart_kernel_access.hpp"
#include "gough_stewart_model.hpp"

#include <catch2/catch.hpp>

#include "singular_path.hpp"

#include <cmath>

using namespace kedyn_physics::gough_stewart;
namespace sp = kedyn_physics::singular_path;

namespace {

Mat6 unit_column_A(const GoughStewartState& st) {
  const Mat3 R = load_R(st.s.data());
  Mat6 A;
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 x = load3(st.s.data(), 4 * i);
    A.col(i).head<3>() = x;
    A.col(i).tail<3>() = (R * attach(i)).cross(x);
    A.col(i).normalize();
  }
  return A;
}

void measures(const GoughStewartState& st, double& m_leg, double& m_plat) {
  m_leg = HUGE_VAL;
  for (int i = 0; i < n_legs; ++i) {
    const Vec3 x = load3(st.s.data(), 4 * i);
    m_leg = std::min(m_leg, std::abs(x.dot(x)) / x.norm());  // κ = x·g, g = x
  }
  m_plat = std::abs(unit_column_A(st).partialPivLu().determinant());
}

void evaluate(const GoughStewartState& st, sp::Eval<6>& e) {
  const GoughStewartParams p{};
  measures(st, e.m_leg, e.m_plat);
  e.st_cpp = kernel_idm(st, p, e.g);
  e.st_c = kernel_idm_c(st, p, e.gc);
  e.st_ref = reference_idm_state(st, p, e.gr);
}

// Yaw sweep through the singular angle: angles and position polynomial in t.
bool platform_path_state(double t, GoughStewartState& st) {
  PoseMotion m;
  const double ang[3] = {0.02 + 0.05 * t, -0.01 + 0.04 * t * t, 1.57 + 0.5 * t + 0.2 * t * t};
  const double angd[3] = {0.05, 0.08 * t, 0.5 + 0.4 * t};
  const double angdd[3] = {0.0, 0.08, 0.4};
  m.p = Vec3(home_p[0] + 0.01 * t, home_p[1] - 0.02 * t, home_p[2] + 0.03 * t * t);
  m.v = Vec3(0.01, -0.02, 0.06 * t);
  m.a = Vec3(0.0, 0.0, 0.06);
  euler_zyx(ang, angd, angdd, m);
  return inverse_kinematics(m, st, false);
}

}  // namespace

TEST_CASE("gough_stewart kernel: a trajectory through a platform singularity (Fichter yaw)",
          "[physics][gough_stewart][status][singular_path]") {
  auto f = [](double t) {
    GoughStewartState st;
    REQUIRE(platform_path_state(t, st));
    return unit_column_A(st).partialPivLu().determinant();
  };
  sp::PathSpec spec;
  spec.label = "gough_stewart, Fichter yaw (A 6x6 singular)";
  spec.t_lo = -0.3;
  spec.t_hi = 0.3;
  spec.t_star = sp::bisect_root(f, -0.15, 0.15);
  spec.kind = 2;
  sp::check_path<6>(spec, [](double t, sp::Eval<6>& e) {
    GoughStewartState st;
    e.built = platform_path_state(t, st);
    if (e.built) evaluate(st, e);
  });
  // The struts stay far from anything leg-like: κ/|g| = 1 everywhere on the path.
  for (int k = 0; k <= 200; ++k) {
    GoughStewartState st;
    REQUIRE(platform_path_state(-0.3 + 0.003 * k, st));
    double ml, mp;
    measures(st, ml, mp);
    CHECK(std::abs(ml - 1.0) < 1e-15);
  }
}

TEST_CASE("gough_stewart kernel: a strut never reports leg_singular (kappa = x.x = 1)",
          "[physics][gough_stewart][status][singular_path]") {
  const GoughStewartParams p{};
  int checked = 0;
  // Along the singular path (including its singular samples) and along one
  // period of the model's regular trajectory: the status is never 1.
  auto check_state = [&](const GoughStewartState& st) {
    double ml, mp;
    measures(st, ml, mp);
    CHECK(std::abs(ml - 1.0) < 1e-15);
    double g[6], gc[6];
    const int s1 = kernel_idm(st, p, g), s2 = kernel_idm_c(st, p, gc);
    CHECK(s1 != 1);
    CHECK(s2 != 1);
    const int expect = sp::expected_status(ml, mp);  // -1: within 5 % of the threshold
    if (expect >= 0) CHECK(s1 == expect);
    ++checked;
  };
  {
    auto f = [](double t) {
      GoughStewartState st;
      REQUIRE(platform_path_state(t, st));
      return unit_column_A(st).partialPivLu().determinant();
    };
    const double ts = sp::bisect_root(f, -0.15, 0.15);
    for (int k = -12; k <= 12; ++k) {
      const double t = ts + (k == 0 ? 0.0 : (k > 0 ? 1.0 : -1.0) * std::pow(10.0, -std::abs(k)));
      GoughStewartState st;
      REQUIRE(platform_path_state(t, st));
      check_state(st);
    }
  }
  const PoseTrajectory traj;
  for (int k = 0; k < 400; ++k) {
    GoughStewartState st;
    REQUIRE(traj.state(traj.period() * (k + 0.5) / 400, st, false));
    check_state(st);
    double g[6], gr[6];
    REQUIRE(kernel_idm(st, p, g) == 0);
    REQUIRE(reference_idm_state(st, p, gr) == 0);
    CHECK(sp::rel_err<6>(g, gr) < 1e-11);
  }
  CHECK(checked == 425);
}
