// The generated 4-axis Delta kernel (robots/delta4.yaml, kedyn::delta4)
// against the independent oracle (delta4_model.hpp), which models the shaft
// with an explicit orientation and shares no code with the generator:
//  1. idm equals the oracle's Kane solution on random consistent states
//     (defaults, friction and rotors off, perturbed parameters, a large axial
//     inertia), every torque to 1e-9 relative; C++ and C ABI agree to the bit
//     and a NULL parameter array gives the defaults;
//  2. power balance through the kernel: Γ·(q̇, φ̇) = dE/dt + P_friction along
//     smooth trajectories, E from the oracle's bodies (the shaft's spin energy
//     included);
//  3. statics: at rest Γ is the virtual work of gravity (∂V/∂X by differences);
//  4. a shaft approaching horizontal (|x·z| → 0) gives leg_singular and zero
//     torques through both entry points; a non-finite entry gives invalid_input;
//  5. fdm: from the oracle's Γ it returns xdd = (a, ẗ) of the state; random
//     torques survive Γ → fdm → (oracle inverse kinematics) → idm;
//  6. with I1a = I2a = 0 the kernel is the oracle's plain strut plus rotor,
//     its motor torque (Im + It) ψ̈ + (fv4 + fvt) ψ̇ + fc4 sign ψ̇.
#include "delta4_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

using namespace kedyn_physics::delta4;

static_assert(kk::n_xdd == n_xdd, "delta4 fdm: xdd = (a, t_ddot)");

namespace {

const double nan_ = std::numeric_limits<double>::quiet_NaN();

// Per-torque relative difference, each torque against itself (the motor's is
// two orders below the arms').
double rel_gamma(const double* G, const double* R) {
  double scale = 0.0, worst = 0.0;
  for (int k = 0; k < n_actuators; ++k) scale = std::max(scale, std::abs(R[k]));
  for (int k = 0; k < n_actuators; ++k)
    worst = std::max(worst, std::abs(G[k] - R[k]) / std::max({std::abs(R[k]), 1e-3 * scale, 1e-12}));
  return worst;
}

Desc large_axial() {
  Desc d{};
  d.I1a = 2e-3;
  d.I2a = 1e-3;
  return d;
}

}  // namespace

TEST_CASE("delta4 kernel: idm equals the oracle's Kane solution on random consistent states",
          "[physics][delta4][kernel]") {
  std::mt19937 rng(4201);
  const Desc cases[] = {Desc{}, Desc{}.without_friction().without_rotor(), perturbed(rng), perturbed(rng),
                        large_axial(), Desc{}.without_axial()};
  double worst = 0.0;
  int n = 0;
  for (const Desc& d : cases) {
    for (int k = 0; k < 300; ++k) {
      State st;
      REQUIRE(random_state(rng, d, st));
      double R[4], G[4], Gc[4];
      REQUIRE(reference_idm(st, d, R) == 0);
      REQUIRE(kernel_idm(st, d, G) == 0);
      REQUIRE(kernel_idm_c(st, d, Gc) == 0);
      CHECK(std::memcmp(G, Gc, sizeof G) == 0);
      worst = std::max(worst, rel_gamma(G, R));
      ++n;
    }
  }
  // NULL parameters = the file's defaults.
  {
    State st;
    REQUIRE(random_state(rng, Desc{}, st));
    double G[4], Gc[4];
    REQUIRE(kernel_idm(st, Desc{}, G) == 0);
    REQUIRE(kedyn_delta4_idm(st.s.data(), st.sd.data(), st.sdd.data(), nullptr, Gc) == 0);
    CHECK(std::memcmp(G, Gc, sizeof G) == 0);
  }
  std::printf("[delta4 kernel] idm vs oracle (%d states): max per-torque relative difference %.2e\n", n, worst);
  CHECK(worst < 1e-9);
}

TEST_CASE("delta4 kernel: power balance along smooth trajectories", "[physics][delta4][kernel][power]") {
  std::mt19937 rng(4202);
  struct Case {
    const char* name;
    Desc d;
    Trajectory L;
  };
  const Case cases[] = {{"defaults", Desc{}, Trajectory{}},
                        {"friction off, fast", Desc{}.without_friction(), Trajectory{}.scaled_speed(2.0)},
                        {"perturbed", perturbed(rng), Trajectory{}.scaled_speed(1.5)},
                        {"large axial inertia", large_axial(), Trajectory{}.scaled_speed(1.5)}};
  const double h = 1e-4;
  for (const Case& c : cases) {
    double worst = 0.0, scale = 0.0;
    for (int k = 0; k < 80; ++k) {
      const double t = 2.0 * pi * (k + 0.5) / 80;
      State st;
      REQUIRE(c.L.state(c.d, t, st));
      double G[4];
      REQUIRE(kernel_idm(st, c.d, G) == 0);
      const double Pin = input_power(G, st);
      const double dE = central_diff8(
          [&](double tau) {
            const Energies e = energies(c.d, c.L.eval(tau));
            return e.T + e.V;
          },
          t, h);
      const double Pf = dissipated_power(c.d, kinematics(c.d, st.m));
      worst = std::max(worst, std::abs(Pin - dE - Pf));
      scale = std::max({scale, std::abs(Pin), std::abs(dE)});
    }
    std::printf("[delta4 kernel] power balance (%s): max |Gamma.q_dot - dE/dt - P_f| %.3e W of %.3e W\n", c.name,
                worst, scale);
    INFO(c.name);
    CHECK(worst < 1e-8 * scale);
  }
}

TEST_CASE("delta4 kernel: statics is the virtual work of gravity", "[physics][delta4][kernel][static]") {
  std::mt19937 rng(4203);
  double worst = 0.0, scale = 0.0, worst_motor = 0.0;
  for (int n = 0; n < 50; ++n) {
    const Desc d = n % 2 ? perturbed(rng) : Desc{};
    State st;
    REQUIRE(random_state(rng, d, st, 0.0, 0.0, 0.0, 0.0));
    double G[4];
    REQUIRE(kernel_idm(st, d, G) == 0);
    const Vec4 Gv = static_gamma_virtual_work(d, st.m.p, st.m.psi);
    for (int k = 0; k < 4; ++k) {
      worst = std::max(worst, std::abs(G[k] - Gv(k)));
      scale = std::max(scale, std::abs(Gv(k)));
    }
    worst_motor = std::max(worst_motor, std::abs(G[3]));
  }
  std::printf("[delta4 kernel] statics: max |Gamma - virtual work| %.3e N m of %.3e N m; max |motor| %.2e N m\n",
              worst, scale, worst_motor);
  CHECK(worst < 1e-9 * scale);
  CHECK(worst_motor < 1e-12);
}

namespace {

// Both entry points give `status` and zero torques.
void expect_status(const double* s, const double* sd, const double* sdd, int status) {
  double g[4] = {nan_, nan_, nan_, nan_}, gc[4] = {nan_, nan_, nan_, nan_};
  CHECK(kernel_idm_raw(s, sd, sdd, Desc{}, g) == status);
  CHECK(kernel_idm_raw_c(s, sd, sdd, nullptr, gc) == status);
  for (int k = 0; k < n_actuators; ++k) {
    CHECK(g[k] == 0.0);
    CHECK(gc[k] == 0.0);
  }
}

}  // namespace

TEST_CASE("delta4 kernel: a shaft approaching horizontal is leg singular", "[physics][delta4][kernel][status]") {
  const int leg_singular = static_cast<int>(kk::Status::leg_singular);
  const int ok = static_cast<int>(kk::Status::ok);
  std::mt19937 rng(4204);
  for (int n = 0; n < 20; ++n) {
    State st;
    REQUIRE(random_state(rng, Desc{}, st));
    const Vec3 t = load3(st.s.data(), off_tool);
    const Vec3 hz = Vec3::UnitZ().cross(t);  // horizontal, ⊥ t (1 − (x·t)² = 1)
    INFO("state " << n);
    // Exactly horizontal, and tilted by 1e-11 rad: leg_singular, zeros.
    for (double eps : {0.0, 1e-11, -1e-11}) {
      State x = st;
      const Vec3 xs = (hz + eps * Vec3::UnitZ()).normalized();
      put3(x.s, off_x4, xs);
      put3(x.sd, off_x4, load3(st.sd.data(), off_x4) - xs * xs.dot(load3(st.sd.data(), off_x4)));
      expect_status(x.s.data(), x.sd.data(), x.sdd.data(), leg_singular);
    }
    // Tilted by 1e-3 rad: regular for the leg test.
    {
      State x = st;
      const Vec3 xs = (hz - 1e-3 * Vec3::UnitZ()).normalized();
      put3(x.s, off_x4, xs);
      double g[4];
      CHECK(kernel_idm_raw(x.s.data(), x.sd.data(), x.sdd.data(), Desc{}, g) != leg_singular);
    }
    // The consistent state itself is regular.
    double g[4];
    CHECK(kernel_idm(st, Desc{}, g) == ok);
  }
  // Approaching horizontal along a path of directions: the status flips only
  // below the documented threshold (|x·z| ~ 1e-9), the torques stay finite.
  {
    State st;
    REQUIRE(random_state(rng, Desc{}, st));
    const Vec3 t = load3(st.s.data(), off_tool);
    const Vec3 hz = Vec3::UnitZ().cross(t);
    for (double c = 1e-1; c > 1e-14; c *= 0.1) {
      State x = st;
      put3(x.s, off_x4, (hz - c * Vec3::UnitZ()).normalized());
      double g[4];
      const int s = kernel_idm(x, Desc{}, g);
      INFO("|x.z| = " << c);
      if (c > 1e-7) CHECK(s != leg_singular);
      if (c < 1e-11) CHECK(s == leg_singular);
      for (double v : g) CHECK(std::isfinite(v));
    }
  }
}

TEST_CASE("delta4 kernel: a non-finite input gives invalid_input and zeros", "[physics][delta4][kernel][status]") {
  const int invalid = static_cast<int>(kk::Status::invalid_input);
  std::mt19937 rng(4205);
  State st;
  REQUIRE(random_state(rng, Desc{}, st));
  // Entries every correct kernel reads (p1.x, the shaft's x, d and rates,
  // the tool's t, ṫ, ẗ, the platform's a); platform.p may legitimately be unread.
  for (int e : {0, off_x4, off_x4 + 2, off_d4, off_tool, off_tool + 1}) {
    State x = st;
    x.s[e] = nan_;
    expect_status(x.s.data(), x.sd.data(), x.sdd.data(), invalid);
  }
  for (int e : {off_x4, off_d4, off_tool}) {
    State x = st;
    x.sd[e] = std::numeric_limits<double>::infinity();
    expect_status(x.s.data(), x.sd.data(), x.sdd.data(), invalid);
  }
  for (int e : {off_x4, off_d4, off_p, off_p + 2, off_tool + 1}) {
    State x = st;
    x.sdd[e] = -std::numeric_limits<double>::infinity();
    expect_status(x.s.data(), x.sd.data(), x.sdd.data(), invalid);
  }
}

TEST_CASE("delta4 kernel: fdm returns the state's accelerations and inverts idm", "[physics][delta4][kernel][fdm]") {
  std::mt19937 rng(4206);
  const Desc cases[] = {Desc{}, Desc{}.without_friction().without_rotor(), perturbed(rng), large_axial()};
  double worst_xdd = 0.0, worst_rt = 0.0, worst_c = 0.0, worst_radial = 0.0;
  for (const Desc& d : cases) {
    for (int k = 0; k < 200; ++k) {
      State st;
      REQUIRE(random_state(rng, d, st));
      double R[4];
      REQUIRE(reference_idm(st, d, R) == 0);
      double xdd[n_xdd], xddc[n_xdd];
      REQUIRE(kernel_fdm(st, d, R, xdd) == 0);
      REQUIRE(kernel_fdm_c(st, d, R, xddc) == 0);
      for (int c = 0; c < n_xdd; ++c) worst_c = std::max(worst_c, std::abs(xdd[c] - xddc[c]));
      const Vec3 a = load3(xdd, 0), tdd = load3(xdd, 3);
      const Vec3 a_ref = st.m.a, tdd_ref = load3(st.sdd.data(), off_tool);
      worst_xdd = std::max({worst_xdd, (a - a_ref).norm() / (1.0 + a_ref.norm()),
                            (tdd - tdd_ref).norm() / (1.0 + tdd_ref.norm())});
      // Random torques: Γ → fdm → xdd → (oracle IK: a, ψ̈ = z·(t × ẗ)) → idm → Γ.
      double G[4];
      for (int c = 0; c < 3; ++c) G[c] = uniform(rng, -20.0, 20.0);
      G[3] = uniform(rng, -0.5, 0.5);
      REQUIRE(kernel_fdm(st, d, G, xdd) == 0);
      const Vec3 t = load3(st.s.data(), off_tool);
      // ẗ's radial part is −ψ̇² t (t stays a unit vector ⊥ z).
      const Vec3 tdd2 = load3(xdd, 3);
      worst_radial = std::max({worst_radial, std::abs(tdd2.dot(t) + st.m.psid * st.m.psid),
                               std::abs(tdd2.z())});
      PoseMotion m = st.m;
      m.a = load3(xdd, 0);
      m.psidd = Vec3::UnitZ().dot(t.cross(tdd2));
      State st2;
      REQUIRE(inverse_kinematics(d, m, st2));
      double G2[4];
      REQUIRE(kernel_idm(st2, d, G2) == 0);
      worst_rt = std::max(worst_rt, rel_gamma(G2, G));
    }
  }
  std::printf("[delta4 kernel] fdm: |xdd - (a, t_ddot)| %.2e (relative), C vs C++ %.1e, Gamma -> fdm -> idm %.2e, "
              "t_ddot consistency %.2e\n",
              worst_xdd, worst_c, worst_rt, worst_radial);
  CHECK(worst_c == 0.0);
  CHECK(worst_xdd < 1e-9);
  CHECK(worst_rt < 1e-9);
  CHECK(worst_radial < 1e-9);
}

TEST_CASE("delta4 kernel: with I1a = I2a = 0 it is a plain strut plus a rotor", "[physics][delta4][kernel][axial]") {
  std::mt19937 rng(4207);
  double worst = 0.0, worst_motor = 0.0, min_gap = 1e9;
  for (int n = 0; n < 300; ++n) {
    const Desc d = n % 2 ? perturbed(rng) : Desc{};
    State st;
    REQUIRE(random_state(rng, d, st));
    double G0[4], S[4], G[4];
    REQUIRE(kernel_idm(st, d.without_axial(), G0) == 0);
    REQUIRE(strut_rotor_idm(st, d, S) == 0);
    REQUIRE(kernel_idm(st, d, G) == 0);
    worst = std::max(worst, rel_gamma(G0, S));
    const double closed = strut_motor_torque(st, d);
    worst_motor = std::max(worst_motor, std::abs(G0[3] - closed) / std::max(std::abs(closed), 1e-6));
    min_gap = std::min(min_gap, std::abs(G[3] - G0[3]));
  }
  std::printf("[delta4 kernel] I1a = I2a = 0: kernel vs strut+rotor %.2e, motor vs closed form %.2e; "
              "min |Gamma_4(I_a) - Gamma_4(0)| %.2e N m\n",
              worst, worst_motor, min_gap);
  CHECK(worst < 1e-9);
  CHECK(worst_motor < 1e-9);
}
