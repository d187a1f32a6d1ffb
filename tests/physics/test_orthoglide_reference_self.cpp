// Proves the Orthoglide oracle before it judges the kernel: the inverse
// kinematics is consistent (closure, finite differences of s and ṡ, the
// actuator Jacobian against differences of the IK), the hand-written
// reference of the paper's method satisfies the power balance along
// trajectories, and agrees with an independent minimal-coordinate
// virtual-work model, statically and dynamically. Links only Eigen and Catch2.
#include "orthoglide_checks.hpp"
#include "orthoglide_model.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::orthoglide;

namespace {

struct RefWithGravity {
  Vec3 g;
  int operator()(const OrthoglideState& x, const OrthoglideParams& p, double gamma[3]) const {
    return reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, g, gamma);
  }
};

// Scale of the entry j of a rate array: its 1- or 3-block.
template <class Arr>
double block_scale(const Arr& a, int j) {
  if (j >= off_pos) return std::max({std::abs(a[off_pos]), std::abs(a[off_pos + 1]), std::abs(a[off_pos + 2]), 1e-3});
  const int leg = j / 4;
  if (j == off_d(leg)) return std::max(std::abs(a[j]), 1e-3);
  const int o = off_x(leg);
  return std::max({std::abs(a[o]), std::abs(a[o + 1]), std::abs(a[o + 2]), 1e-3});
}

}  // namespace

TEST_CASE("orthoglide inverse kinematics: closure, unit directions, rates by finite differences",
          "[physics][orthoglide][ik]") {
  std::mt19937 rng(20240611u);
  const OrthoglideParams params[] = {OrthoglideParams{}, perturbed_params(rng, 0.2)};
  const PlatformTrajectory trajs[] = {PlatformTrajectory{}, PlatformTrajectory{}.scaled_speed(4.0)};
  double max_closure = 0.0, max_fd_sd = 0.0, max_fd_sdd = 0.0, max_jac = 0.0, max_jac_fd = 0.0,
         min_leg = 1.0, min_plat = 1.0;
  for (const OrthoglideParams& p : params) {
    for (const PlatformTrajectory& traj : trajs) {
      for (int k = 0; k < 60; ++k) {
        const double t = 0.053 * k;
        OrthoglideState st;
        REQUIRE(traj.state(t, p, st));
        for (int i = 0; i < 3; ++i) min_leg = std::min(min_leg, st.leg_cond[i]);
        min_plat = std::min(min_plat, st.platform_cond);
        const Vec3 pp(st.s[off_pos], st.s[off_pos + 1], st.s[off_pos + 2]);
        for (int i = 0; i < 3; ++i) {
          const Vec3 x(st.s[off_x(i)], st.s[off_x(i) + 1], st.s[off_x(i) + 2]);
          const Vec3 xd(st.sd[off_x(i)], st.sd[off_x(i) + 1], st.sd[off_x(i) + 2]);
          const Vec3 xdd(st.sdd[off_x(i)], st.sdd[off_x(i) + 1], st.sdd[off_x(i) + 2]);
          REQUIRE(std::abs(x.norm() - 1.0) < 1e-15);
          REQUIRE(std::abs(x.dot(xd)) < 1e-13);
          REQUIRE(std::abs(x.dot(xdd) + xd.squaredNorm()) < 1e-11);
          REQUIRE(st.s[off_d(i)] > 0.0);
          const Vec3 closure = base(i) + st.s[off_d(i)] * axis(i) + p.L * x;
          max_closure = std::max(max_closure, (closure - (pp + attach(i))).norm());
        }
        // Rates of the state arrays against 8th-order differences of the IK
        // (s, ṡ and s̈ share one layout).
        const double h = 1e-3;
        OrthoglideState yp[4], ym[4];
        for (int j = 1; j <= 4; ++j) {
          REQUIRE(traj.state(t + j * h, p, yp[j - 1]));
          REQUIRE(traj.state(t - j * h, p, ym[j - 1]));
        }
        for (int j = 0; j < n_rate; ++j) {
          double sp[4], sm[4], dp[4], dm[4];
          for (int m = 0; m < 4; ++m) {
            sp[m] = yp[m].s[j]; sm[m] = ym[m].s[j];
            dp[m] = yp[m].sd[j]; dm[m] = ym[m].sd[j];
          }
          max_fd_sd = std::max(max_fd_sd, std::abs(diff8(sp, sm, h) - st.sd[j]) / block_scale(st.sd, j));
          max_fd_sdd = std::max(max_fd_sdd, std::abs(diff8(dp, dm, h) - st.sdd[j]) / block_scale(st.sdd, j));
        }
        // Actuator Jacobian: ḋ = J v, and against differences of the IK positions.
        const OrthoglideJacobians J = orthoglide_jacobians(st, p);
        const Vec3 dd(st.dd[0], st.dd[1], st.dd[2]);
        max_jac = std::max(max_jac, (J.J * st.v - dd).norm() / std::max(dd.norm(), 1e-12));
        for (int c = 0; c < 3; ++c) {
          for (int i = 0; i < 3; ++i) {
            auto d_of = [&](double e) {
              OrthoglideState y;
              const bool ok = inverse_kinematics(st.p + e * Vec3::Unit(c), Vec3::Zero(), Vec3::Zero(), p, y);
              return ok ? y.d[i] : HUGE_VAL;
            };
            max_jac_fd = std::max(max_jac_fd, std::abs(central_diff8(d_of, 0.0, 1e-4) - J.J(i, c)) /
                                                  J.J.cwiseAbs().maxCoeff());
          }
        }
        // Body velocities (energy side) against differences of body positions.
        const BodyMotion b = body_motion(st, p);
        for (int i = 0; i < 3; ++i) {
          for (int c = 0; c < 3; ++c) {
            double cp[4], cm[4], bp[4], bm[4];
            for (int m = 0; m < 4; ++m) {
              cp[m] = body_motion(yp[m], p).S_c[i](c); cm[m] = body_motion(ym[m], p).S_c[i](c);
              bp[m] = body_motion(yp[m], p).S_b[i](c); bm[m] = body_motion(ym[m], p).S_b[i](c);
            }
            max_fd_sd = std::max(max_fd_sd, std::abs(diff8(cp, cm, h) - b.v_c[i](c)) / std::max(b.v_c[i].norm(), 1e-3));
            max_fd_sd = std::max(max_fd_sd, std::abs(diff8(bp, bm, h) - b.v_b[i](c)) / std::max(b.v_b[i].norm(), 1e-3));
          }
        }
      }
    }
  }
  std::printf("[orthoglide ik] closure<=%.2e m  |FD(s)-sd|rel<=%.2e  |FD(sd)-sdd|rel<=%.2e  |J v - dd|rel<=%.2e  "
              "|FD(IK)-J|rel<=%.2e  min leg cond %.3f  min platform cond %.3f\n",
              max_closure, max_fd_sd, max_fd_sdd, max_jac, max_jac_fd, min_leg, min_plat);
  CHECK(max_closure < 1e-15);
  CHECK(max_fd_sd < 1e-9);
  CHECK(max_fd_sdd < 1e-9);
  CHECK(max_jac < 1e-13);
  CHECK(max_jac_fd < 1e-9);
  CHECK(min_leg > 0.9);
  CHECK(min_plat > 0.8);
}

TEST_CASE("orthoglide reference: power balance along trajectories", "[physics][orthoglide][power]") {
  const OrthoglideParams def{};
  OrthoglideParams g_off = def;
  g_off.g0 = 0.0;
  struct Case { const char* name; OrthoglideParams p; Vec3 g; };
  const Case cases[] = {
      {"defaults (friction + rotor on)", def, file_gravity(def)},
      {"friction off, rotor on", def.without_friction(), file_gravity(def)},
      {"friction off, rotor off", def.without_friction().without_rotor(), file_gravity(def)},
      {"friction on, rotor off", def.without_rotor(), file_gravity(def)},
      {"g0 = 0, friction + rotor on", g_off, file_gravity(g_off)},
      {"g0 = 0, friction off, rotor off", g_off.without_friction().without_rotor(), file_gravity(g_off)},
      {"oblique g (3, -4, -8.3), defaults", def, Vec3(3.0, -4.0, -8.3)},
  };
  const PlatformTrajectory trajs[] = {PlatformTrajectory{}, PlatformTrajectory{}.scaled_speed(4.0)};
  const char* tnames[] = {"x1", "x4"};
  for (const Case& c : cases) {
    for (int k = 0; k < 2; ++k) {
      const PowerStats s = power_balance(RefWithGravity{c.g}, trajs[k], c.p, c.g);
      char label[160];
      std::snprintf(label, sizeof label, "ref, %s, speed %s", c.name, tnames[k]);
      print_power_stats(label, s);
      INFO(label);
      CHECK(s.failed_states == 0);
      CHECK(s.samples == power_samples);
      CHECK(s.max_rel < 1e-6);
    }
  }
}

TEST_CASE("orthoglide reference vs virtual work: static force at rest", "[physics][orthoglide][static]") {
  std::mt19937 rng(7u);
  double worst = 0.0;
  for (int pset = 0; pset < 3; ++pset) {
    const OrthoglideParams p = pset == 0 ? OrthoglideParams{} : perturbed_params(rng, 0.3);
    const Vec3 gs[] = {file_gravity(p), Vec3(0.6 * p.g0, 0.0, -0.8 * p.g0), Vec3(0.3, 0.5, 0.7) * p.g0};
    for (int n = 0; n < 100; ++n) {
      OrthoglideState st;
      REQUIRE(random_state(rng, p, st, 0.0, 0.0));  // v = a = 0
      for (double v : st.sd) REQUIRE(v == 0.0);
      for (double v : st.sdd) REQUIRE(v == 0.0);
      for (const Vec3& g : gs) {
        double gamma[3];
        REQUIRE(reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), p, g, gamma) == 0);
        const Vec3 G = static_force(st, p, g);
        const double gv[3] = {G(0), G(1), G(2)};
        worst = std::max(worst, rel_dev3(gamma, gv));
      }
    }
  }
  // Home, defaults: the bars are parallel to their axes, legs 1 and 2 carry no
  // vertical load, so Γ = (0, 0, −(mc + 2 mb + mP) g0).
  const OrthoglideParams def{};
  OrthoglideState home;
  REQUIRE(inverse_kinematics(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), def, home));
  double gh[3];
  REQUIRE(reference_idm(home.s.data(), home.sd.data(), home.sdd.data(), def, gh) == 0);
  const Vec3 Gh = static_force(home, def, file_gravity(def));
  const double closed3 = -(def.mc + 2.0 * def.mb + def.mP) * def.g0;
  std::printf("[orthoglide static] ref vs virtual work: max rel dev %.3e; home: ref (%.15f, %.15f, %.15f) "
              "vw (%.15f, %.15f, %.15f), closed form F3 = %.15f N\n",
              worst, gh[0], gh[1], gh[2], Gh(0), Gh(1), Gh(2), closed3);
  CHECK(worst < 1e-12);
  CHECK(std::abs(gh[0]) < 1e-14);
  CHECK(std::abs(gh[1]) < 1e-14);
  CHECK(std::abs(gh[2] - closed3) < 1e-13);
}

TEST_CASE("orthoglide reference vs virtual work: full dynamics on random states",
          "[physics][orthoglide][dynamics]") {
  std::mt19937 rng(99u);
  double worst = 0.0;
  int n_states = 0;
  for (int pset = 0; pset < 4; ++pset) {
    OrthoglideParams p = pset == 0 ? OrthoglideParams{} : perturbed_params(rng, 0.3);
    if (pset == 3) p = p.without_friction();
    for (int n = 0; n < 200; ++n) {
      OrthoglideState st;
      REQUIRE(random_state(rng, p, st));
      double gamma[3];
      REQUIRE(reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), p, gamma) == 0);
      const Vec3 G = virtual_work_idm(st, p, file_gravity(p));
      const double gv[3] = {G(0), G(1), G(2)};
      worst = std::max(worst, rel_dev3(gamma, gv));
      ++n_states;
    }
  }
  std::printf("[orthoglide dynamics] ref vs virtual-work IDM: max rel dev %.3e over %d states\n", worst, n_states);
  CHECK(worst < 1e-11);
}

TEST_CASE("orthoglide reference: singular states give a status and zero forces",
          "[physics][orthoglide][status]") {
  const OrthoglideParams p{};
  std::mt19937 rng(1u);
  // Bar 1 perpendicular to its axis: κ1 = 0 exactly.
  {
    OrthoglideState st;
    REQUIRE(random_state(rng, p, st));
    st.s[off_x(0)] = 0.0; st.s[off_x(0) + 1] = 1.0; st.s[off_x(0) + 2] = 0.0;
    double gamma[3] = {1.0, 1.0, 1.0};
    CHECK(reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), p, gamma) == 1);
    CHECK((gamma[0] == 0.0 && gamma[1] == 0.0 && gamma[2] == 0.0));
  }
  // Three coplanar bars (plane normal (0, 1, 1)), legs regular.
  {
    OrthoglideState st;
    REQUIRE(random_state(rng, p, st));
    const double r2 = std::sqrt(0.5), r3 = std::sqrt(1.0 / 3.0);
    const double xs[3][3] = {{1.0, 0.0, 0.0}, {0.0, r2, -r2}, {r3, r3, -r3}};
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) st.s[off_x(i) + c] = xs[i][c];
    double gamma[3] = {1.0, 1.0, 1.0};
    CHECK(reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), p, gamma) == 2);
    CHECK((gamma[0] == 0.0 && gamma[1] == 0.0 && gamma[2] == 0.0));
  }
}
