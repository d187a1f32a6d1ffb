// Power balance of the generated 3-RRR kernel along smooth trajectories:
//   Σ Γ_k q̇_k = d/dt (T + V) + P_diss,
// T, V from the bodies' positions and velocities (oracle), d/dt by an
// 8th-order central difference, P_diss from the friction laws of the file
// (actuators: viscous + Coulomb; elbows and tips: viscous on the relative
// rates). The file's gravity is normal to the plane: V is constant.
#include "rrr3_checks.hpp"
#include "rrr3_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <random>

using namespace kedyn_physics::rrr3;

namespace {

struct Case {
  const char* name;
  RRR3Params p;
};

void run_cases(const char* api, int (*idm)(const RRR3State&, const RRR3Params&, double*), const Case* cases,
               int n_cases) {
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

TEST_CASE("rrr3 kernel: power balance, friction and rotor inertia on and off", "[physics][rrr3][power]") {
  const RRR3Params def{};
  RRR3Params coulomb_only = def.without_friction();
  coulomb_only.fc = 0.05;
  RRR3Params joints_only = def.without_friction();  // passive-joint friction alone, made large
  joints_only.fe = 0.05;
  joints_only.ft = 0.05;
  RRR3Params platform_only = def.without_friction().without_rotor();
  platform_only.mp = platform_only.ma = 0.0;
  const Case cases[] = {
      {"defaults (friction + rotor on)", def},
      {"friction on, rotor off", def.without_rotor()},
      {"friction off, rotor on", def.without_friction()},
      {"friction off, rotor off", def.without_friction().without_rotor()},
      {"Coulomb only (fc = 0.05)", coulomb_only},
      {"elbow + tip viscous only (0.05)", joints_only},
      {"platform only (bars massless)", platform_only},
  };
  run_cases("idm", kernel_idm, cases, 7);
  run_cases("C ABI", kernel_idm_c, cases, 1);
}

TEST_CASE("rrr3 kernel: power balance with perturbed parameters", "[physics][rrr3][power]") {
  std::mt19937 rng(2718u);
  Case cases[4];
  char names[4][32];
  for (int i = 0; i < 4; ++i) {
    std::snprintf(names[i], sizeof names[i], "perturbed set %d", i);
    cases[i] = {names[i], perturbed_params(rng, 0.2)};
  }
  run_cases("idm", kernel_idm, cases, 4);
}
