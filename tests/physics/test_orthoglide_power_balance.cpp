// Power balance of the generated Orthoglide kernel along smooth trajectories:
//   Σ Γ_k ḋ_k = d/dt (T + V) + P_diss,
// T, V from the bodies' positions and velocities (oracle), d/dt by an
// 8th-order central difference, P_diss from the friction laws of the file
// (sliders: viscous + Coulomb on ḋ; universal joints and tips: viscous on the
// relative angular velocity of bar and carriage / platform).
#include "orthoglide_checks.hpp"
#include "orthoglide_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <random>

using namespace kedyn_physics::orthoglide;

namespace {

struct Case {
  const char* name;
  OrthoglideParams p;
};

void run_cases(const char* api, int (*idm)(const OrthoglideState&, const OrthoglideParams&, double*),
               const Case* cases, int n_cases) {
  const PlatformTrajectory trajs[] = {PlatformTrajectory{}, PlatformTrajectory{}.scaled_speed(4.0)};
  const char* tnames[] = {"x1", "x4"};
  for (int c = 0; c < n_cases; ++c) {
    for (int k = 0; k < 2; ++k) {
      const PowerStats s = power_balance(idm, trajs[k], cases[c].p);
      char label[160];
      std::snprintf(label, sizeof label, "%s, %s, speed %s", api, cases[c].name, tnames[k]);
      print_power_stats(label, s);
      INFO(label);
      CHECK(s.failed_states == 0);
      CHECK(s.samples == power_samples);
      CHECK(s.max_rel < 1e-6);
    }
  }
}

}  // namespace

TEST_CASE("orthoglide kernel: power balance, friction and rotor inertia on and off",
          "[physics][orthoglide][power]") {
  const OrthoglideParams def{};
  OrthoglideParams g_off = def;
  g_off.g0 = 0.0;
  OrthoglideParams coulomb_only = def.without_friction();
  coulomb_only.fc = 1.5;
  OrthoglideParams universal_only = def.without_friction();  // joint + tip friction alone, made large
  universal_only.fu = 0.5;
  OrthoglideParams no_bars = def.without_friction().without_rotor();
  no_bars.mb = 0.0;
  const Case cases[] = {
      {"defaults (friction + rotor on)", def},
      {"friction on, rotor off", def.without_rotor()},
      {"friction off, rotor on", def.without_friction()},
      {"friction off, rotor off", def.without_friction().without_rotor()},
      {"Coulomb only (fc = 1.5)", coulomb_only},
      {"universal joints/tips only (fu = 0.5)", universal_only},
      {"massless bars, no friction", no_bars},
      {"g0 = 0, friction + rotor on", g_off},
      {"g0 = 0, friction off, rotor off", g_off.without_friction().without_rotor()},
  };
  run_cases("idm", kernel_idm, cases, 9);
  run_cases("C ABI", kernel_idm_c, cases, 1);
}

TEST_CASE("orthoglide kernel: power balance with perturbed parameters", "[physics][orthoglide][power]") {
  std::mt19937 rng(2718u);
  Case cases[4];
  char names[4][32];
  for (int i = 0; i < 4; ++i) {
    std::snprintf(names[i], sizeof names[i], "perturbed set %d", i);
    cases[i] = {names[i], perturbed_params(rng, 0.2)};
  }
  run_cases("idm", kernel_idm, cases, 4);
}
