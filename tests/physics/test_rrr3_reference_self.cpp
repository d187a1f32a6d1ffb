// Proves the 3-RRR oracle before it judges the kernel: the inverse kinematics
// is consistent (closure, finite differences of s and ṡ, Jacobians against
// differences of the IK angles), the hand-written reference of the paper's
// method satisfies the power balance along trajectories (with the file's
// out-of-plane gravity and with in-plane gravity, which does work), and agrees
// with an independent minimal-coordinate virtual-work model, statically and
// dynamically. Links only Eigen and Catch2.
#include "rrr3_checks.hpp"
#include "rrr3_model.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::rrr3;

namespace {

int ref_idm(const RRR3State& x, const RRR3Params& p, double gamma[3]) {
  return reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, gamma);
}

// Reference with a gravity vector other than the file's.
struct RefWithGravity {
  Vec3 g;
  int operator()(const RRR3State& x, const RRR3Params& p, double gamma[3]) const {
    return reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, g, gamma);
  }
};

Mat3 state_R(const RRR3State& st) {
  Mat3 R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = st.s[off_R + 3 * r + c];
  return R;
}

// Largest |entry| of the 3-block of a that contains index j.
template <class Arr>
double block_scale(const Arr& a, int j) {
  const int o = 3 * (j / 3);
  return std::max({std::abs(a[o]), std::abs(a[o + 1]), std::abs(a[o + 2]), 1e-3});
}

}  // namespace

TEST_CASE("rrr3 inverse kinematics: closure, unit directions, rates by finite differences",
          "[physics][rrr3][ik]") {
  std::mt19937 rng(20240611u);
  const RRR3Params params[] = {RRR3Params{}, perturbed_params(rng, 0.2)};
  const PlatformTrajectory trajs[] = {PlatformTrajectory{}, PlatformTrajectory{}.scaled_speed(4.0)};
  double max_closure = 0.0, max_fd_sd = 0.0, max_fd_sdd = 0.0, max_fd_R = 0.0, max_jac = 0.0,
         max_jac_fd = 0.0, min_leg = 1.0, min_plat = 1.0;
  for (const RRR3Params& p : params) {
    for (const PlatformTrajectory& traj : trajs) {
      for (int k = 0; k < 60; ++k) {
        const double t = 0.053 * k;
        RRR3State st;
        REQUIRE(traj.state(t, p, st));
        for (int i = 0; i < 3; ++i) min_leg = std::min(min_leg, st.leg_cond[i]);
        min_plat = std::min(min_plat, st.platform_cond);
        const Mat3 R = state_R(st);
        REQUIRE((R.transpose() * R - Mat3::Identity()).norm() < 1e-15);
        REQUIRE(std::abs(R.determinant() - 1.0) < 1e-15);
        for (int i = 0; i < 3; ++i) {
          const int op = off_p(i), oa = off_a(i);
          const Vec2 xp(st.s[op], st.s[op + 1]), xa(st.s[oa], st.s[oa + 1]);
          REQUIRE(std::abs(xp.norm() - 1.0) < 1e-15);
          REQUIRE(std::abs(xa.norm() - 1.0) < 1e-15);
          REQUIRE(st.s[op + 2] == 0.0);
          REQUIRE(st.s[oa + 2] == 0.0);
          // Leg closure against the platform pose as stored in s (p, R).
          const Vec3 b3(attach_pt[i][0], attach_pt[i][1], 0.0);
          const Vec3 tip = Vec3(st.s[off_pos], st.s[off_pos + 1], st.s[off_pos + 2]) + R * b3;
          const Vec2 closure = base(i) + p.lp * xp + p.la * xa;
          max_closure = std::max(max_closure, (closure - tip.head<2>()).norm());
          const Vec2 xpd(st.sd[op], st.sd[op + 1]), xpdd(st.sdd[op], st.sdd[op + 1]);
          REQUIRE(std::abs(xp.dot(xpd)) < 1e-13);
          REQUIRE(std::abs(xp.dot(xpdd) + xpd.squaredNorm()) < 1e-12);
        }
        // Rates of the state arrays against 8th-order differences of the IK.
        const double h = 1e-3;
        RRR3State yp[4], ym[4];
        for (int j = 1; j <= 4; ++j) {
          REQUIRE(traj.state(t + j * h, p, yp[j - 1]));
          REQUIRE(traj.state(t - j * h, p, ym[j - 1]));
        }
        for (int j = 0; j < n_rate; ++j) {
          double sp[4], sm[4], dp[4], dm[4];
          for (int m = 0; m < 4; ++m) {
            dp[m] = yp[m].sd[j]; dm[m] = ym[m].sd[j];
          }
          max_fd_sdd = std::max(max_fd_sdd, std::abs(diff8(dp, dm, h) - st.sdd[j]) / block_scale(st.sdd, j));
          if (j < off_omega) {  // s and ṡ share offsets up to platform.p / platform.v
            for (int m = 0; m < 4; ++m) {
              sp[m] = yp[m].s[j]; sm[m] = ym[m].s[j];
            }
            max_fd_sd = std::max(max_fd_sd, std::abs(diff8(sp, sm, h) - st.sd[j]) / block_scale(st.sd, j));
          }
        }
        // Ṙ = [ω]× R (ω in the world frame).
        Mat3 Rdot_fd;
        for (int e = 0; e < 9; ++e) {
          double sp[4], sm[4];
          for (int m = 0; m < 4; ++m) {
            sp[m] = yp[m].s[off_R + e]; sm[m] = ym[m].s[off_R + e];
          }
          Rdot_fd(e / 3, e % 3) = diff8(sp, sm, h);
        }
        const Vec3 om(st.sd[off_omega], st.sd[off_omega + 1], st.sd[off_omega + 2]);
        Mat3 Wx;
        Wx << 0, -om.z(), om.y(), om.z(), 0, -om.x(), -om.y(), om.x(), 0;
        max_fd_R = std::max(max_fd_R, (Rdot_fd - Wx * R).cwiseAbs().maxCoeff() / std::max(om.norm(), 1e-3));

        // Jacobians: q̇ = Jq Ẋ, ψ̇ = Jψ Ẋ, and against differences of the IK angles.
        const RRR3Jacobians J = rrr3_jacobians(st, p);
        const Vec3 Xd(st.v.x(), st.v.y(), st.w);
        const Vec3 qd(st.qd[0], st.qd[1], st.qd[2]), psid(st.psid[0], st.psid[1], st.psid[2]);
        max_jac = std::max(max_jac, (J.Jq * Xd - qd).norm() / std::max(qd.norm(), 1e-12));
        max_jac = std::max(max_jac, (J.Jpsi * Xd - psid).norm() / std::max(psid.norm(), 1e-12));
        for (int c = 0; c < 3; ++c) {
          for (int i = 0; i < 3; ++i) {
            auto angle = [&](double d, bool proximal) {
              RRR3State y;
              const Vec2 pp = st.p + (c == 0 ? d : 0.0) * Vec2::UnitX() + (c == 1 ? d : 0.0) * Vec2::UnitY();
              const double phi = st.phi + (c == 2 ? d : 0.0);
              const bool ok = inverse_kinematics(pp, Vec2::Zero(), Vec2::Zero(), phi, 0.0, 0.0, p, y);
              return ok ? (proximal ? y.q[i] : y.psi[i]) : HUGE_VAL;
            };
            const double dq = central_diff8([&](double d) { return angle(d, true); }, 0.0, 1e-4);
            const double dpsi = central_diff8([&](double d) { return angle(d, false); }, 0.0, 1e-4);
            max_jac_fd = std::max(max_jac_fd, std::abs(dq - J.Jq(i, c)) / J.Jq.cwiseAbs().maxCoeff());
            max_jac_fd = std::max(max_jac_fd, std::abs(dpsi - J.Jpsi(i, c)) / J.Jpsi.cwiseAbs().maxCoeff());
          }
        }
      }
    }
  }
  std::printf("[rrr3 ik] closure<=%.2e m  |FD(s)-sd|rel<=%.2e  |FD(sd)-sdd|rel<=%.2e  |FD(R)-[w]xR|<=%.2e  "
              "|J Xd - rates|rel<=%.2e  |FD(IK)-J|rel<=%.2e  min leg cond %.3f  min platform cond %.3f\n",
              max_closure, max_fd_sd, max_fd_sdd, max_fd_R, max_jac, max_jac_fd, min_leg, min_plat);
  CHECK(max_closure < 1e-15);
  CHECK(max_fd_sd < 1e-9);
  CHECK(max_fd_sdd < 1e-9);
  CHECK(max_fd_R < 1e-9);
  CHECK(max_jac < 1e-13);
  CHECK(max_jac_fd < 1e-9);
  CHECK(min_leg > 0.3);
  CHECK(min_plat > 0.5);
}

TEST_CASE("rrr3 reference: power balance along trajectories", "[physics][rrr3][power]") {
  const RRR3Params def{};
  const double g0 = def.g0;
  struct Case { const char* name; RRR3Params p; Vec3 g; };
  const Case cases[] = {
      {"file gravity, defaults (friction + rotor on)", def, file_gravity(def)},
      {"file gravity, friction off, rotor on", def.without_friction(), file_gravity(def)},
      {"file gravity, friction off, rotor off", def.without_friction().without_rotor(), file_gravity(def)},
      {"in-plane g (0,-g0,0), friction + rotor on", def, Vec3(0.0, -g0, 0.0)},
      {"in-plane g (0,-g0,0), friction off, rotor off", def.without_friction().without_rotor(), Vec3(0.0, -g0, 0.0)},
      {"oblique g (g0/2, -g0/2, -g0/2), defaults", def, Vec3(0.5 * g0, -0.5 * g0, -0.5 * g0)},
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

TEST_CASE("rrr3 reference vs virtual work: static torque at rest", "[physics][rrr3][static]") {
  std::mt19937 rng(7u);
  double worst = 0.0, worst_flat = 0.0;
  for (int pset = 0; pset < 3; ++pset) {
    const RRR3Params p = pset == 0 ? RRR3Params{} : perturbed_params(rng, 0.3);
    const Vec3 gs[] = {Vec3(0.0, -p.g0, 0.0), Vec3(0.6 * p.g0, 0.8 * p.g0, 0.0),
                       Vec3(0.3 * p.g0, -0.4 * p.g0, -0.866 * p.g0)};
    for (int n = 0; n < 100; ++n) {
      RRR3State st;
      REQUIRE(random_state(rng, p, st, 0.0, 0.0));  // v = ω = a = α = 0
      for (double v : st.sd) REQUIRE(v == 0.0);
      for (double v : st.sdd) REQUIRE(v == 0.0);
      for (const Vec3& g : gs) {
        double gamma[3];
        REQUIRE(reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), p, g, gamma) == 0);
        const Vec3 G = static_torque(st, p, g);
        const double gv[3] = {G(0), G(1), G(2)};
        worst = std::max(worst, rel_dev3(gamma, gv));
      }
      // The file's gravity (0, 0, −g0) is carried by the joints: Γ = 0.
      double gf[3];
      REQUIRE(ref_idm(st, p, gf) == 0);
      worst_flat = std::max({worst_flat, std::abs(gf[0]), std::abs(gf[1]), std::abs(gf[2])});
    }
  }
  // Home configuration, in-plane gravity (0, −g0, 0): a readable number.
  RRR3State home;
  const RRR3Params def{};
  REQUIRE(inverse_kinematics(Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), 0.0, 0.0, 0.0, def, home));
  double gh[3];
  const Vec3 gy(0.0, -def.g0, 0.0);
  REQUIRE(reference_idm(home.s.data(), home.sd.data(), home.sdd.data(), def, gy, gh) == 0);
  const Vec3 Gh = static_torque(home, def, gy);
  std::printf("[rrr3 static] ref vs virtual work (in-plane g): max rel dev %.3e; file g: max |Γ| %.3e N m; "
              "home, g=(0,-g0,0): ref (%.15f, %.15f, %.15f) vw (%.15f, %.15f, %.15f)\n",
              worst, worst_flat, gh[0], gh[1], gh[2], Gh(0), Gh(1), Gh(2));
  CHECK(worst < 1e-12);
  CHECK(worst_flat == 0.0);
}

TEST_CASE("rrr3 reference vs virtual work: full dynamics on random states", "[physics][rrr3][dynamics]") {
  std::mt19937 rng(99u);
  double worst = 0.0;
  int n_states = 0;
  for (int pset = 0; pset < 4; ++pset) {
    RRR3Params p = pset == 0 ? RRR3Params{} : perturbed_params(rng, 0.3);
    if (pset == 3) p = p.without_friction();
    const Vec3 gs[] = {file_gravity(p), Vec3(0.0, -p.g0, 0.0)};
    for (int n = 0; n < 150; ++n) {
      RRR3State st;
      REQUIRE(random_state(rng, p, st));
      for (const Vec3& g : gs) {
        double gamma[3];
        REQUIRE(reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), p, g, gamma) == 0);
        const Vec3 G = virtual_work_idm(st, p, g);
        const double gv[3] = {G(0), G(1), G(2)};
        worst = std::max(worst, rel_dev3(gamma, gv));
        ++n_states;
      }
    }
  }
  std::printf("[rrr3 dynamics] ref vs virtual-work IDM: max rel dev %.3e over %d states\n", worst, n_states);
  CHECK(worst < 1e-11);
}

TEST_CASE("rrr3 reference: singular states give a status and zero torques", "[physics][rrr3][status]") {
  const RRR3Params p{};
  std::mt19937 rng(1u);
  // Leg 2 stretched (x_a2 = x_p2): κ2 = 0 exactly.
  {
    RRR3State st;
    REQUIRE(random_state(rng, p, st));
    for (int c = 0; c < 3; ++c) st.s[off_a(1) + c] = st.s[off_p(1) + c];
    double gamma[3] = {1.0, 1.0, 1.0};
    CHECK(reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), p, gamma) == 1);
    CHECK((gamma[0] == 0.0 && gamma[1] == 0.0 && gamma[2] == 0.0));
  }
  // All three distal bars radial (through the platform centre): the moment row
  // of A vanishes (parallel singularity), legs regular.
  {
    RRR3State st;
    REQUIRE(random_state(rng, p, st));
    const Mat2 R = rot2(st.phi);
    for (int i = 0; i < 3; ++i) {
      const Vec2 ra = (R * attach(i)).normalized();
      const Vec2 rp = perp(ra);
      st.s[off_a(i)] = ra.x(); st.s[off_a(i) + 1] = ra.y();
      st.s[off_p(i)] = rp.x(); st.s[off_p(i) + 1] = rp.y();
    }
    double gamma[3] = {1.0, 1.0, 1.0};
    CHECK(reference_idm(st.s.data(), st.sd.data(), st.sdd.data(), p, gamma) == 2);
    CHECK((gamma[0] == 0.0 && gamma[1] == 0.0 && gamma[2] == 0.0));
  }
}
