// Proves the oracle before it judges the kernel: the inverse kinematics is
// consistent (closure, finite differences), the hand-written reference of the
// paper's method satisfies the power balance along a trajectory, and agrees
// with an independent minimal-coordinate virtual-work model, statically and
// dynamically. Links only Eigen and Catch2.
#include "five_bar_model.hpp"
#include "physics_checks.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::five_bar;

namespace {

int ref_idm(const FiveBarState& x, const FiveBarParams& p, double gamma[2]) {
  return reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, gamma);
}

double vmax3(const std::array<double, 12>& a, int o) {
  return std::max({std::abs(a[o]), std::abs(a[o + 1]), std::abs(a[o + 2])});
}

}  // namespace

TEST_CASE("inverse kinematics: closure, unit directions, rates by finite differences",
          "[physics][five_bar][ik]") {
  std::mt19937 rng(20240611u);
  const FiveBarParams params[] = {FiveBarParams{}, perturbed_params(rng, 0.2)};
  const Lissajous trajs[] = {Lissajous{}, Lissajous{}.scaled_speed(4.0)};
  double max_closure = 0.0, max_fd_sd = 0.0, max_fd_sdd = 0.0, max_jac = 0.0, max_fk = 0.0;
  for (const FiveBarParams& p : params) {
    for (const Lissajous& traj : trajs) {
      for (int k = 0; k < 100; ++k) {
        const double t = 0.037 * k;
        FiveBarState st;
        REQUIRE(traj.state(t, p, st));
        REQUIRE(st.leg_cond[0] > 0.1);
        REQUIRE(st.leg_cond[1] > 0.1);
        REQUIRE(st.platform_cond > 0.1);
        for (int i = 0; i < 2; ++i) {
          const int op = 6 * i, oa = op + 3;
          const Vec2 xp(st.s[op], st.s[op + 1]), xa(st.s[oa], st.s[oa + 1]);
          REQUIRE(std::abs(xp.norm() - 1.0) < 1e-15);
          REQUIRE(std::abs(xa.norm() - 1.0) < 1e-15);
          REQUIRE(st.s[op + 2] == 0.0);
          REQUIRE(st.s[oa + 2] == 0.0);
          const Vec2 Ecl = Vec2(base_x[i], base_y[i]) + p.lp * xp + p.la * xa;
          max_closure = std::max(max_closure, (Ecl - st.E).norm());
          // ẋ ⊥ x and ẍ·x = −|ẋ|² (unit vectors).
          const Vec2 xpd(st.sd[op], st.sd[op + 1]), xpdd(st.sdd[op], st.sdd[op + 1]);
          REQUIRE(std::abs(xp.dot(xpd)) < 1e-13);
          REQUIRE(std::abs(xp.dot(xpdd) + xpd.squaredNorm()) < 1e-12);
        }
        // Rates of the state arrays against 8th-order differences of the IK.
        const double h = 1e-3;
        FiveBarState yp[4], ym[4];
        for (int j = 1; j <= 4; ++j) {
          REQUIRE(traj.state(t + j * h, p, yp[j - 1]));
          REQUIRE(traj.state(t - j * h, p, ym[j - 1]));
        }
        for (int j = 0; j < 12; ++j) {
          double sp[4], sm[4], dp[4], dm[4];
          for (int m = 0; m < 4; ++m) {
            sp[m] = yp[m].s[j]; sm[m] = ym[m].s[j];
            dp[m] = yp[m].sd[j]; dm[m] = ym[m].sd[j];
          }
          const double scale_sd = std::max(vmax3(st.sd, 3 * (j / 3)), 1e-3);
          const double scale_sdd = std::max(vmax3(st.sdd, 3 * (j / 3)), 1e-3);
          max_fd_sd = std::max(max_fd_sd, std::abs(diff8(sp, sm, h) - st.sd[j]) / scale_sd);
          max_fd_sdd = std::max(max_fd_sdd, std::abs(diff8(dp, dm, h) - st.sdd[j]) / scale_sdd);
        }
        // Jacobian: Ė = J_E q̇, and J_E against differences of the forward kinematics.
        const FiveBarJacobians J = five_bar_jacobians(st, p);
        const Vec2 qd(st.qd[0], st.qd[1]);
        max_jac = std::max(max_jac, (J.JE * qd - st.Ed).norm() / std::max(st.Ed.norm(), 1e-12));
        const double side = assembly_side(st, p);
        REQUIRE((forward_kinematics(st.q[0], st.q[1], p, side) - st.E).norm() < 1e-14);
        for (int c = 0; c < 2; ++c) {
          for (int r = 0; r < 2; ++r) {
            auto fk = [&](double d) {
              return forward_kinematics(st.q[0] + (c == 0 ? d : 0.0), st.q[1] + (c == 1 ? d : 0.0), p, side)(r);
            };
            max_fk = std::max(max_fk, std::abs(central_diff8(fk, 0.0, 1e-3) - J.JE(r, c)) / J.JE.cwiseAbs().maxCoeff());
          }
        }
      }
    }
  }
  std::printf("[ik] closure<=%.2e m  |FD(s)-sd|rel<=%.2e  |FD(sd)-sdd|rel<=%.2e  |J_E qd-Ed|rel<=%.2e  |FD(FK)-J_E|rel<=%.2e\n",
              max_closure, max_fd_sd, max_fd_sdd, max_jac, max_fk);
  CHECK(max_closure < 1e-15);
  CHECK(max_fd_sd < 1e-9);
  CHECK(max_fd_sdd < 1e-9);
  CHECK(max_jac < 1e-13);
  CHECK(max_fk < 1e-9);
}

TEST_CASE("reference: power balance along a trajectory", "[physics][five_bar][power]") {
  const FiveBarParams def{};
  FiveBarParams g_off = def;
  g_off.g0 = 0.0;
  struct Case { const char* name; FiveBarParams p; };
  const Case cases[] = {
      {"defaults (friction + rotor on)", def},
      {"friction off, rotor on", def.without_friction()},
      {"friction off, rotor off", def.without_friction().without_rotor()},
      {"friction on, rotor off", def.without_rotor()},
      {"g0 = 0, friction + rotor on", g_off},
      {"g0 = 0, friction off, rotor off", g_off.without_friction().without_rotor()},
  };
  const Lissajous trajs[] = {Lissajous{}, Lissajous{}.scaled_speed(4.0)};
  const char* tnames[] = {"x1", "x4"};
  for (const Case& c : cases) {
    for (int k = 0; k < 2; ++k) {
      const PowerStats s = power_balance(ref_idm, trajs[k], c.p);
      char label[128];
      std::snprintf(label, sizeof label, "ref, %s, speed %s", c.name, tnames[k]);
      print_power_stats(label, s);
      INFO(label);
      CHECK(s.failed_states == 0);
      CHECK(s.samples == power_samples);
      CHECK(s.max_rel < 1e-6);
    }
  }
}

TEST_CASE("reference vs virtual work: static gravity torque at rest",
          "[physics][five_bar][static]") {
  std::mt19937 rng(7u);
  double worst = 0.0;
  for (int pset = 0; pset < 3; ++pset) {
    const FiveBarParams p = pset == 0 ? FiveBarParams{} : perturbed_params(rng, 0.3);
    for (int n = 0; n < 200; ++n) {
      FiveBarState st;
      REQUIRE(random_state(rng, p, st, 0.0, 0.0));  // Ė = Ë = 0
      for (double v : st.sd) REQUIRE(v == 0.0);
      for (double v : st.sdd) REQUIRE(v == 0.0);
      double gamma[2];
      REQUIRE(ref_idm(st, p, gamma) == 0);
      const Vec2 G = static_gravity_torque(st, p);
      const double gv[2] = {G(0), G(1)};
      worst = std::max(worst, rel_dev2(gamma, gv));
    }
  }
  // Home configuration, defaults: also a readable number.
  FiveBarState home;
  REQUIRE(inverse_kinematics(Vec2(0.0, 0.25), Vec2::Zero(), Vec2::Zero(), FiveBarParams{}, home));
  double gh[2];
  REQUIRE(ref_idm(home, FiveBarParams{}, gh) == 0);
  const Vec2 Gh = static_gravity_torque(home, FiveBarParams{});
  std::printf("[static] ref vs virtual work: max rel dev %.3e; home: ref (%.15f, %.15f) vw (%.15f, %.15f) N m\n",
              worst, gh[0], gh[1], Gh(0), Gh(1));
  CHECK(worst < 1e-12);
  // Symmetric robot at the symmetric pose: Γ1 = −Γ2.
  CHECK(std::abs(gh[0] + gh[1]) < 1e-14);
}

TEST_CASE("reference vs virtual work: full dynamics on random states",
          "[physics][five_bar][dynamics]") {
  std::mt19937 rng(99u);
  double worst = 0.0;
  for (int pset = 0; pset < 4; ++pset) {
    FiveBarParams p = pset == 0 ? FiveBarParams{} : perturbed_params(rng, 0.3);
    if (pset == 3) p = p.without_friction();
    for (int n = 0; n < 200; ++n) {
      FiveBarState st;
      REQUIRE(random_state(rng, p, st));
      double gamma[2];
      REQUIRE(ref_idm(st, p, gamma) == 0);
      const Vec2 G = virtual_work_idm(st, p);
      const double gv[2] = {G(0), G(1)};
      worst = std::max(worst, rel_dev2(gamma, gv));
    }
  }
  std::printf("[dynamics] ref vs virtual-work IDM: max rel dev %.3e over 800 states\n", worst);
  CHECK(worst < 1e-11);
}

TEST_CASE("reference: singular states give a status and zero torques",
          "[physics][five_bar][status]") {
  const FiveBarParams p{};
  // Leg 1 stretched (x_a1 = x_p1): κ1 = 0 exactly.
  {
    const Vec2 u(0.5, std::sqrt(0.75));
    const Vec2 E = Vec2(base_x[0], 0.0) + (p.lp + p.la) * u;
    FiveBarState st;
    REQUIRE(inverse_kinematics(E + Vec2(0.0, -1e-3), Vec2::Zero(), Vec2::Zero(), p, st));
    st.s[0] = st.s[3] = u.x();
    st.s[1] = st.s[4] = u.y();
    double gamma[2] = {1.0, 1.0};
    CHECK(reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), p, gamma) == 1);
    CHECK(gamma[0] == 0.0);
    CHECK(gamma[1] == 0.0);
  }
  // Both distal bars along +y, common elbow above the origin: x_a1 = x_a2.
  {
    FiveBarState st;
    const double ay = std::sqrt(p.lp * p.lp - 0.01);
    const Vec2 xp1 = Vec2(0.1, ay) / p.lp, xp2 = Vec2(-0.1, ay) / p.lp;
    st.s = {xp1.x(), xp1.y(), 0, 0, 1, 0, xp2.x(), xp2.y(), 0, 0, 1, 0};
    double gamma[2] = {1.0, 1.0};
    CHECK(reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), p, gamma) == 2);
    CHECK(gamma[0] == 0.0);
    CHECK(gamma[1] == 0.0);
  }
}
