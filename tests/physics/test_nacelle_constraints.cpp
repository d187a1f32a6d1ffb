// Motion constraints of the nacelle robots (h4, quattro: one row each):
//  1. the element rates and accelerations the kernels consume are the time
//     derivatives of the closure: 8th-order central differences of the
//     oracle's inverse-kinematics positions (s) and rates (sd) along a
//     smooth trajectory equal sd and sdd; the kernel's check_state is ~0 on
//     those states, and its accelerations() turns the differenced platform
//     acceleration into the differenced element accelerations;
//  2. check_state flags perturbed states: the residual named for the
//     perturbation (leg closure, closure rate, unit length, axis, nacelle
//     direction and rate) becomes non-zero with the expected size, the
//     others stay ~0.
#include "nacelle_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace kedyn_physics::nacelle;

namespace {

// Residual indices (generated <robot>_idm.hpp, "Residuals of check_state").
int r_arm_unit(int i) { return 6 * i + 0; }
int r_arm_axis(int i) { return 6 * i + 2; }
int r_rod_unit(int i) { return 6 * i + 4; }
int r_closure(int i) { return 24 + 6 * i; }
int r_closure_dot(int i) { return 24 + 6 * i + 3; }
constexpr int r_x_unit = 48, r_x_axis = 49, r_x_dot = 50;

template <class R>
double norm3(const R& r, int o) {
  return std::sqrt(r[o] * r[o] + r[o + 1] * r[o + 1] + r[o + 2] * r[o + 2]);
}

}  // namespace

TEMPLATE_TEST_CASE("nacelle: the rates the kernel consumes are the time derivatives of the closure",
                   "[physics][nacelle][constraints]", KEDYN_NACELLE_ROBOTS) {
  using K = TestType;
  const Desc d = K::desc();
  const typename K::KP kp = K::kparams(d);
  static_assert(K::n_residuals == 51, "residual list");
  Lissajous4 L;
  for (double& w : L.w) w *= 2.0;
  const double h = 1e-3;
  double worst_sd = 0.0, worst_sdd = 0.0, worst_res = 0.0, worst_acc = 0.0;
  int n = 0;
  for (int k = 0; k < 50; ++k) {
    const double t = L.period() * (k + 0.5) / 50.0;
    State st, nb[2][4];
    REQUIRE(L.state(d, t, st));
    for (int j = 1; j <= 4; ++j) {
      REQUIRE(L.state(d, t + j * h, nb[0][j - 1]));
      REQUIRE(L.state(d, t - j * h, nb[1][j - 1]));
    }
    double fd_sd[n_rate], fd_sdd[n_rate];
    double scale_sd = 1.0, scale_sdd = 1.0;
    for (int e = 0; e < n_rate; ++e) {
      double fp[4], fm[4], gp[4], gm[4];
      for (int j = 0; j < 4; ++j) {
        fp[j] = nb[0][j].s[e]; fm[j] = nb[1][j].s[e];
        gp[j] = nb[0][j].sd[e]; gm[j] = nb[1][j].sd[e];
      }
      fd_sd[e] = diff8(fp, fm, h);
      fd_sdd[e] = diff8(gp, gm, h);
      scale_sd = std::max(scale_sd, std::abs(st.sd[e]));
      scale_sdd = std::max(scale_sdd, std::abs(st.sdd[e]));
    }
    for (int e = 0; e < n_rate; ++e) {
      worst_sd = std::max(worst_sd, std::abs(fd_sd[e] - st.sd[e]) / scale_sd);
      worst_sdd = std::max(worst_sdd, std::abs(fd_sdd[e] - st.sdd[e]) / scale_sdd);
    }
    // check_state on the consistent state: every residual ~0.
    double res[K::n_residuals];
    K::check_state(st.s.data(), st.sd.data(), kp, res);
    for (double r : res) worst_res = std::max(worst_res, std::abs(r));
    // accelerations() from the differenced platform acceleration (a, x_ddot).
    double xdd[6], sdd[n_rate];
    for (int c = 0; c < 6; ++c) xdd[c] = fd_sdd[off_p + c];
    REQUIRE(K::accelerations(st.s.data(), st.sd.data(), xdd, kp, sdd) == 0);
    for (int e = 0; e < n_rate; ++e) worst_acc = std::max(worst_acc, std::abs(sdd[e] - fd_sdd[e]) / scale_sdd);
    ++n;
  }
  std::printf("[nacelle %s constraints] %d trajectory samples: FD(s) vs sd %.3e, FD(sd) vs sdd %.3e (relative); "
              "check_state max |residual| %.3e; accelerations(FD platform acc) vs FD(sd) %.3e\n",
              K::name, n, worst_sd, worst_sdd, worst_res, worst_acc);
  CHECK(worst_sd < 1e-9);
  CHECK(worst_sdd < 1e-9);
  CHECK(worst_res < 1e-12);
  CHECK(worst_acc < 1e-9);
}

TEMPLATE_TEST_CASE("nacelle: check_state flags perturbed states", "[physics][nacelle][constraints]",
                   KEDYN_NACELLE_ROBOTS) {
  using K = TestType;
  const Desc d = K::desc();
  const typename K::KP kp = K::kparams(d);
  std::mt19937 rng(7701u);
  const double eps = 1e-4;
  int cases = 0;
  double worst_other = 0.0, worst_size = 0.0;
  // flagged: the residual entries (offset, count) expected non-zero, of expected 2-norm `size`
  // (size < 0: only clearly non-zero, 2-norm > |size|); every other entry must stay ~0.
  auto expect = [&](const State& x, std::vector<std::pair<int, int>> flagged, double size) {
    double res[K::n_residuals];
    K::check_state(x.s.data(), x.sd.data(), kp, res);
    std::vector<char> is_flagged(K::n_residuals, 0);
    double n2 = 0.0;
    for (auto [o, c] : flagged)
      for (int e = o; e < o + c; ++e) {
        is_flagged[e] = 1;
        n2 += res[e] * res[e];
      }
    const double nrm = std::sqrt(n2);
    if (size > 0.0) {
      worst_size = std::max(worst_size, std::abs(nrm / size - 1.0));
      CHECK(std::abs(nrm / size - 1.0) < 1e-3);
    } else {
      CHECK(nrm > -size);
    }
    for (int e = 0; e < K::n_residuals; ++e)
      if (!is_flagged[e]) worst_other = std::max(worst_other, std::abs(res[e]));
    ++cases;
  };
  for (int rep = 0; rep < 5; ++rep) {
    State st;
    REQUIRE(random_state(rng, d, st));
    for (int i = 0; i < n_legs; ++i) {
      INFO("leg " << i + 1);
      const Vec3 z = d.axis(i);
      const Vec3 xp = load3(st.s.data(), off_arm(i)), yp = z.cross(xp);
      const Vec3 xa = load3(st.s.data(), off_rod(i));
      const Vec3 na = xa.cross(z).normalized();  // ⟂ x_a
      // Arm turned by eps about its axis: the closure is off by lp·2 sin(eps/2).
      {
        State x = st;
        put3(x.s, off_arm(i), std::cos(eps) * xp + std::sin(eps) * yp);
        put3(x.sd, off_arm(i), Vec3::Zero());  // keep the rate conditions out of it
        State y = st;
        put3(y.sd, off_arm(i), Vec3::Zero());
        double r0[K::n_residuals];
        K::check_state(y.s.data(), y.sd.data(), kp, r0);
        double r1[K::n_residuals];
        K::check_state(x.s.data(), x.sd.data(), kp, r1);
        CHECK(std::abs(norm3(r1, r_closure(i)) / (d.lp * 2.0 * std::sin(0.5 * eps)) - 1.0) < 1e-6);
        CHECK(std::abs(r1[r_arm_unit(i)]) < 1e-14);
        CHECK(std::abs(r1[r_arm_axis(i)]) < 1e-14);
        ++cases;
      }
      // Rod rate off the closure by eps along n ⟂ x_a: closure rate off by la·eps.
      {
        State x = st;
        put3(x.sd, off_rod(i), load3(st.sd.data(), off_rod(i)) + eps * na);
        expect(x, {{r_closure_dot(i), 3}}, d.la * eps);
      }
      // Rod not of unit length.
      {
        State x = st;
        put3(x.s, off_rod(i), (1.0 + eps) * xa);
        expect(x, {{r_rod_unit(i), 1}, {r_closure(i), 3}, {r_closure_dot(i), 3}, {6 * i + 5, 1}}, -0.5 * eps);
      }
      // Arm tilted out of its joint plane (x_p·z ≠ 0).
      {
        State x = st;
        put3(x.s, off_arm(i), (xp + eps * z).normalized());
        expect(x, {{r_arm_axis(i), 2}, {6 * i + 1, 1}, {r_closure(i), 3}, {r_closure_dot(i), 3}}, -0.5 * eps);
      }
    }
    // The nacelle lifted by eps: every closure off by eps.
    {
      State x = st;
      put3(x.s, off_p, st.m.p + Vec3(0.0, 0.0, eps));
      std::vector<std::pair<int, int>> fl;
      for (int i = 0; i < n_legs; ++i) fl.push_back({r_closure(i), 3});
      expect(x, fl, 2.0 * eps);
    }
    // The nacelle direction out of the plane ⟂ z.
    {
      State x = st;
      put3(x.s, off_x, (dir_x(st.m.psi) + eps * Vec3::UnitZ()).normalized());
      std::vector<std::pair<int, int>> fl = {{r_x_axis, 1}, {r_x_dot, 1}, {r_x_unit, 1}};
      for (int i = 0; i < n_legs; ++i) fl.push_back({r_closure(i), 3}), fl.push_back({r_closure_dot(i), 3});
      expect(x, fl, -0.5 * eps);
    }
    // The nacelle rate with a component along x.
    {
      State x = st;
      put3(x.sd, off_x, load3(st.sd.data(), off_x) + eps * dir_x(st.m.psi));
      std::vector<std::pair<int, int>> fl = {{r_x_dot, 1}};
      for (int i = 0; i < n_legs; ++i) fl.push_back({r_closure_dot(i), 3});
      expect(x, fl, -0.5 * eps);
    }
    // The nacelle turned by eps (x rotated, legs not): the tips move by (L/2) eps.
    {
      State x = st;
      put3(x.s, off_x, dir_x(st.m.psi + eps));
      std::vector<std::pair<int, int>> fl = {{r_x_dot, 1}};
      for (int i = 0; i < n_legs; ++i) fl.push_back({r_closure(i), 3}), fl.push_back({r_closure_dot(i), 3});
      expect(x, fl, -0.5 * (0.5 * d.Ln) * eps);
    }
  }
  std::printf("[nacelle %s constraints] check_state on %d perturbed states: expected residual sizes within %.3e "
              "(relative), unrelated entries <= %.3e\n",
              K::name, cases, worst_size, worst_other);
  CHECK(worst_other < 1e-12);
}
