// Power balance of the generated Delta kernel along smooth trajectories:
//   Σ Γ_k q̇_k = d/dt (T + V) + P_diss,
// T, V from the bodies' positions and velocities (oracle), d/dt by an
// 8th-order central difference, P_diss from the friction laws of the file
// (actuators fv, fc on q̇; elbows and tips fs on the relative angular velocity).
#include "delta_checks.hpp"
#include "delta_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <random>

using namespace kedyn_physics::delta;

namespace {

struct Case {
  const char* name;
  DeltaParams p;
};

void run_cases(const char* api, int (*idm)(const DeltaState&, const DeltaParams&, double*), const Case* cases,
               int n_cases) {
  const Lissajous3 trajs[] = {Lissajous3{}, Lissajous3{}.scaled_speed(4.0)};
  const char* tnames[] = {"x1", "x4"};
  for (int k = 0; k < 2; ++k) {
    PowerSamples smp = make_power_samples(trajs[k], cases[0].p);
    for (int c = 0; c < n_cases; ++c) {
      if (cases[c].p.lp != smp.lp || cases[c].p.la != smp.la) smp = make_power_samples(trajs[k], cases[c].p);
      const PowerStats s = power_balance(idm, smp, cases[c].p);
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

TEST_CASE("delta kernel: power balance, friction and rotor inertia on and off", "[physics][delta][power]") {
  const DeltaParams def{};
  DeltaParams g_off = def;
  g_off.g0 = 0.0;
  DeltaParams coulomb_only = def.without_friction();
  coulomb_only.fc = 0.1;
  DeltaParams spherical_only = def.without_friction();
  spherical_only.fs = 0.05;
  const Case cases[] = {
      {"defaults (friction + rotor on)", def},
      {"friction on, rotor off", def.without_rotor()},
      {"friction off, rotor on", def.without_friction()},
      {"friction off, rotor off", def.without_friction().without_rotor()},
      {"Coulomb only (fc = 0.1)", coulomb_only},
      {"spherical joints only (fs = 0.05)", spherical_only},
      {"g0 = 0, friction + rotor on", g_off},
      {"g0 = 0, friction off, rotor off", g_off.without_friction().without_rotor()},
  };
  run_cases("idm", kernel_idm, cases, 8);
  run_cases("C ABI", kernel_idm_c, cases, 1);
}

TEST_CASE("delta kernel: power balance with perturbed parameters", "[physics][delta][power]") {
  std::mt19937 rng(2718u);
  Case cases[4];
  char names[4][32];
  for (int i = 0; i < 4; ++i) {
    std::snprintf(names[i], sizeof names[i], "perturbed set %d", i);
    cases[i] = {names[i], perturbed_params_for(rng, Lissajous3{}, 0.2)};  // trajectory stays regular
  }
  run_cases("idm", kernel_idm, cases, 4);
}
