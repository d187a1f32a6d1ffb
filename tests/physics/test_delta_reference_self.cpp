// Proves the Delta oracle before it judges the kernel: the inverse kinematics
// is consistent (closure, unit directions, finite differences of the state
// arrays, the actuator-rate map against differences of q(p)), the hand-written
// reference of the paper's method satisfies the power balance along
// trajectories, and agrees with Kane's equations in the actuated angles,
// statically and dynamically. Links only Eigen and Catch2.
#include "delta_checks.hpp"
#include "delta_model.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::delta;

namespace {

int ref_idm(const DeltaState& x, const DeltaParams& p, double gamma[3]) {
  return reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, gamma);
}

double vmax3(const std::array<double, n_rate>& a, int o) {
  return std::max({std::abs(a[o]), std::abs(a[o + 1]), std::abs(a[o + 2])});
}

}  // namespace

TEST_CASE("delta inverse kinematics: closure, unit directions, rates by finite differences",
          "[physics][delta][ik]") {
  std::mt19937 rng(20240612u);
  const DeltaParams params[] = {DeltaParams{}, perturbed_params(rng, 0.1)};
  const Lissajous3 trajs[] = {Lissajous3{}, Lissajous3{}.scaled_speed(4.0)};
  double max_closure = 0.0, max_unit = 0.0, max_axis = 0.0, max_perp = 0.0, max_fd_sd = 0.0,
         max_fd_sdd = 0.0, max_jac = 0.0, max_q = 0.0, min_leg = 1.0, min_plat = 1.0;
  for (const DeltaParams& p : params) {
    for (const Lissajous3& traj : trajs) {
      for (int k = 0; k < 60; ++k) {
        const double t = 0.043 * k;
        DeltaState st;
        REQUIRE(traj.state(t, p, st));
        for (int i = 0; i < n_legs; ++i) {
          min_leg = std::min(min_leg, st.leg_cond[i]);
          const int op = 6 * i, oa = op + 3;
          const Vec3 xp = load3(st.s.data(), op), xa = load3(st.s.data(), oa);
          max_unit = std::max({max_unit, std::abs(xp.norm() - 1.0), std::abs(xa.norm() - 1.0)});
          max_axis = std::max(max_axis, std::abs(xp.dot(axis(i))));  // state rule x ⊥ axis
          const Vec3 B = st.p + attach(i);
          max_closure = std::max(max_closure, (base_point(i) + p.lp * xp + p.la * xa - B).norm());
          const Vec3 xpd = load3(st.sd.data(), op), xad = load3(st.sd.data(), oa);
          const Vec3 xpdd = load3(st.sdd.data(), op), xadd = load3(st.sdd.data(), oa);
          max_perp = std::max({max_perp, std::abs(xp.dot(xpd)), std::abs(xa.dot(xad)),
                               std::abs(xp.dot(xpdd) + xpd.squaredNorm()) / std::max(1.0, xpd.squaredNorm()),
                               std::abs(xa.dot(xadd) + xad.squaredNorm()) / std::max(1.0, xad.squaredNorm())});
          // ẋ_p = q̇ (z × x_p): the revolute's one rate.
          max_perp = std::max(max_perp, (xpd - st.qd[i] * axis(i).cross(xp)).norm());
        }
        min_plat = std::min(min_plat, st.platform_cond);
        const double h = 1e-3;
        DeltaState yp[4], ym[4];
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
          const double scale_sd = std::max(vmax3(st.sd, 3 * (j / 3)), 1e-3);
          const double scale_sdd = std::max(vmax3(st.sdd, 3 * (j / 3)), 1e-3);
          max_fd_sd = std::max(max_fd_sd, std::abs(diff8(sp, sm, h) - st.sd[j]) / scale_sd);
          max_fd_sdd = std::max(max_fd_sdd, std::abs(diff8(dp, dm, h) - st.sdd[j]) / scale_sdd);
        }
        for (int i = 0; i < n_legs; ++i) {
          double qp[4], qm[4], qdp[4], qdm[4];
          for (int m = 0; m < 4; ++m) {
            qp[m] = yp[m].q[i]; qm[m] = ym[m].q[i];
            qdp[m] = yp[m].qd[i]; qdm[m] = ym[m].qd[i];
          }
          max_q = std::max(max_q, std::abs(diff8(qp, qm, h) - st.qd[i]) / std::max(std::abs(st.qd[i]), 1e-3));
          max_q = std::max(max_q, std::abs(diff8(qdp, qdm, h) - st.qdd[i]) / std::max(std::abs(st.qdd[i]), 1e-3));
        }
        // Actuator-rate map K (q̇ = K v) against differences of the IK angles q(p)
        // (step 2.5e-4 m: q(p) is strongly curved where an arm points up).
        const DeltaJacobians J = delta_jacobians(st, p);
        REQUIRE((J.K * J.J - Mat3::Identity()).norm() < 1e-12);
        if (k % 3 != 0) continue;  // every third time point (cost in Debug builds)
        for (int c = 0; c < 3; ++c) {
          for (int r = 0; r < 3; ++r) {
            auto qf = [&](double dd) {
              Vec3 pp = st.p;
              pp(c) += dd;
              DeltaState y;
              REQUIRE(inverse_kinematics(pp, Vec3::Zero(), Vec3::Zero(), p, y));
              return y.q[r];
            };
            max_jac = std::max(max_jac, std::abs(central_diff8(qf, 0.0, 2.5e-4) - J.K(r, c)) / J.K.cwiseAbs().maxCoeff());
          }
        }
      }
    }
  }
  std::printf("[delta ik] closure<=%.2e m |x|-1<=%.2e |x_p.z|<=%.2e rate rules<=%.2e |FD(s)-sd|rel<=%.2e "
              "|FD(sd)-sdd|rel<=%.2e |FD(q)|rel<=%.2e |FD(q(p))-K|rel<=%.2e; min leg cond %.3f, min platform cond %.3f\n",
              max_closure, max_unit, max_axis, max_perp, max_fd_sd, max_fd_sdd, max_q, max_jac, min_leg, min_plat);
  CHECK(max_closure < 1e-15);
  CHECK(max_unit < 1e-15);
  CHECK(max_axis < 1e-15);
  CHECK(max_perp < 1e-13);
  CHECK(max_fd_sd < 1e-9);
  CHECK(max_fd_sdd < 1e-9);
  CHECK(max_q < 1e-9);
  CHECK(max_jac < 1e-9);
  CHECK(min_leg > 0.1);
  CHECK(min_plat > 0.1);
}

TEST_CASE("delta reference: power balance along a trajectory", "[physics][delta][power]") {
  const DeltaParams def{};
  DeltaParams g_off = def;
  g_off.g0 = 0.0;
  DeltaParams coulomb_only = def.without_friction();
  coulomb_only.fc = 0.1;
  struct Case { const char* name; DeltaParams p; };
  const Case cases[] = {
      {"defaults (friction + rotor on)", def},
      {"friction off, rotor on", def.without_friction()},
      {"friction off, rotor off", def.without_friction().without_rotor()},
      {"friction on, rotor off", def.without_rotor()},
      {"Coulomb only (fc = 0.1)", coulomb_only},
      {"g0 = 0, friction + rotor on", g_off},
      {"g0 = 0, friction off, rotor off", g_off.without_friction().without_rotor()},
  };
  const Lissajous3 trajs[] = {Lissajous3{}, Lissajous3{}.scaled_speed(4.0)};
  const char* tnames[] = {"x1", "x4"};
  for (int k = 0; k < 2; ++k) {
    const PowerSamples smp = make_power_samples(trajs[k], def);  // every case has the default geometry
    for (const Case& c : cases) {
      const PowerStats s = power_balance(ref_idm, smp, c.p);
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

TEST_CASE("delta reference vs virtual work: static gravity torque at rest", "[physics][delta][static]") {
  std::mt19937 rng(7u);
  double worst = 0.0;
  for (int pset = 0; pset < 3; ++pset) {
    const DeltaParams p = pset == 0 ? DeltaParams{} : perturbed_params(rng, 0.3);
    for (int n = 0; n < 200; ++n) {
      DeltaState st;
      REQUIRE(random_state(rng, p, st, 0.0, 0.0));
      for (double v : st.sd) REQUIRE(v == 0.0);
      for (double v : st.sdd) REQUIRE(v == 0.0);
      double gamma[3];
      REQUIRE(ref_idm(st, p, gamma) == 0);
      worst = std::max(worst, rel_dev3(gamma, static_gravity_torque(st, p)));
    }
  }
  DeltaState home;
  REQUIRE(inverse_kinematics(Vec3(home_p[0], home_p[1], home_p[2]), Vec3::Zero(), Vec3::Zero(), DeltaParams{}, home));
  double gh[3];
  REQUIRE(ref_idm(home, DeltaParams{}, gh) == 0);
  const Vec3 Gh = static_gravity_torque(home, DeltaParams{});
  std::printf("[delta static] ref vs virtual work: max rel dev %.3e; home: ref (%.15f, %.15f, %.15f) vw (%.15f, %.15f, %.15f) N m\n",
              worst, gh[0], gh[1], gh[2], Gh(0), Gh(1), Gh(2));
  CHECK(worst < 1e-12);
  // Three-fold symmetric robot at the symmetric pose: equal torques.
  CHECK(std::abs(gh[0] - gh[1]) < 1e-13 * std::abs(gh[0]));
  CHECK(std::abs(gh[0] - gh[2]) < 1e-13 * std::abs(gh[0]));
}

TEST_CASE("delta reference vs virtual work: full dynamics on random states", "[physics][delta][dynamics]") {
  std::mt19937 rng(99u);
  double worst = 0.0;
  for (int pset = 0; pset < 4; ++pset) {
    DeltaParams p = pset == 0 ? DeltaParams{} : perturbed_params(rng, 0.3);
    if (pset == 3) p = p.without_friction();
    for (int n = 0; n < 200; ++n) {
      DeltaState st;
      REQUIRE(random_state(rng, p, st));
      double gamma[3];
      REQUIRE(ref_idm(st, p, gamma) == 0);
      worst = std::max(worst, rel_dev3(gamma, virtual_work_idm(st, p)));
    }
  }
  std::printf("[delta dynamics] ref vs Kane/virtual-work IDM: max rel dev %.3e over 800 states\n", worst);
  CHECK(worst < 1e-11);
}

TEST_CASE("delta reference: singular states give a status and zero torques", "[physics][delta][status]") {
  const DeltaParams p{};
  std::mt19937 rng(1u);
  DeltaState st;
  REQUIRE(random_state(rng, p, st));
  // Leg 1: the rod along the joint axis, x_a ⟂ y_p, κ = 0 exactly.
  {
    DeltaState x = st;
    const Vec3 z = axis(0);
    for (int c = 0; c < 3; ++c) x.s[3 + c] = z(c);
    double gamma[3] = {1.0, 1.0, 1.0};
    CHECK(reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, gamma) == 1);
    CHECK(gamma[0] == 0.0);
    CHECK(gamma[1] == 0.0);
    CHECK(gamma[2] == 0.0);
  }
  // Parallel singularity, a real pose (p = (0, 0, −0.8) for the defaults):
  // cos q = −(rb − rp)/lp on every leg puts each elbow straight above its tip,
  // so the three rods are vertical and the columns x_a/κ of A are parallel.
  {
    DeltaState x = st;
    const double rb_rp = 0.15;
    const double cq = -rb_rp / p.lp, sq = std::sqrt(1.0 - cq * cq);
    for (int i = 0; i < n_legs; ++i) {
      const Vec3 xp = cq * radial(i) + sq * down_dir(i);
      for (int c = 0; c < 3; ++c) {
        x.s[6 * i + c] = xp(c);
        x.s[6 * i + 3 + c] = -Vec3::UnitZ()(c);
      }
    }
    double gamma[3] = {1.0, 1.0, 1.0};
    CHECK(reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, gamma) == 2);
    CHECK(gamma[0] == 0.0);
    CHECK(gamma[1] == 0.0);
    CHECK(gamma[2] == 0.0);
  }
}
