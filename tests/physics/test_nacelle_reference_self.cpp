// The nacelle oracle (nacelle_model.hpp) against itself, no kernel: one row
// per nacelle robot (h4, quattro).
//  1. Kinematics: the rates and accelerations its inverse kinematics writes
//     (every entry of ṡ, s̈, and q̇, q̈) are the time derivatives (8th-order
//     central differences) of its positions along a smooth trajectory; the
//     closures hold.
//  2. Its joint Jacobian J_q (q̇ = J_q Ẋ) against differences of q(X).
//  3. Its Kane Γ obeys the power balance Γ·q̇ + W·Ẋ = dE/dt + P_friction
//     (E from the bodies' angles and end points), friction on and off,
//     perturbed parameters, with and without a wrench.
//  4. At rest its Γ is the statics of the potential energy: Γ = J_fd⁻ᵀ ∇_X V_fd,
//     i.e. Γ_i = ∂V/∂q_i by central differences.
//  5. Its wrench obeys virtual work: J_fdᵀ (Γ_W − Γ_0) = −W.
#include "nacelle_checks.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace kedyn_physics::nacelle;

#define NACELLE_DESCS H4Desc, QuattroDesc


TEMPLATE_TEST_CASE("nacelle oracle: IK rates and accelerations are the time derivatives of its positions",
                   "[physics][nacelle][oracle][kinematics]", NACELLE_DESCS) {
  const Desc d = TestType{};
  Lissajous4 L;
  const double h = 1e-3;
  double worst_sd = 0.0, worst_sdd = 0.0, worst_q = 0.0, worst_closure = 0.0;
  int n = 0;
  for (int k = 0; k < 40; ++k) {
    const double t = L.period() * (k + 0.5) / 40.0;
    State st, nb[2][4];
    REQUIRE(L.state(d, t, st));
    for (int j = 1; j <= 4; ++j) {
      REQUIRE(L.state(d, t + j * h, nb[0][j - 1]));
      REQUIRE(L.state(d, t - j * h, nb[1][j - 1]));
    }
    double scale_sd = 1.0, scale_sdd = 1.0;
    for (int e = 0; e < n_rate; ++e) {
      scale_sd = std::max(scale_sd, std::abs(st.sd[e]));
      scale_sdd = std::max(scale_sdd, std::abs(st.sdd[e]));
    }
    for (int e = 0; e < n_rate; ++e) {
      double fp[4], fm[4], gp[4], gm[4];
      for (int j = 0; j < 4; ++j) {
        fp[j] = nb[0][j].s[e]; fm[j] = nb[1][j].s[e];
        gp[j] = nb[0][j].sd[e]; gm[j] = nb[1][j].sd[e];
      }
      worst_sd = std::max(worst_sd, std::abs(diff8(fp, fm, h) - st.sd[e]) / scale_sd);
      worst_sdd = std::max(worst_sdd, std::abs(diff8(gp, gm, h) - st.sdd[e]) / scale_sdd);
    }
    for (int i = 0; i < n_legs; ++i) {
      double fp[4], fm[4], gp[4], gm[4];
      for (int j = 0; j < 4; ++j) {
        fp[j] = nb[0][j].q[i]; fm[j] = nb[1][j].q[i];
        gp[j] = nb[0][j].qd[i]; gm[j] = nb[1][j].qd[i];
      }
      worst_q = std::max({worst_q, std::abs(diff8(fp, fm, h) - st.qd[i]) / (1.0 + std::abs(st.qd[i])),
                          std::abs(diff8(gp, gm, h) - st.qdd[i]) / (1.0 + std::abs(st.qdd[i]))});
      // Closure: P + lp x_p + la x_a = J_part + b.
      Vec3 B, Bd, Bdd;
      tip_motion(d, i, st.m, B, Bd, Bdd);
      const Vec3 c = d.base[i] + d.lp * load3(st.s.data(), off_arm(i)) + d.la * load3(st.s.data(), off_rod(i)) - B;
      worst_closure = std::max(worst_closure, c.norm());
    }
    ++n;
  }
  std::printf("[nacelle oracle %s] kinematics: %d samples, max dev FD(s) vs sd %.3e, FD(sd) vs sdd %.3e, "
              "q rates %.3e, closure %.3e m\n",
              d.name, n, worst_sd, worst_sdd, worst_q, worst_closure);
  CHECK(worst_sd < 1e-9);
  CHECK(worst_sdd < 1e-9);
  CHECK(worst_q < 1e-9);
  CHECK(worst_closure < 1e-14);
}

TEMPLATE_TEST_CASE("nacelle oracle: joint Jacobian against differences of q(X)", "[physics][nacelle][oracle]",
                   NACELLE_DESCS) {
  const Desc d = TestType{};
  std::mt19937 rng(4401u);
  double worst = 0.0;
  for (int k = 0; k < 40; ++k) {
    State st;
    REQUIRE(random_state(rng, d, st, 0.0, 0.0));
    Mat4 Jfd;
    Vec4 gV;
    REQUIRE(fd_statics(d, st, 1e-4, Jfd, gV));
    const Mat4 J = joint_jacobian(d, st);
    worst = std::max(worst, (J - Jfd).cwiseAbs().maxCoeff() / J.cwiseAbs().maxCoeff());
  }
  std::printf("[nacelle oracle %s] J_q vs finite differences: max rel dev %.3e\n", d.name, worst);
  CHECK(worst < 1e-8);
}

TEMPLATE_TEST_CASE("nacelle oracle: Kane's Gamma obeys the power balance", "[physics][nacelle][oracle][power]",
                   NACELLE_DESCS) {
  std::mt19937 rng(4402u);
  Lissajous4 L;
  const auto sets = param_sets(rng, TestType{}, L);
  double worst = 0.0, worst_w = 0.0;
  for (const Desc& d : sets) {
    for (double speed : {1.0, 2.0}) {
      Lissajous4 Ls = L;
      for (double& w : Ls.w) w *= speed;
      const Power pw = power_balance(d, Ls, [&](const State& st, double* g) { return reference_idm_state(st, d, g); },
                                     nullptr);
      CHECK(pw.failed == 0);
      worst = std::max(worst, pw.max_rel);
      const double W[4] = {3.0, -2.0, 5.0, 0.4};
      const Power pww = power_balance(
          d, Ls, [&](const State& st, double* g) { return reference_idm_state(st, d, g, W); }, W);
      CHECK(pww.failed == 0);
      worst_w = std::max(worst_w, pww.max_rel);
    }
  }
  std::printf("[nacelle oracle %s] power balance: %zu parameter sets x 2 speeds, max rel residual %.3e, "
              "with a wrench %.3e\n",
              TestType{}.name, sets.size(), worst, worst_w);
  CHECK(worst < 1e-8);
  CHECK(worst_w < 1e-8);
}

TEMPLATE_TEST_CASE("nacelle oracle: statics from potential-energy differences, and the wrench's virtual work",
                   "[physics][nacelle][oracle][static]", NACELLE_DESCS) {
  const Desc d = TestType{};
  std::mt19937 rng(4403u);
  double worst = 0.0, worst_vw = 0.0;
  for (int k = 0; k < 40; ++k) {
    State st;
    REQUIRE(random_state(rng, d, st, 0.0, 0.0));
    Mat4 Jfd;
    Vec4 gV;
    REQUIRE(fd_statics(d, st, 1e-4, Jfd, gV));
    const Vec4 Gfd = Jfd.transpose().partialPivLu().solve(gV);  // Γ_i = ∂V/∂q_i
    double g[4];
    REQUIRE(reference_idm_state(st, d, g) == 0);
    const double gfd[4] = {Gfd(0), Gfd(1), Gfd(2), Gfd(3)};
    worst = std::max(worst, rel_dev(g, gfd, 4));
    // Virtual work of a wrench: J_fdᵀ (Γ_W − Γ_0) = −W.
    const double W[4] = {uniform(rng, -20, 20), uniform(rng, -20, 20), uniform(rng, -20, 20), uniform(rng, -2, 2)};
    double gw[4];
    REQUIRE(reference_idm_state(st, d, gw, W) == 0);
    Vec4 dG(gw[0] - g[0], gw[1] - g[1], gw[2] - g[2], gw[3] - g[3]);
    const Vec4 r = Jfd.transpose() * dG + Vec4(W[0], W[1], W[2], W[3]);
    worst_vw = std::max(worst_vw, r.cwiseAbs().maxCoeff() / 20.0);
  }
  State home;
  REQUIRE(pose_state(d, d.home_p, d.home_psi, home));
  double gh[4];
  REQUIRE(reference_idm_state(home, d, gh) == 0);
  std::printf("[nacelle oracle %s] statics vs dV/dq: max rel dev %.3e; wrench virtual work %.3e; "
              "home Gamma (%.12f, %.12f, %.12f, %.12f) N m\n",
              d.name, worst, worst_vw, gh[0], gh[1], gh[2], gh[3]);
  CHECK(worst < 1e-8);
  CHECK(worst_vw < 1e-8);
  // At home the nacelle points between the legs: a symmetric load, equal torques.
  for (int i = 1; i < 4; ++i) CHECK(std::abs(gh[i] - gh[0]) < 1e-12 * std::abs(gh[0]));
}
