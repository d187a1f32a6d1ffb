// Proves the Gough–Stewart oracle before it judges the kernel (part 1): the
// pose rates (ω, α from the Euler angles) and the strut inverse kinematics
// are consistent (closure, unit directions, orthonormal R, finite
// differences of every state array entry, the strut-rate map K against
// differences of the strut lengths under twists), and the hand-written
// reference of the paper's method satisfies the power balance along
// translating and rotating trajectories. Part 2 (agreement with Kane's
// equations) is test_gough_stewart_reference_virtual_work.cpp. Links only
// Eigen and Catch2.
#include "gough_stewart_checks.hpp"
#include "gough_stewart_model.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::gough_stewart;

namespace {

int ref_idm(const GoughStewartState& x, const GoughStewartParams& p, double gamma[6]) {
  return reference_idm(x.s.data(), x.sd.data(), x.sdd.data(), p, gamma);
}

// Scale of a rate entry: the largest |entry| of its 3-vector (or the scalar ḋ).
double rate_scale(const std::array<double, n_rate>& a, int j) {
  if (j < off_v && j % 4 == 3) return std::max(std::abs(a[j]), 1e-3);
  const int o = j < off_v ? 4 * (j / 4) : off_v + 3 * ((j - off_v) / 3);
  return std::max({std::abs(a[o]), std::abs(a[o + 1]), std::abs(a[o + 2]), 1e-3});
}

// State entry that a rate entry differentiates (platform ω excepted: R).
int state_index_of_rate(int j) { return j; }  // struts and p share offsets 0..26

}  // namespace

TEST_CASE("gough_stewart inverse kinematics: closure, unit directions, rates by finite differences",
          "[physics][gough_stewart][ik]") {
  const PoseTrajectory trajs[] = {PoseTrajectory{}, PoseTrajectory{}.scaled_speed(4.0)};
  double max_closure = 0.0, max_unit = 0.0, max_orth = 0.0, max_perp = 0.0, max_fd_sd = 0.0,
         max_fd_R = 0.0, max_fd_sdd = 0.0, max_K = 0.0, min_cond = 1.0;
  for (const PoseTrajectory& traj : trajs) {
    for (int k = 0; k < 60; ++k) {
      const double t = 0.047 * k;
      GoughStewartState st;
      REQUIRE(traj.state(t, st));
      min_cond = std::min(min_cond, st.platform_cond);
      const Mat3 R = load_R(st.s.data());
      max_orth = std::max({max_orth, (R * R.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff(),
                           std::abs(R.determinant() - 1.0)});
      for (int i = 0; i < n_legs; ++i) {
        const int o = 4 * i;
        const Vec3 x = load3(st.s.data(), o), xd = load3(st.sd.data(), o), xdd = load3(st.sdd.data(), o);
        const double d = st.s[o + 3];
        max_unit = std::max(max_unit, std::abs(x.norm() - 1.0));
        max_closure = std::max(max_closure, (base_point(i) + d * x - (st.pose.p + R * attach(i))).norm());
        max_perp = std::max({max_perp, std::abs(x.dot(xd)),
                             std::abs(x.dot(xdd) + xd.squaredNorm()) / std::max(1.0, xd.squaredNorm())});
      }
      const double h = 1e-3;
      GoughStewartState yp[4], ym[4];
      for (int j = 1; j <= 4; ++j) {
        REQUIRE(traj.state(t + j * h, yp[j - 1]));
        REQUIRE(traj.state(t - j * h, ym[j - 1]));
      }
      // s → ṡ: struts and p entry-wise; R through Ṙ = [ω]× R.
      for (int j = 0; j < off_w; ++j) {
        double sp[4], sm[4];
        for (int m = 0; m < 4; ++m) { sp[m] = yp[m].s[state_index_of_rate(j)]; sm[m] = ym[m].s[state_index_of_rate(j)]; }
        max_fd_sd = std::max(max_fd_sd, std::abs(diff8(sp, sm, h) - st.sd[j]) / rate_scale(st.sd, j));
      }
      const Mat3 Rdot = skew(load3(st.sd.data(), off_w)) * R;
      for (int e = 0; e < 9; ++e) {
        double sp[4], sm[4];
        for (int m = 0; m < 4; ++m) { sp[m] = yp[m].s[off_R + e]; sm[m] = ym[m].s[off_R + e]; }
        max_fd_R = std::max(max_fd_R, std::abs(diff8(sp, sm, h) - Rdot(e / 3, e % 3)) /
                                          std::max(Rdot.cwiseAbs().maxCoeff(), 1e-3));
      }
      // ṡ → s̈ entry-wise (ẍ, d̈, a, α).
      for (int j = 0; j < n_rate; ++j) {
        double dp[4], dm[4];
        for (int m = 0; m < 4; ++m) { dp[m] = yp[m].sd[j]; dm[m] = ym[m].sd[j]; }
        max_fd_sdd = std::max(max_fd_sdd, std::abs(diff8(dp, dm, h) - st.sdd[j]) / rate_scale(st.sdd, j));
      }
      // Strut-rate map: column c of K = ∂d/∂(twist_c), by moving p along e_c
      // (c < 3) or rotating R about the world axis e_{c−3} (c >= 3).
      const TwistJacobians J = twist_jacobians(st.pose, GoughStewartParams{});
      for (int c = 0; c < 6; ++c) {
        for (int i = 0; i < n_legs; ++i) {
          auto len = [&](double eps) {
            PoseMotion m = st.pose;
            if (c < 3) m.p(c) += eps;
            else m.R = Eigen::AngleAxisd(eps, Vec3::Unit(c - 3)).toRotationMatrix() * st.pose.R;
            return (m.p + m.R * attach(i) - base_point(i)).norm();
          };
          max_K = std::max(max_K, std::abs(central_diff8(len, 0.0, 1e-3) - J.K(i, c)) / J.K.cwiseAbs().maxCoeff());
        }
      }
      Vec6 tw;
      tw << st.pose.v, st.pose.w;
      const Vec6 dd = J.K * tw;
      for (int i = 0; i < n_legs; ++i) max_K = std::max(max_K, std::abs(dd(i) - st.dd[i]) / std::max(1e-3, dd.cwiseAbs().maxCoeff()));
    }
  }
  std::printf("[gough_stewart ik] closure<=%.2e m |x|-1<=%.2e |RRt-I|<=%.2e rate rules<=%.2e |FD(s)-sd|rel<=%.2e "
              "|FD(R)-[w]R|rel<=%.2e |FD(sd)-sdd|rel<=%.2e |FD(d)-K|rel<=%.2e; min platform cond %.4f\n",
              max_closure, max_unit, max_orth, max_perp, max_fd_sd, max_fd_R, max_fd_sdd, max_K, min_cond);
  CHECK(max_closure < 1e-15);
  CHECK(max_unit < 1e-15);
  CHECK(max_orth < 1e-15);
  CHECK(max_perp < 1e-14);
  CHECK(max_fd_sd < 1e-9);
  CHECK(max_fd_R < 1e-9);
  CHECK(max_fd_sdd < 1e-9);
  CHECK(max_K < 1e-9);
  CHECK(min_cond > 0.02);
}

TEST_CASE("gough_stewart reference: power balance along translating and rotating trajectories",
          "[physics][gough_stewart][power]") {
  const GoughStewartParams def{};
  GoughStewartParams g_off = def;
  g_off.g0 = 0.0;
  GoughStewartParams coulomb_only = def.without_friction();
  coulomb_only.fc = 4.0;
  GoughStewartParams joints_only = def.without_friction();
  joints_only.fu = 2.0;
  joints_only.ft = 3.0;
  struct Case { const char* name; GoughStewartParams p; };
  const Case cases[] = {
      {"defaults (friction + rotor on)", def},
      {"friction off, rotor on", def.without_friction()},
      {"friction off, rotor off", def.without_friction().without_rotor()},
      {"friction on, rotor off", def.without_rotor()},
      {"Coulomb only (fc = 4)", coulomb_only},
      {"joint friction only (fu = 2, ft = 3)", joints_only},
      {"g0 = 0, friction + rotor on", g_off},
      {"g0 = 0, friction off, rotor off", g_off.without_friction().without_rotor()},
  };
  const PoseTrajectory trajs[] = {PoseTrajectory{}, PoseTrajectory{}.scaled_speed(4.0)};
  const char* tnames[] = {"x1", "x4"};
  for (int k = 0; k < 2; ++k) {
    const PowerSamples smp = make_power_samples(trajs[k]);  // trajectory only: shared by the cases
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
