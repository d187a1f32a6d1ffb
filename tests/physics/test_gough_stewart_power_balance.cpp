// Power balance of the generated Gough–Stewart kernel along smooth
// trajectories that translate and rotate the platform:
//   Σ Γ_k ḋ_k = d/dt (T + V) + P_diss,
// T, V from the bodies (oracle: cylinder, rod, rotor ½ m ḋ², platform with
// its full inertia R I Rᵀ), d/dt by an 8th-order central difference, P_diss
// from the friction laws of the file (actuators fv, fc on ḋ; base universal
// joints fu on ω_strut; tips ft on ω_platform − ω_strut).
#include "gough_stewart_checks.hpp"
#include "gough_stewart_kernel_access.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <random>

using namespace kedyn_physics::gough_stewart;

namespace {

struct Case {
  const char* name;
  GoughStewartParams p;
};

// The samples depend on the trajectory only: built once, shared by every case.
const PowerSamples& samples(int k) {
  static const PowerSamples smp[2] = {make_power_samples(PoseTrajectory{}),
                                      make_power_samples(PoseTrajectory{}.scaled_speed(4.0))};
  return smp[k];
}

void run_cases(const char* api, int (*idm)(const GoughStewartState&, const GoughStewartParams&, double*),
               const Case* cases, int n_cases) {
  const char* tnames[] = {"x1", "x4"};
  for (int k = 0; k < 2; ++k) {
    for (int c = 0; c < n_cases; ++c) {
      const PowerStats s = power_balance(idm, samples(k), cases[c].p);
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

TEST_CASE("gough_stewart kernel: power balance, friction and rotor inertia on and off",
          "[physics][gough_stewart][power]") {
  const GoughStewartParams def{};
  GoughStewartParams g_off = def;
  g_off.g0 = 0.0;
  GoughStewartParams coulomb_only = def.without_friction();
  coulomb_only.fc = 4.0;
  GoughStewartParams joints_only = def.without_friction();
  joints_only.fu = 2.0;
  joints_only.ft = 3.0;
  GoughStewartParams platform_only = def.without_friction().without_rotor();
  platform_only.mcyl = platform_only.mrod = platform_only.Icyl = platform_only.Irod = 0.0;
  const Case cases[] = {
      {"defaults (friction + rotor on)", def},
      {"friction on, rotor off", def.without_rotor()},
      {"friction off, rotor on", def.without_friction()},
      {"friction off, rotor off", def.without_friction().without_rotor()},
      {"Coulomb only (fc = 4)", coulomb_only},
      {"joint friction only (fu = 2, ft = 3)", joints_only},
      {"massless struts (platform only)", platform_only},
      {"g0 = 0, friction + rotor on", g_off},
      {"g0 = 0, friction off, rotor off", g_off.without_friction().without_rotor()},
  };
  run_cases("idm", kernel_idm, cases, 9);
  run_cases("C ABI", kernel_idm_c, cases, 1);
}

TEST_CASE("gough_stewart kernel: power balance with perturbed parameters", "[physics][gough_stewart][power]") {
  std::mt19937 rng(2718u);
  Case cases[4];
  char names[4][32];
  for (int i = 0; i < 4; ++i) {
    std::snprintf(names[i], sizeof names[i], "perturbed set %d", i);
    cases[i] = {names[i], perturbed_params(rng, 0.2)};
  }
  run_cases("idm", kernel_idm, cases, 4);
}
