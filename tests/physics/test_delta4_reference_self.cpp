// The 4-axis Delta oracle (delta4_model.hpp) against itself, no kernel.
//  1. Kinematics: every entry of ṡ, s̈ its inverse kinematics writes, and
//     q̇, q̈, φ̇, φ̈, ḋ, d̈, are the time derivatives (8th-order central
//     differences) of its positions along a smooth trajectory; the closures
//     hold; home is the file's branch (arms outward).
//  2. In-phase cardans are homokinetic: the motor angle φ (from the base
//     cardan's motor-side pin z × s_p) equals ψ, and that pin is parallel to t.
//  3. The shaft's angular velocity: ω_s against vee(Ṙ_s R_sᵀ) with Ṙ_s by
//     central differences of R_s in time, its spin ω·x too (and METHOD §8's
//     closed form of the spin as a cross-check), ω̇_s against differences of ω_s.
//  4. Its Kane Γ obeys the power balance Γ·(q̇, φ̇) = dE/dt + P_friction,
//     friction on and off, perturbed parameters, the shaft's spin energy in E.
//  5. At rest its Γ is the statics of the potential energy (virtual work);
//     in motion it equals Lagrange's equations in X = (p, ψ) built from the
//     energies alone: d/dt ∂T/∂Ẋ − ∂T/∂X + ∂V/∂X + ∂R/∂Ẋ + Coulomb = J_qᵀ Γ,
//     every derivative by central differences (no accelerations, no partial
//     velocities of the model).
//  6. With I1a = I2a = 0 it is a plain strut plus a rotor: the motor torque
//     is (Im + It) ψ̈ + (fv4 + fvt) ψ̇ + fc4 sign ψ̇, the spin terms gone.
#include "delta4_model.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace kedyn_physics::delta4;

namespace {

double wrap(double a) { return std::remainder(a, 2.0 * pi); }

Vec3 vee_skew(const Mat3& W) {  // the axial vector of W's skew part
  const Mat3 S = 0.5 * (W - W.transpose());
  return Vec3(S(2, 1), S(0, 2), S(1, 0));
}

}  // namespace

TEST_CASE("delta4 oracle: IK rates and accelerations are the time derivatives of its positions",
          "[physics][delta4][oracle][kinematics]") {
  const Desc d{};
  const Trajectory L;
  const double h = 1e-3;
  double worst_sd = 0, worst_sdd = 0, worst_q = 0, worst_closure = 0, worst_unit = 0;
  int n = 0;
  for (int k = 0; k < 40; ++k) {
    const double t = 2.0 * pi * (k + 0.5) / 40.0;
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
    // Scalar coordinates: q_i, φ, d.
    auto check_scalar = [&](auto get, auto get_d, double val_d, double val_dd) {
      double fp[4], fm[4], gp[4], gm[4];
      for (int j = 0; j < 4; ++j) {
        fp[j] = get(nb[0][j]); fm[j] = get(nb[1][j]);
        gp[j] = get_d(nb[0][j]); gm[j] = get_d(nb[1][j]);
      }
      worst_q = std::max({worst_q, std::abs(diff8(fp, fm, h) - val_d) / (1.0 + std::abs(val_d)),
                          std::abs(diff8(gp, gm, h) - val_dd) / (1.0 + std::abs(val_dd))});
    };
    for (int i = 0; i < n_arms; ++i)
      check_scalar([i](const State& x) { return x.q[i]; }, [i](const State& x) { return x.qd[i]; }, st.qd[i],
                   st.qdd[i]);
    // φ unwrapped around its value at t.
    check_scalar([&](const State& x) { return st.phi + wrap(x.phi - st.phi); },
                 [](const State& x) { return x.phid; }, st.phid, st.phidd);
    check_scalar([](const State& x) { return x.d; }, [](const State& x) { return x.dd; }, st.dd, st.ddd);
    // Closures and unit vectors.
    for (int i = 0; i < n_arms; ++i) {
      const Vec3 c = d.base[i] + d.lp * load3(st.s.data(), off_arm(i)) + d.la * load3(st.s.data(), off_rod(i)) -
                     (st.m.p + d.attach[i]);
      worst_closure = std::max(worst_closure, c.norm());
      worst_unit = std::max({worst_unit, std::abs(load3(st.s.data(), off_arm(i)).norm() - 1.0),
                             std::abs(load3(st.s.data(), off_rod(i)).norm() - 1.0)});
    }
    const Vec3 c4 = d.base4 + st.s[off_d4] * load3(st.s.data(), off_x4) - (st.m.p + d.attach4);
    worst_closure = std::max(worst_closure, c4.norm());
    worst_unit = std::max({worst_unit, std::abs(load3(st.s.data(), off_x4).norm() - 1.0),
                           std::abs(load3(st.s.data(), off_tool).norm() - 1.0),
                           std::abs(load3(st.s.data(), off_tool).z())});
    ++n;
  }
  std::printf("[delta4 oracle] kinematics: %d samples, FD(s) vs sd %.3e, FD(sd) vs sdd %.3e, q/phi/d rates %.3e, "
              "closure %.3e m, unit %.3e\n",
              n, worst_sd, worst_sdd, worst_q, worst_closure, worst_unit);
  CHECK(worst_sd < 1e-9);
  CHECK(worst_sdd < 1e-9);
  CHECK(worst_q < 1e-9);
  CHECK(worst_closure < 1e-14);
  CHECK(worst_unit < 1e-15);
}

TEST_CASE("delta4 oracle: home is the file's branch, arms outward", "[physics][delta4][oracle]") {
  const Desc d{};
  State st;
  REQUIRE(pose_state(d, d.home_p, d.home_psi, st));
  for (int i = 0; i < n_arms; ++i) {
    INFO("arm " << i + 1);
    const Vec3 xp = load3(st.s.data(), off_arm(i));
    const Vec3 A = d.base[i] + d.lp * xp, B = d.home_p + d.attach[i];
    CHECK(sign0(d.axis(i).dot((B - d.base[i]).cross(A - d.base[i]))) == -1.0);
    CHECK(xp.dot(d.radial(i)) > 0.0);  // the elbow outside the base circle
    // The nacelle/delta oracles' closed form of this branch.
    const Vec3 D = B - d.base[i];
    const double ca = D.dot(d.radial(i)), cb = D.dot(d.down_dir(i));
    const double K = (D.squaredNorm() + d.lp * d.lp - d.la * d.la) / (2.0 * d.lp);
    CHECK(std::abs(wrap(st.q[i] - (std::atan2(cb, ca) - std::acos(K / std::hypot(ca, cb))))) < 1e-14);
  }
  CHECK(st.shaft_cond > 0.99);  // the shaft hangs nearly vertical
  CHECK(std::abs(st.phi - d.home_psi) < 1e-15);
  std::printf("[delta4 oracle] home: q = (%.5f, %.5f, %.5f) rad, d = %.4f m, conds legs %.3f %.3f %.3f shaft %.3f "
              "platform %.3f\n",
              st.q[0], st.q[1], st.q[2], st.d, st.leg_cond[0], st.leg_cond[1], st.leg_cond[2], st.shaft_cond,
              st.platform_cond);
}

TEST_CASE("delta4 oracle: in-phase cardans turn the motor with the tool (phi = psi)", "[physics][delta4][oracle]") {
  const Desc d{};
  std::mt19937 rng(4101);
  double worst_phi = 0, worst_phid = 0, worst_phidd = 0, worst_pin = 0, worst_row = 0, min_tilt = 1;
  for (int n = 0; n < 2000; ++n) {
    State st;
    REQUIRE(random_state(rng, d, st, 1.0, 10.0, 6.0, 60.0, 0.05));
    const Kin k = kinematics(d, st.m);
    worst_phi = std::max(worst_phi, std::abs(wrap(st.phi - st.m.psi)));
    worst_phid = std::max(worst_phid, std::abs(st.phid - st.m.psid) / (1.0 + std::abs(st.m.psid)));
    worst_phidd = std::max(worst_phidd, std::abs(st.phidd - st.m.psidd) / (1.0 + std::abs(st.m.psidd)));
    worst_pin = std::max(worst_pin, k.sh.m.normalized().cross(k.t).norm());
    const Partials J = partials(d, st.m);
    worst_row = std::max(worst_row, (J.Jq.row(3).transpose() - Vec4(0, 0, 0, 1)).norm());
    min_tilt = std::min(min_tilt, k.sh.cond);
  }
  std::printf("[delta4 oracle] phi = psi over 2000 random states (|x.z| >= %.3f): |phi - psi| %.2e rad, "
              "phi_dot %.2e, phi_ddot %.2e (relative), |m x t| %.2e, |J_q row 4 - e_psi| %.2e\n",
              min_tilt, worst_phi, worst_phid, worst_phidd, worst_pin, worst_row);
  CHECK(worst_phi < 1e-13);
  CHECK(worst_phid < 1e-12);
  CHECK(worst_phidd < 1e-11);
  CHECK(worst_pin < 1e-13);
  CHECK(worst_row < 1e-12);

  // The shaft alone, far beyond the arms' reach: tilts down to |x.z| = 0.05,
  // the tool pin anywhere, shaft up or down.
  double wide_phi = 0, wide_phid = 0, wide_phidd = 0, wide_min = 1;
  int wide = 0;
  for (int n = 0; n < 20000 && wide < 5000; ++n) {
    PoseMotion m;
    m.p = Vec3(uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -1.5, 1.5));
    m.psi = uniform(rng, -pi, pi);
    m.v = Vec3(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2));
    m.a = Vec3(uniform(rng, -20, 20), uniform(rng, -20, 20), uniform(rng, -20, 20));
    m.psid = uniform(rng, -10, 10);
    m.psidd = uniform(rng, -100, 100);
    const Kin k = kinematics(d, m);
    if (k.sh.cond < 0.05 || k.sh.d < 0.2) continue;
    ++wide;
    wide_min = std::min(wide_min, k.sh.cond);
    wide_phi = std::max(wide_phi, std::abs(wrap(k.sh.phi - m.psi)));
    wide_phid = std::max(wide_phid, std::abs(k.sh.phid - m.psid) / (1.0 + std::abs(m.psid)));
    wide_phidd = std::max(wide_phidd, std::abs(k.sh.phidd - m.psidd) / (1.0 + std::abs(m.psidd)));
  }
  std::printf("[delta4 oracle] phi = psi, shaft alone (%d poses, |x.z| >= %.3f): |phi - psi| %.2e rad, phi_dot %.2e, "
              "phi_ddot %.2e (relative)\n",
              wide, wide_min, wide_phi, wide_phid, wide_phidd);
  CHECK(wide > 1000);
  CHECK(wide_phi < 1e-13);
  CHECK(wide_phid < 1e-11);
  CHECK(wide_phidd < 1e-9);
}

TEST_CASE("delta4 oracle: the shaft's angular velocity and spin from differences of R_s",
          "[physics][delta4][oracle][spin]") {
  const Desc d{};
  const Trajectory L = Trajectory{}.scaled_speed(1.5);
  const double h = 1e-3;
  auto Rs = [&](double t) { return kinematics(d, L.eval(t)).sh.F.R(); };
  auto ws = [&](double t) { return kinematics(d, L.eval(t)).sh.w; };
  double worst_w = 0, worst_spin = 0, worst_wd = 0, worst_orth = 0, worst_method = 0, max_spin = 0,
         max_spin_gap = 0;
  for (int k = 0; k < 60; ++k) {
    const double t = 2.0 * pi * (k + 0.5) / 60.0;
    const Kin kin = kinematics(d, L.eval(t));
    const ShaftKin& S = kin.sh;
    const Mat3 R = S.F.R();
    worst_orth = std::max(worst_orth, (R.transpose() * R - Mat3::Identity()).norm());
    const Mat3 Rd = central_diff8_mat(Rs, t, h);
    const Vec3 w_fd = vee_skew(Rd * R.transpose());
    const double scale = 1.0 + S.w.norm();
    worst_w = std::max(worst_w, (w_fd - S.w).norm() / scale);
    worst_spin = std::max(worst_spin, std::abs(w_fd.dot(S.x) - S.w.dot(S.x)) / scale);
    max_spin = std::max(max_spin, std::abs(S.w.dot(S.x)));
    // The spin is not the tool rate's projection ψ̇ (x·z): the cardans add a term.
    max_spin_gap = std::max(max_spin_gap, std::abs(S.w.dot(S.x) - kin.m.psid * S.x.z()));
    // ω̇ against differences of ω.
    Vec3 wd_fd = Vec3::Zero();
    {
      static constexpr double c[4] = {4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0};
      for (int j = 1; j <= 4; ++j) wd_fd += c[j - 1] * (ws(t + j * h) - ws(t - j * h));
      wd_fd /= h;
    }
    worst_wd = std::max(worst_wd, (wd_fd - S.wd).norm() / (1.0 + S.wd.norm()));
    // METHOD §8's closed form: θ̇ = [ψ̇ (x·z) + (x·t) t·(x × ẋ)] / (1 − (x·t)²).
    const double xt = S.x.dot(kin.t);
    const double th_method = (kin.m.psid * S.x.z() + xt * kin.t.dot(S.x.cross(S.xd))) / (1.0 - xt * xt);
    worst_method = std::max(worst_method, std::abs(th_method - S.w.dot(S.x)) / scale);
  }
  std::printf("[delta4 oracle] shaft: |R^T R - I| %.2e, |w - vee(FD(R) R^T)| %.2e, spin w.x vs FD %.2e, "
              "w_dot vs FD(w) %.2e (relative), METHOD 8 spin formula vs the model %.2e; max |w.x| %.3f rad/s, "
              "max |w.x - psi_dot (x.z)| %.3f rad/s\n",
              worst_orth, worst_w, worst_spin, worst_wd, worst_method, max_spin, max_spin_gap);
  CHECK(worst_orth < 1e-14);
  CHECK(worst_w < 1e-9);
  CHECK(worst_spin < 1e-9);
  CHECK(worst_wd < 1e-8);
  CHECK(worst_method < 1e-12);
  CHECK(max_spin > 1.0);
}

namespace {

struct Balance {
  double worst = 0, scale = 0, max_spin_E = 0, max_T = 0;
};

// Γ·(q̇, φ̇) − dE/dt − P_friction along the trajectory, E from the bodies
// (shaft spin included), dE/dt by 8th-order central differences.
Balance power_balance(const Desc& d, const Trajectory& L, int samples) {
  Balance b;
  const double h = 1e-4;
  for (int k = 0; k < samples; ++k) {
    const double t = 2.0 * pi * (k + 0.5) / samples;
    State st;
    REQUIRE(L.state(d, t, st));
    double G[4];
    REQUIRE(reference_idm(st, d, G) == 0);
    const double Pin = input_power(G, st);
    const double dE = central_diff8(
        [&](double tau) {
          const Energies e = energies(d, L.eval(tau));
          return e.T + e.V;
        },
        t, h);
    const Kin kin = kinematics(d, st.m);
    const double Pf = dissipated_power(d, kin);
    b.worst = std::max(b.worst, std::abs(Pin - dE - Pf));
    b.scale = std::max({b.scale, std::abs(Pin), std::abs(dE)});
    b.max_spin_E = std::max(b.max_spin_E, spin_energy(d, kin));
    b.max_T = std::max(b.max_T, energies(d, kin).T);
  }
  return b;
}

}  // namespace

TEST_CASE("delta4 oracle: Kane's torques obey the power balance", "[physics][delta4][oracle][power]") {
  std::mt19937 rng(4102);
  struct Case {
    const char* name;
    Desc d;
    Trajectory L;
  };
  const Case cases[] = {
      {"defaults", Desc{}, Trajectory{}},
      {"friction off", Desc{}.without_friction(), Trajectory{}},
      {"friction off, fast", Desc{}.without_friction(), Trajectory{}.scaled_speed(2.0)},
      {"viscous only, fast", Desc{}.without_coulomb(), Trajectory{}.scaled_speed(2.0)},
      {"perturbed 1", perturbed(rng), Trajectory{}},
      {"perturbed 2", perturbed(rng), Trajectory{}.scaled_speed(1.5)},
      {"large axial inertia", [] { Desc x{}; x.I1a = 2e-3; x.I2a = 1e-3; return x; }(), Trajectory{}.scaled_speed(1.5)},
  };
  for (const Case& c : cases) {
    const Balance b = power_balance(c.d, c.L, 80);
    std::printf("[delta4 oracle] power balance (%s): max |Gamma.q_dot - dE/dt - P_f| %.3e W of %.3e W (rel %.2e); "
                "max spin energy %.3e J of max T %.3e J\n",
                c.name, b.worst, b.scale, b.worst / b.scale, b.max_spin_E, b.max_T);
    INFO(c.name);
    CHECK(b.worst < 1e-8 * b.scale);
    CHECK(b.max_spin_E > 0.0);
  }
}

TEST_CASE("delta4 oracle: statics by virtual work", "[physics][delta4][oracle][static]") {
  std::mt19937 rng(4103);
  double worst = 0, scale = 0, worst_motor = 0;
  for (int n = 0; n < 50; ++n) {
    const Desc d = n % 2 ? perturbed(rng) : Desc{};
    State st;
    REQUIRE(random_state(rng, d, st, 0.0, 0.0, 0.0, 0.0));
    double G[4];
    REQUIRE(reference_idm(st, d, G) == 0);
    const Vec4 Gv = static_gamma_virtual_work(d, st.m.p, st.m.psi);
    for (int k = 0; k < 4; ++k) {
      worst = std::max(worst, std::abs(G[k] - Gv(k)));
      scale = std::max(scale, std::abs(Gv(k)));
    }
    worst_motor = std::max(worst_motor, std::abs(G[3]));
  }
  std::printf("[delta4 oracle] statics: max |Gamma_Kane - Gamma_virtual_work| %.3e N m of %.3e N m; max |motor| %.2e\n",
              worst, scale, worst_motor);
  CHECK(worst < 1e-9 * scale);
  CHECK(worst_motor < 1e-12);  // gravity does no work through ψ
}

TEST_CASE("delta4 oracle: without axial inertia the shaft is a plain strut plus a rotor",
          "[physics][delta4][oracle][axial]") {
  std::mt19937 rng(4104);
  double worst_strut = 0, worst_motor = 0, min_spin_share = 1e9, max_spin_share = 0, worst_arm_change = 0;
  for (int n = 0; n < 500; ++n) {
    const Desc d = n % 2 ? perturbed(rng) : Desc{};
    State st;
    REQUIRE(random_state(rng, d, st));
    double G0[4], Gs[4], G[4];
    REQUIRE(reference_idm(st, d.without_axial(), G0) == 0);
    REQUIRE(strut_rotor_idm(st, d, Gs) == 0);
    REQUIRE(reference_idm(st, d, G) == 0);
    double scale = 1.0;
    for (int k = 0; k < 4; ++k) scale = std::max(scale, std::abs(Gs[k]));
    for (int k = 0; k < 4; ++k) worst_strut = std::max(worst_strut, std::abs(G0[k] - Gs[k]) / scale);
    worst_motor = std::max(worst_motor, std::abs(G0[3] - strut_motor_torque(st, d)) /
                                            (1e-3 + std::abs(strut_motor_torque(st, d))));
    // What the axial inertia adds to the motor torque, relative to it.
    const double share = std::abs(G[3] - G0[3]) / std::max(std::abs(G[3]), 1e-12);
    min_spin_share = std::min(min_spin_share, share);
    max_spin_share = std::max(max_spin_share, share);
    for (int k = 0; k < 3; ++k) worst_arm_change = std::max(worst_arm_change, std::abs(G[k] - G0[k]) / scale);
  }
  std::printf("[delta4 oracle] I1a = I2a = 0 (500 random states): |Gamma - strut+rotor| %.2e (relative), motor torque "
              "vs closed form %.2e; the file's I1a, I2a change the arm torques by up to %.2e (relative)\n",
              worst_strut, worst_motor, worst_arm_change);
  CHECK(worst_strut < 1e-12);
  CHECK(worst_motor < 1e-12);
  (void)min_spin_share;
  (void)max_spin_share;
  // What the axial inertia adds to the motor torque along smooth moves:
  // max |Γ4 − Γ4(I_a = 0)| over max |Γ4|.
  for (const bool friction : {true, false})
  for (double speed : {1.0, 2.0}) {
    const Desc d = friction ? Desc{} : Desc{}.without_friction();
    const Trajectory L = Trajectory{}.scaled_speed(speed);
    double max_gap = 0, max_g4 = 0, max_g40 = 0;
    for (int k = 0; k < 400; ++k) {
      State st;
      REQUIRE(L.state(d, 2.0 * pi * (k + 0.5) / 400, st));
      double G[4], G0[4];
      REQUIRE(reference_idm(st, d, G) == 0);
      REQUIRE(reference_idm(st, d.without_axial(), G0) == 0);
      max_gap = std::max(max_gap, std::abs(G[3] - G0[3]));
      max_g4 = std::max(max_g4, std::abs(G[3]));
      max_g40 = std::max(max_g40, std::abs(G0[3]));
    }
    std::printf("[delta4 oracle] spin terms on the trajectory (speed x%.0f, friction %s): max |Gamma_4 - Gamma_4(I_a = 0)| %.3e N m, "
                "max |Gamma_4| %.3e N m (%.1f%%), max |Gamma_4(I_a = 0)| %.3e N m\n",
                speed, friction ? "on" : "off", max_gap, max_g4, 100 * max_gap / max_g4, max_g40);
    CHECK(max_gap > 0.01 * max_g4);
  }
}

namespace {

// T and V at a pose with the rates Ẋ replaced.
Energies energies_at(const Desc& d, PoseMotion m, const Vec4& Xd) {
  m.v = Xd.head<3>();
  m.psid = Xd(3);
  return energies(d, m);
}

// Lagrange's equations from the energies, by central differences.
Vec4 lagrange_gamma(const Desc& d, const Trajectory& L, double t) {
  const PoseMotion m = L.eval(t);
  const Vec4 Xd = m.Xd();
  // ∂T/∂Ẋ_k: T is quadratic in Ẋ, so a unit central difference is exact.
  auto dT_dXd = [&](const PoseMotion& mm, const Vec4& xd, int k) {
    const Vec4 e = Vec4::Unit(k);
    return 0.5 * (energies_at(d, mm, xd + e).T - energies_at(d, mm, xd - e).T);
  };
  Vec4 F;
  const double ht = 1e-3, hx = 1e-4;
  for (int k = 0; k < 4; ++k) {
    const double ddt = central_diff8([&](double tau) { const PoseMotion mt = L.eval(tau); return dT_dXd(mt, mt.Xd(), k); },
                                     t, ht);
    const double dTdX = central_diff8(
        [&](double u) {
          PoseMotion mu = m;
          if (k < 3) mu.p(k) += u - t; else mu.psi += u - t;
          return energies_at(d, mu, Xd).T;
        },
        t, hx);
    const double dVdX = central_diff8(
        [&](double u) {
          PoseMotion mu = m;
          if (k < 3) mu.p(k) += u - t; else mu.psi += u - t;
          return energies(d, mu).V;
        },
        t, hx);
    // Rayleigh: P_viscous = 2 R is quadratic in Ẋ.
    const Desc dv = d.without_coulomb();
    PoseMotion mp_ = m, mm_ = m;
    const Vec4 e = Vec4::Unit(k);
    mp_.v = (Xd + e).head<3>(); mp_.psid = Xd(3) + e(3);
    mm_.v = (Xd - e).head<3>(); mm_.psid = Xd(3) - e(3);
    const double dR = 0.25 * (dissipated_power(dv, kinematics(dv, mp_)) - dissipated_power(dv, kinematics(dv, mm_)));
    F(k) = ddt - dTdX + dVdX + dR;
  }
  // Joint rates of the unit task rates: J_q, and the Coulomb terms.
  Mat4 Jq;
  for (int k = 0; k < 4; ++k) {
    PoseMotion mk = m;
    mk.v = Vec4::Unit(k).head<3>();
    mk.psid = k == 3 ? 1.0 : 0.0;
    State sk;
    REQUIRE(inverse_kinematics(d, mk, sk));
    Jq.col(k) = sk.actuator_rates();
  }
  State st;
  REQUIRE(inverse_kinematics(d, m, st));
  const Vec4 qd = st.actuator_rates();
  for (int i = 0; i < 3; ++i) F += d.fc * sign0(qd(i)) * Jq.row(i).transpose();
  F += d.fc4 * sign0(qd(3)) * Jq.row(3).transpose();
  return Mat4(Jq.transpose()).partialPivLu().solve(F);
}

}  // namespace

TEST_CASE("delta4 oracle: Kane's torques are Lagrange's equations from the energies", "[physics][delta4][oracle][lagrange]") {
  std::mt19937 rng(4105);
  struct Case {
    const char* name;
    Desc d;
    Trajectory L;
  };
  Desc big = Desc{};
  big.I1a = 2e-3;
  big.I2a = 1e-3;
  const Case cases[] = {{"defaults", Desc{}, Trajectory{}},
                        {"friction off, fast", Desc{}.without_friction(), Trajectory{}.scaled_speed(2.0)},
                        {"perturbed", perturbed(rng), Trajectory{}.scaled_speed(1.5)},
                        {"large axial inertia", big, Trajectory{}.scaled_speed(1.5)}};
  for (const Case& c : cases) {
    double worst = 0.0, worst_motor = 0.0;
    for (int k = 0; k < 40; ++k) {
      const double t = 2.0 * pi * (k + 0.5) / 40;
      State st;
      REQUIRE(c.L.state(c.d, t, st));
      double G[4];
      REQUIRE(reference_idm(st, c.d, G) == 0);
      const Vec4 GL = lagrange_gamma(c.d, c.L, t);
      double scale = 0.0;
      for (int j = 0; j < 3; ++j) scale = std::max(scale, std::abs(G[j]));
      for (int j = 0; j < 3; ++j) worst = std::max(worst, std::abs(G[j] - GL(j)) / scale);
      worst_motor = std::max(worst_motor, std::abs(G[3] - GL(3)) / std::max(std::abs(G[3]), 1e-3));
    }
    std::printf("[delta4 oracle] Lagrange from the energies (%s): arms %.2e, motor %.2e (relative)\n", c.name, worst,
                worst_motor);
    INFO(c.name);
    CHECK(worst < 1e-8);
    CHECK(worst_motor < 1e-7);
  }
}
