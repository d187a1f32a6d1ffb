// One row per bundled robot for the table-driven physics suites
// (test_power_balance.cpp, test_kernel_reference.cpp, ...). Each row extends
// the robot's wrench trait (wrench_robots.hpp: the kernel's entry points, the
// oracle's State/Params, random consistent states, the reference idm) with
// what the other shared checks need. Every robot keeps its own independent
// oracle (tests/physics/<robot>_model.hpp); only the shape of the checks is
// shared. Oracle side only: no generator code.
//
// A row R gives, beyond the wrench trait:
//   idm_k(x, p, g), idm_c(x, p, g): the kernel's idm on an oracle state with
//     oracle parameters, C++ and C ABI (parameter array in file order);
//   Case {name, p}; power_cases(): the named parameter sets of the power
//     balance (defaults, friction / rotor on and off, g0 = 0, robot-specific
//     ones), each checked with the C++ entry point; the first one also with
//     the C ABI; perturbed_cases(): perturbed sets (a fixed seed);
//   n_speeds, speed_name[k]; power(idm, p, k): the power balance along the
//     robot's k-th trajectory, idm(x, p, g) -> status; power_tol: the bound
//     on its worst relative residual; power_samples: the samples expected;
//   scaled_inertia(p): the parameters with one inertia scaled (a mutant's
//     kernel parameters: the oracle keeps p);
//   has_wrench_power: the power balance with an external wrench exists
//     (power_wrench(p, k)); extra state mutants in state_mutant(x).
//   idm_c_null(x, g): the C ABI with NULL parameters (the file's defaults);
//   perturb(rng): a parameter set with every factor in [0.7, 1.3];
//   draw_fast(rng, p, st): a random consistent state with large rates and
//     accelerations; extra_calls(st, kp, xdd, sum) (optional): more C++
//     entry points for the no-allocation check; ref_alloc_calls: the reference's calls in the
//     no-allocation check; ref_tol: the bound on ‖Γ_kernel − Γ_oracle‖∞ / ‖Γ_oracle‖∞.
#pragma once

#include "wrench_robots.hpp"

#include "delta_checks.hpp"
#include "gough_stewart_checks.hpp"
#include "nacelle_checks.hpp"
#include "orthoglide_checks.hpp"
#include "physics_checks.hpp"
#include "rrr3_checks.hpp"

#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace kedyn_physics {
namespace table {

struct PowerResult {
  int samples = 0;
  int failed = 0;
  double max_rel = 0.0;
};

template <class S>
PowerResult power_result(const S& s) {
  return PowerResult{s.samples, s.failed_states, s.max_rel};
}

template <class P>
struct CaseOf {
  std::string name;
  P p;
};

// The kernel's idm on oracle states and parameters, C++ and C ABI.
#define KEDYN_TABLE_IDM(ROBOT)                                                          \
  static int idm_k(const State& x, const Params& p, double* g) { return idm(x, kparams(p), g); } \
  static int idm_c(const State& x, const Params& p, double* g) {                        \
    double pa[n_params];                                                                \
    p.to_array(pa);                                                                     \
    return kedyn_##ROBOT##_idm(x.s.data(), x.sd.data(), x.sdd.data(), pa, g);           \
  }                                                                                     \
  static int idm_c_null(const State& x, double* g) {                                    \
    return kedyn_##ROBOT##_idm(x.s.data(), x.sd.data(), x.sdd.data(), nullptr, g);      \
  }

// Perturbed parameter sets of the five fixed-geometry-trajectory robots.
template <class P, class F>
std::vector<CaseOf<P>> perturbed_of(const F& perturb) {
  std::mt19937 rng(2718u);
  std::vector<CaseOf<P>> v;
  for (int i = 0; i < 4; ++i) v.push_back({"perturbed set " + std::to_string(i), perturb(rng)});
  return v;
}

// ---------------------------------------------------------------------------
struct FiveBar : wrench::FiveBarRobot {
  KEDYN_TABLE_IDM(five_bar)
  using Case = CaseOf<Params>;
  static constexpr int n_speeds = 2;
  static constexpr const char* speed_name[2] = {"x1", "x4"};
  static constexpr double power_tol = 1e-6;
  static constexpr int power_samples = five_bar::power_samples;
  static constexpr bool has_wrench_power = false;

  static constexpr double ref_tol = 1e-10;
  static constexpr int ref_alloc_calls = 10000;
  static Params perturb(std::mt19937& r) { return five_bar::perturbed_params(r, 0.3); }
  static bool draw_fast(std::mt19937& r, const Params& p, State& st) { return five_bar::random_state(r, p, st, 5.0, 200.0); }

  static std::vector<Case> power_cases() {
    const Params def{};
    Params g_off = def;
    g_off.g0 = 0.0;
    Params coulomb_only = def.without_friction();
    coulomb_only.fc = 0.05;
    return {{"defaults (friction + rotor on)", def},
            {"friction on, rotor off", def.without_rotor()},
            {"friction off, rotor on", def.without_friction()},
            {"friction off, rotor off", def.without_friction().without_rotor()},
            {"Coulomb only (fc = 0.05)", coulomb_only},
            {"g0 = 0, friction + rotor on", g_off},
            {"g0 = 0, friction off, rotor off", g_off.without_friction().without_rotor()}};
  }
  static std::vector<Case> perturbed_cases() {
    return perturbed_of<Params>([](std::mt19937& r) { return five_bar::perturbed_params(r, 0.2); });
  }
  template <class Idm>
  static PowerResult power(const Idm& idm, const Params& p, int k) {
    const five_bar::Lissajous traj = k == 0 ? five_bar::Lissajous{} : five_bar::Lissajous{}.scaled_speed(4.0);
    return power_result(five_bar::power_balance(idm, traj, p));
  }
  static Params scaled_inertia(Params p) {
    p.mE *= 10.0;
    return p;
  }
};

// ---------------------------------------------------------------------------
struct RRR3 : wrench::RRR3Robot {
  KEDYN_TABLE_IDM(rrr3)
  using Case = CaseOf<Params>;
  static constexpr int n_speeds = 2;
  static constexpr const char* speed_name[2] = {"x1", "x4"};
  static constexpr double power_tol = 1e-6;
  static constexpr int power_samples = rrr3::power_samples;
  static constexpr bool has_wrench_power = false;

  static constexpr double ref_tol = 1e-10;
  static constexpr int ref_alloc_calls = 10000;
  static Params perturb(std::mt19937& r) { return rrr3::perturbed_params(r, 0.3); }
  static bool draw_fast(std::mt19937& r, const Params& p, State& st) { return rrr3::random_state(r, p, st, 5.0, 200.0); }

  static std::vector<Case> power_cases() {
    const Params def{};
    Params coulomb_only = def.without_friction();
    coulomb_only.fc = 0.05;
    Params joints_only = def.without_friction();  // passive-joint friction alone, made large
    joints_only.fe = 0.05;
    joints_only.ft = 0.05;
    Params platform_only = def.without_friction().without_rotor();
    platform_only.mp = platform_only.ma = 0.0;
    return {{"defaults (friction + rotor on)", def},
            {"friction on, rotor off", def.without_rotor()},
            {"friction off, rotor on", def.without_friction()},
            {"friction off, rotor off", def.without_friction().without_rotor()},
            {"Coulomb only (fc = 0.05)", coulomb_only},
            {"elbow + tip viscous only (0.05)", joints_only},
            {"platform only (bars massless)", platform_only}};
  }
  static std::vector<Case> perturbed_cases() {
    return perturbed_of<Params>([](std::mt19937& r) { return rrr3::perturbed_params(r, 0.2); });
  }
  template <class Idm>
  static PowerResult power(const Idm& idm, const Params& p, int k) {
    const rrr3::PlatformTrajectory traj =
        k == 0 ? rrr3::PlatformTrajectory{} : rrr3::PlatformTrajectory{}.scaled_speed(4.0);
    return power_result(rrr3::power_balance(idm, traj, p));
  }
  static Params scaled_inertia(Params p) {
    p.mP *= 10.0;
    return p;
  }
};

// ---------------------------------------------------------------------------
struct Delta : wrench::DeltaRobot {
  KEDYN_TABLE_IDM(delta)
  using Case = CaseOf<Params>;
  static constexpr int n_speeds = 2;
  static constexpr const char* speed_name[2] = {"x1", "x4"};
  static constexpr double power_tol = 1e-6;
  static constexpr int power_samples = delta::power_samples;
  static constexpr bool has_wrench_power = false;

  static constexpr double ref_tol = 1e-10;
  static constexpr int ref_alloc_calls = 10000;
  static Params perturb(std::mt19937& r) { return delta::perturbed_params(r, 0.3); }
  static bool draw_fast(std::mt19937& r, const Params& p, State& st) { return delta::random_state(r, p, st, 5.0, 200.0); }

  static std::vector<Case> power_cases() {
    const Params def{};
    Params g_off = def;
    g_off.g0 = 0.0;
    Params coulomb_only = def.without_friction();
    coulomb_only.fc = 0.1;
    Params spherical_only = def.without_friction();
    spherical_only.fs = 0.05;
    return {{"defaults (friction + rotor on)", def},
            {"friction on, rotor off", def.without_rotor()},
            {"friction off, rotor on", def.without_friction()},
            {"friction off, rotor off", def.without_friction().without_rotor()},
            {"Coulomb only (fc = 0.1)", coulomb_only},
            {"spherical joints only (fs = 0.05)", spherical_only},
            {"g0 = 0, friction + rotor on", g_off},
            {"g0 = 0, friction off, rotor off", g_off.without_friction().without_rotor()}};
  }
  static std::vector<Case> perturbed_cases() {  // the trajectory stays regular
    return perturbed_of<Params>(
        [](std::mt19937& r) { return delta::perturbed_params_for(r, delta::Lissajous3{}, 0.2); });
  }
  // The samples depend on the geometry (lp, la) only: kept while it does not change.
  template <class Idm>
  static PowerResult power(const Idm& idm, const Params& p, int k) {
    static delta::PowerSamples smp[2];
    if (smp[k].x.empty() || smp[k].lp != p.lp || smp[k].la != p.la) {
      const delta::Lissajous3 traj = k == 0 ? delta::Lissajous3{} : delta::Lissajous3{}.scaled_speed(4.0);
      smp[k] = delta::make_power_samples(traj, p);
    }
    return power_result(delta::power_balance(idm, smp[k], p));
  }
  static Params scaled_inertia(Params p) {
    p.mP *= 10.0;
    return p;
  }
};

// ---------------------------------------------------------------------------
struct Orthoglide : wrench::OrthoglideRobot {
  KEDYN_TABLE_IDM(orthoglide)
  using Case = CaseOf<Params>;
  static constexpr int n_speeds = 2;
  static constexpr const char* speed_name[2] = {"x1", "x4"};
  static constexpr double power_tol = 1e-6;
  static constexpr int power_samples = orthoglide::power_samples;
  static constexpr bool has_wrench_power = false;

  static constexpr double ref_tol = 1e-10;
  static constexpr int ref_alloc_calls = 10000;
  static Params perturb(std::mt19937& r) { return orthoglide::perturbed_params(r, 0.3); }
  static bool draw_fast(std::mt19937& r, const Params& p, State& st) {
    return orthoglide::random_state(r, p, st, 5.0, 200.0);
  }

  static std::vector<Case> power_cases() {
    const Params def{};
    Params g_off = def;
    g_off.g0 = 0.0;
    Params coulomb_only = def.without_friction();
    coulomb_only.fc = 1.5;
    Params universal_only = def.without_friction();  // joint + tip friction alone, made large
    universal_only.fu = 0.5;
    Params no_bars = def.without_friction().without_rotor();
    no_bars.mb = 0.0;
    return {{"defaults (friction + rotor on)", def},
            {"friction on, rotor off", def.without_rotor()},
            {"friction off, rotor on", def.without_friction()},
            {"friction off, rotor off", def.without_friction().without_rotor()},
            {"Coulomb only (fc = 1.5)", coulomb_only},
            {"universal joints/tips only (fu = 0.5)", universal_only},
            {"massless bars, no friction", no_bars},
            {"g0 = 0, friction + rotor on", g_off},
            {"g0 = 0, friction off, rotor off", g_off.without_friction().without_rotor()}};
  }
  static std::vector<Case> perturbed_cases() {
    return perturbed_of<Params>([](std::mt19937& r) { return orthoglide::perturbed_params(r, 0.2); });
  }
  template <class Idm>
  static PowerResult power(const Idm& idm, const Params& p, int k) {
    const orthoglide::PlatformTrajectory traj =
        k == 0 ? orthoglide::PlatformTrajectory{} : orthoglide::PlatformTrajectory{}.scaled_speed(4.0);
    return power_result(orthoglide::power_balance(idm, traj, p));
  }
  static Params scaled_inertia(Params p) {
    p.mP *= 10.0;
    return p;
  }
};

// ---------------------------------------------------------------------------
struct GoughStewart : wrench::GoughStewartRobot {
  KEDYN_TABLE_IDM(gough_stewart)
  using Case = CaseOf<Params>;
  static constexpr int n_speeds = 2;
  static constexpr const char* speed_name[2] = {"x1", "x4"};
  static constexpr double power_tol = 1e-6;
  static constexpr int power_samples = gough_stewart::power_samples;
  static constexpr bool has_wrench_power = false;

  static constexpr double ref_tol = 1e-10;
  static constexpr int ref_alloc_calls = 2000;  // the reference (Eigen 6×6 LU) is slow in Debug + ASan builds
  static Params perturb(std::mt19937& r) { return gough_stewart::perturbed_params(r, 0.3); }
  // |v| <= 2.5 m/s, |ω| <= 5 rad/s, accelerations x25.
  static bool draw_fast(std::mt19937& r, const Params&, State& st) {
    return gough_stewart::random_state(r, st, 2.5, 5.0, 125.0, 250.0);
  }

  static std::vector<Case> power_cases() {
    const Params def{};
    Params g_off = def;
    g_off.g0 = 0.0;
    Params coulomb_only = def.without_friction();
    coulomb_only.fc = 4.0;
    Params joints_only = def.without_friction();
    joints_only.fu = 2.0;
    joints_only.ft = 3.0;
    Params platform_only = def.without_friction().without_rotor();
    platform_only.mcyl = platform_only.mrod = platform_only.Icyl = platform_only.Irod = 0.0;
    return {{"defaults (friction + rotor on)", def},
            {"friction on, rotor off", def.without_rotor()},
            {"friction off, rotor on", def.without_friction()},
            {"friction off, rotor off", def.without_friction().without_rotor()},
            {"Coulomb only (fc = 4)", coulomb_only},
            {"joint friction only (fu = 2, ft = 3)", joints_only},
            {"massless struts (platform only)", platform_only},
            {"g0 = 0, friction + rotor on", g_off},
            {"g0 = 0, friction off, rotor off", g_off.without_friction().without_rotor()}};
  }
  static std::vector<Case> perturbed_cases() {
    return perturbed_of<Params>([](std::mt19937& r) { return gough_stewart::perturbed_params(r, 0.2); });
  }
  // The samples depend on the trajectory only (literal geometry): built once.
  template <class Idm>
  static PowerResult power(const Idm& idm, const Params& p, int k) {
    static const gough_stewart::PowerSamples smp[2] = {
        gough_stewart::make_power_samples(gough_stewart::PoseTrajectory{}),
        gough_stewart::make_power_samples(gough_stewart::PoseTrajectory{}.scaled_speed(4.0))};
    return power_result(gough_stewart::power_balance(idm, smp[k], p));
  }
  static Params scaled_inertia(Params p) {
    p.mP *= 10.0;
    return p;
  }
};

// ---------------------------------------------------------------------------
// Nacelle robots: trajectories of the pose (p, ψ) around home, 60 samples,
// tolerance 1e-8, also with an external wrench.
template <class Base>
struct NacelleRow : Base {
  using typename Base::Params;
  using typename Base::State;
  using Case = CaseOf<Params>;
  static constexpr int n_speeds = 2;
  static constexpr const char* speed_name[2] = {"x1", "x2.5"};
  static constexpr double power_tol = 1e-8;
  static constexpr int power_samples = 60;
  static constexpr bool has_wrench_power = true;

  static constexpr double ref_tol = 1e-9;
  static constexpr int ref_alloc_calls = 10000;
  // A perturbed set (factors in [0.7, 1.3]) for which the motions near home
  // stay regular (nacelle::trajectory_regular along the power tests' path):
  // the oracle's random states near home are then reachable.
  static Params perturb(std::mt19937& r) {
    for (;;) {
      const Params q(nacelle::perturbed(r, Params{}, 0.3));
      if (nacelle::trajectory_regular(q, nacelle::Lissajous4{}, 0.05)) return q;
    }
  }
  static bool draw_fast(std::mt19937& r, const Params& p, State& st) { return nacelle::random_state(r, p, st, 5.0, 200.0); }

  static std::vector<Case> power_cases() {
    const Params d{};
    return {{"file parameters", d},
            {"friction off", Params(d.without_friction())},
            {"friction and rotors off", Params(d.without_friction().without_rotor())}};
  }
  static std::vector<Case> perturbed_cases() {
    std::mt19937 rng(6601u);
    const auto sets = nacelle::param_sets(rng, Params{}, nacelle::Lissajous4{});
    return {{"perturbed 1", Params(sets[3])}, {"perturbed 2", Params(sets[4])}};
  }
  static nacelle::Lissajous4 traj(int k) { return nacelle::scaled_speed(nacelle::Lissajous4{}, k == 0 ? 1.0 : 2.5); }
  template <class Idm>
  static PowerResult power(const Idm& idm, const Params& p, int k) {
    const nacelle::Power pw =
        nacelle::power_balance(p, traj(k), [&](const State& st, double* g) { return idm(st, p, g); });
    return PowerResult{pw.samples, pw.failed, pw.max_rel};
  }
  static PowerResult power_wrench(const Params& p, int k) {
    const double W[4] = {4.0, -3.0, 6.0, 0.5};
    const auto kp = Base::kparams(p);
    const nacelle::Power pw = nacelle::power_balance(
        p, traj(k), [&](const State& st, double* g) { return Base::idm_wrench(st, kp, W, g); }, W);
    return PowerResult{pw.samples, pw.failed, pw.max_rel};
  }
  static Params scaled_inertia(Params p) {
    p.It *= 10.0;
    return p;
  }
  // The C++ entry points beyond the wrench trait's (no-allocation check):
  // accelerations and check_state; returns the number of non-ok statuses.
  static int extra_calls(const State& st, const typename Base::KernelParams& kp, const double* xdd, double& sum) {
    double sdd[Base::n_rate], res[64];
    const int bad = Base::accelerations_k(st, kp, xdd, sdd) != 0 ? 1 : 0;
    Base::check_state_k(st, kp, res);
    sum += sdd[0] + res[0];
    return bad;
  }
  // The kernel fed the nacelle's rotation reversed (ẋ, ẍ negated).
  static State state_mutant(State m) {
    for (int c = 0; c < 3; ++c) {
      m.sd[nacelle::off_x + c] = -m.sd[nacelle::off_x + c];
      m.sdd[nacelle::off_x + c] = -m.sdd[nacelle::off_x + c];
    }
    return m;
  }
};

struct H4Base : wrench::H4Robot {
  static int accelerations_k(const State& x, const KernelParams& kp, const double* xdd, double* sdd) {
    return nacelle::H4Kernel::accelerations(x.s.data(), x.sd.data(), xdd, kp, sdd);
  }
  static void check_state_k(const State& x, const KernelParams& kp, double* res) {
    nacelle::H4Kernel::check_state(x.s.data(), x.sd.data(), kp, res);
  }
};
struct QuattroBase : wrench::QuattroRobot {
  static int accelerations_k(const State& x, const KernelParams& kp, const double* xdd, double* sdd) {
    return nacelle::QuattroKernel::accelerations(x.s.data(), x.sd.data(), xdd, kp, sdd);
  }
  static void check_state_k(const State& x, const KernelParams& kp, double* res) {
    nacelle::QuattroKernel::check_state(x.s.data(), x.sd.data(), kp, res);
  }
};
struct H4 : NacelleRow<H4Base> {
  KEDYN_TABLE_IDM(h4)
};
struct Quattro : NacelleRow<QuattroBase> {
  KEDYN_TABLE_IDM(quattro)
};

#undef KEDYN_TABLE_IDM

}  // namespace table
}  // namespace kedyn_physics

// One Catch2 test case per robot and check, tagged with the robot's name
// (ctest runs each robot's row as its own test: `<exe> [<robot>]`).
#define KEDYN_TABLE_ROWS(MACRO)                                        \
  MACRO(kedyn_physics::table::FiveBar, "five_bar")                     \
  MACRO(kedyn_physics::table::RRR3, "rrr3")                            \
  MACRO(kedyn_physics::table::Delta, "delta")                          \
  MACRO(kedyn_physics::table::Orthoglide, "orthoglide")                \
  MACRO(kedyn_physics::table::GoughStewart, "gough_stewart")           \
  MACRO(kedyn_physics::table::H4, "h4")                                \
  MACRO(kedyn_physics::table::Quattro, "quattro")
