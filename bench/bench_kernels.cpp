// Timings of the generated kernels against the numeric reference of the
// same method (tests/physics), for every bundled robot, all on the same
// consistent states:
//   (a) ROBOT/kernel     kernel with run-time parameters (kedyn_ROBOT),
//   (b) ROBOT/baked      the --bake kernel (kedyn_ROBOT_baked),
//   (c) ROBOT/reference  the hand-written fixed-size Eigen reference,
//   (d) five_bar/encoders  five-bar fed by encoders (forward kinematics + kernel),
//   (e) ROBOT/planner  the planner path: from_pose (the platform's pose, twist
//       and acceleration to s, sd, sdd), then the kernel.
// Per robot, 64 random consistent states are built once, before any timing,
// and cycled; every case of a robot reads the same states, and the run-time
// kernel gets the reference's parameter values (which are the robot file's,
// the values --bake folds in). At start-up every case is checked against the
// reference on all 64 states (relative deviation <= 1e-9, status ok); the
// program aborts otherwise.
// The reference is called through a non-inlined wrapper with the kernel's
// signature, so that both pay one function call per evaluation and the
// compiler cannot hoist work of the reference out of the timing loop.
// `bench_kernels --calls CASE N` runs one case N times, for callgrind.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "delta_baked_idm.hpp"
#include "delta_idm.hpp"
#include "delta_model.hpp"
#include "five_bar_baked_idm.hpp"
#include "five_bar_encoders.hpp"
#include "five_bar_idm.hpp"
#include "five_bar_model.hpp"
#include "gough_stewart_baked_idm.hpp"
#include "gough_stewart_idm.hpp"
#include "gough_stewart_model.hpp"
#include "h4_baked_idm.hpp"
#include "h4_idm.hpp"
#include "nacelle_kernel_access.hpp"
#include "orthoglide_baked_idm.hpp"
#include "orthoglide_idm.hpp"
#include "orthoglide_model.hpp"
#include "quattro_baked_idm.hpp"
#include "quattro_idm.hpp"
#include "rrr3_baked_idm.hpp"
#include "rrr3_idm.hpp"
#include "rrr3_model.hpp"

#define KEDYN_BENCH_NOINLINE __attribute__((noinline))

namespace {

constexpr int n_states = 64;  // a power of two: the cycle index is i & (n_states - 1)
constexpr std::uint32_t seed = 2026u;
constexpr double tolerance = 1e-9;

// The run-time and the --bake kernel of a robot, with one signature, and the
// planner path: from_pose then idm (run-time parameters).
#define KEDYN_BENCH_KERNELS(ROBOT)                                                                      \
  static constexpr int n_pose = kedyn::ROBOT::n_pose, n_twist = kedyn::ROBOT::n_twist;                 \
  static int planner(const double* pose, const double* twist, const double* accel, const KernelParams& p, \
                     double* g) noexcept {                                                              \
    double s[kedyn::ROBOT::n_state], sd[kedyn::ROBOT::n_rate], sdd[kedyn::ROBOT::n_rate];               \
    const kedyn::ROBOT::Status st = kedyn::ROBOT::from_pose(pose, twist, accel, p, s, sd, sdd);         \
    if (st != kedyn::ROBOT::Status::ok) return static_cast<int>(st);                                    \
    return static_cast<int>(kedyn::ROBOT::idm(s, sd, sdd, p, g));                                       \
  }                                                                                                     \
  static int kernel(const double* s, const double* sd, const double* sdd, const KernelParams& p,        \
                    double* g) noexcept {                                                               \
    return static_cast<int>(kedyn::ROBOT::idm(s, sd, sdd, p, g));                                       \
  }                                                                                                     \
  static int baked(const double* s, const double* sd, const double* sdd, double* g) noexcept {         \
    static constexpr kedyn::ROBOT##_baked::Params bp{};                                                 \
    return static_cast<int>(kedyn::ROBOT##_baked::idm(s, sd, sdd, bp, g));                              \
  }

// One robot: its oracle types, how to draw a consistent state, and the three
// evaluations with one signature. KEDYN_BENCH_ROBOT fills in the parts that
// differ only by name.
#define KEDYN_BENCH_ROBOT(ROBOT, STATE, PARAMS)                                                          \
  static constexpr const char* name = #ROBOT;                                                           \
  static constexpr int na = kedyn::ROBOT::n_actuators;                                                  \
  using State = kedyn_physics::ROBOT::STATE;                                                            \
  using RefParams = kedyn_physics::ROBOT::PARAMS;                                                       \
  using KernelParams = kedyn::ROBOT::Params;                                                            \
  static_assert(kedyn::ROBOT::n_state == kedyn_physics::ROBOT::n_state, "state size");                 \
  static_assert(kedyn::ROBOT::n_rate == kedyn_physics::ROBOT::n_rate, "rate size");                    \
  static_assert(kedyn::ROBOT::n_actuators == kedyn_physics::ROBOT::n_actuators, "actuators");          \
  static_assert(kedyn::ROBOT::n_params == kedyn_physics::ROBOT::n_params, "parameters");               \
  static_assert(sizeof(KernelParams) == kedyn::ROBOT::n_params * sizeof(double), "Params: doubles");   \
  static KernelParams kernel_params(const RefParams& p) {                                               \
    KernelParams kp;                                                                                    \
    kedyn_physics::ROBOT::assign_params(kp, p);                                                         \
    return kp;                                                                                          \
  }                                                                                                     \
  KEDYN_BENCH_KERNELS(ROBOT)                                                                            \
  KEDYN_BENCH_NOINLINE static int reference(const double* s, const double* sd, const double* sdd,     \
                                            const RefParams& p, double* g) noexcept {                   \
    return kedyn_physics::ROBOT::reference_idm(s, sd, sdd, p, g);                                       \
  }

// A robot whose oracle draws consistent states for given parameters.
#define KEDYN_BENCH_ROBOT_DRAWN(NAME, ROBOT, STATE, PARAMS)                 \
  struct NAME {                                                             \
    KEDYN_BENCH_ROBOT(ROBOT, STATE, PARAMS)                                 \
    static bool random(std::mt19937& rng, const RefParams& p, State& st) {  \
      return kedyn_physics::ROBOT::random_state(rng, p, st);                \
    }                                                                       \
  };

KEDYN_BENCH_ROBOT_DRAWN(FiveBar, five_bar, FiveBarState, FiveBarParams)
KEDYN_BENCH_ROBOT_DRAWN(RRR3, rrr3, RRR3State, RRR3Params)
KEDYN_BENCH_ROBOT_DRAWN(Delta, delta, DeltaState, DeltaParams)
KEDYN_BENCH_ROBOT_DRAWN(Orthoglide, orthoglide, OrthoglideState, OrthoglideParams)
// The Gough-Stewart oracle draws poses from its own defaults.
struct GoughStewart {
  KEDYN_BENCH_ROBOT(gough_stewart, GoughStewartState, GoughStewartParams)
  static bool random(std::mt19937& rng, const RefParams&, State& st) {
    return kedyn_physics::gough_stewart::random_state(rng, st);
  }
};

// The nacelle robots: one oracle (tests/physics/nacelle_model.hpp, Kane's
// equations in the pose coordinates with a 4x4 Eigen LU) for both, its
// description's defaults being each robot file's.
#define KEDYN_BENCH_NACELLE(NAME, ROBOT, DESC)                                                              \
  struct NAME {                                                                                             \
    static constexpr const char* name = #ROBOT;                                                            \
    static constexpr int na = kedyn::ROBOT::n_actuators;                                                   \
    using State = kedyn_physics::nacelle::State;                                                           \
    using RefParams = kedyn_physics::nacelle::DESC;                                                        \
    using KernelParams = kedyn::ROBOT::Params;                                                             \
    static_assert(kedyn::ROBOT::n_state == kedyn_physics::nacelle::n_state, "state size");                \
    static KernelParams kernel_params(const RefParams& p) { return kedyn_physics::ROBOT::kernel_params(p); } \
    KEDYN_BENCH_KERNELS(ROBOT)                                                                             \
    KEDYN_BENCH_NOINLINE static int reference(const double* s, const double* sd, const double* sdd,      \
                                              const RefParams& p, double* g) noexcept {                    \
      return kedyn_physics::nacelle::reference_idm(s, sd, sdd, p, g);                                      \
    }                                                                                                      \
    static bool random(std::mt19937& rng, const RefParams& p, State& st) {                                 \
      return kedyn_physics::nacelle::random_state(rng, p, st);                                             \
    }                                                                                                      \
  };
KEDYN_BENCH_NACELLE(H4, h4, H4Desc)
KEDYN_BENCH_NACELLE(Quattro, quattro, QuattroDesc)

// The planner path's inputs of a state: the platform's pose, twist and
// acceleration, its own entries of s, sd, sdd (they come last), or a point
// platform's E and its derivatives (the five-bar's oracle carries them).
struct PlannerInputs {
  std::vector<double> pose, twist, accel;
};
template <class R, class State>
PlannerInputs planner_inputs(const State& st) {
  PlannerInputs in;
  if constexpr (std::is_same<R, FiveBar>::value) {
    in.pose = {st.E.x(), st.E.y(), 0.0};
    in.twist = {st.Ed.x(), st.Ed.y(), 0.0};
    in.accel = {st.Edd.x(), st.Edd.y(), 0.0};
  } else {
    in.pose.assign(st.s.end() - R::n_pose, st.s.end());
    in.twist.assign(st.sd.end() - R::n_twist, st.sd.end());
    in.accel.assign(st.sdd.end() - R::n_twist, st.sdd.end());
  }
  return in;
}

// The states and parameters of one robot, built once.
template <class R>
struct Samples {
  std::vector<typename R::State> states;
  std::vector<PlannerInputs> planner;               // the same states as the planner sees them
  typename R::RefParams params{};                   // the oracle's defaults = the robot file's
  typename R::KernelParams kp = R::kernel_params(params);  // the same values, in the kernel's struct
  Samples() {
    std::mt19937 rng(seed);
    states.resize(n_states);
    for (auto& st : states) {
      if (!R::random(rng, params, st)) {
        std::fprintf(stderr, "bench_kernels: %s: no consistent random state\n", R::name);
        std::abort();
      }
      planner.push_back(planner_inputs<R>(st));
    }
  }
};
template <class R>
const Samples<R>& samples() {
  static const Samples<R> s;
  return s;
}

enum class Kind { kernel, baked, reference, encoders, planner };

// One evaluation of case (R, K) on state i of the cycle.
template <class R, Kind K>
inline int evaluate(const Samples<R>& S, int i, double* g) {
  const auto& st = S.states[i & (n_states - 1)];
  if constexpr (K == Kind::kernel) {
    return R::kernel(st.s.data(), st.sd.data(), st.sdd.data(), S.kp, g);
  } else if constexpr (K == Kind::baked) {
    return R::baked(st.s.data(), st.sd.data(), st.sdd.data(), g);
  } else if constexpr (K == Kind::reference) {
    return R::reference(st.s.data(), st.sd.data(), st.sdd.data(), S.params, g);
  } else if constexpr (K == Kind::planner) {
    const PlannerInputs& in = S.planner[i & (n_states - 1)];
    return R::planner(in.pose.data(), in.twist.data(), in.accel.data(), S.kp, g);
  } else {
    static_assert(std::is_same<R, FiveBar>::value, "encoders: five-bar only");
    double s[12], sd[12], sdd[12];
    kedyn_bench::five_bar_state_from_encoders(st.q, st.qd, st.qdd, {}, s, sd, sdd);
    return R::kernel(s, sd, sdd, S.kp, g);
  }
}

template <class R, Kind K>
void run_benchmark(benchmark::State& state) {
  const Samples<R>& S = samples<R>();
  double g[R::na];
  int i = 0;
  for (auto _ : state) {
    int status = evaluate<R, K>(S, i++, g);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(g);
  }
}

template <class R, Kind K>
void run_calls(int n) {
  const Samples<R>& S = samples<R>();
  double g[R::na];
  for (int i = 0; i < n; ++i) {
    int status = evaluate<R, K>(S, i, g);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(g);
  }
}

// ‖a − b‖∞ / ‖b‖∞ (b the reference), NaN → +inf.
template <int N>
double rel_dev(const double* a, const double* b) {
  double d = 0.0, n = 0.0;
  for (int k = 0; k < N; ++k) {
    const double e = std::abs(a[k] - b[k]);
    d = (e == e && d == d) ? std::max(d, e) : HUGE_VAL;
    n = std::max(n, std::abs(b[k]));
  }
  const double r = d / (n > 0.0 ? n : 1.0);
  return r == r ? r : HUGE_VAL;
}

// Every case of robot R against its reference on all states; aborts on a
// mismatch. Also checks that the run-time kernel's parameter values are the
// defaults of its Params (the robot file's, which --bake folds in).
template <class R>
double check_case(const Samples<R>& S, Kind k, const char* label) {
  double worst = 0.0;
  for (int i = 0; i < n_states; ++i) {
    double ref[R::na], g[R::na];
    int rs = R::reference(S.states[i].s.data(), S.states[i].sd.data(), S.states[i].sdd.data(), S.params, ref);
    int ks = -1;
    switch (k) {
      case Kind::kernel: ks = evaluate<R, Kind::kernel>(S, i, g); break;
      case Kind::baked: ks = evaluate<R, Kind::baked>(S, i, g); break;
      case Kind::reference: ks = evaluate<R, Kind::reference>(S, i, g); break;
      case Kind::encoders:
        if constexpr (std::is_same<R, FiveBar>::value) ks = evaluate<R, Kind::encoders>(S, i, g);
        break;
      case Kind::planner: ks = evaluate<R, Kind::planner>(S, i, g); break;
    }
    const double dev = rel_dev<R::na>(g, ref);
    if (rs != 0 || ks != 0 || !(dev <= tolerance)) {
      std::fprintf(stderr, "bench_kernels: %s/%s disagrees with the reference on state %d: status %d vs %d, rel dev %.3e\n",
                   R::name, label, i, ks, rs, dev);
      std::abort();
    }
    worst = std::max(worst, dev);
  }
  return worst;
}

template <class R>
void check_robot(bool verbose) {
  const Samples<R>& S = samples<R>();
  const typename R::KernelParams defaults{};
  if (std::memcmp(&defaults, &S.kp, sizeof defaults) != 0) {
    std::fprintf(stderr, "bench_kernels: %s: reference parameters differ from the robot file's defaults\n", R::name);
    std::abort();
  }
  const double dk = check_case(S, Kind::kernel, "kernel");
  const double db = check_case(S, Kind::baked, "baked");
  const double dp = check_case(S, Kind::planner, "planner");
  double de = -1.0;
  if constexpr (std::is_same<R, FiveBar>::value) de = check_case(S, Kind::encoders, "encoders");
  if (verbose) {
    std::fprintf(stderr, "[check] %-14s %d states: max rel dev vs reference: kernel %.2e, baked %.2e, planner %.2e",
                 R::name, n_states, dk, db, dp);
    if (de >= 0.0) std::fprintf(stderr, ", encoders %.2e", de);
    std::fprintf(stderr, "\n");
  }
}

struct Case {
  std::string name;
  void (*bench)(benchmark::State&);
  void (*calls)(int);
};

template <class R>
void add_robot(std::vector<Case>& c) {
  const std::string r = R::name;
  c.push_back({r + "/kernel", run_benchmark<R, Kind::kernel>, run_calls<R, Kind::kernel>});
  c.push_back({r + "/baked", run_benchmark<R, Kind::baked>, run_calls<R, Kind::baked>});
  c.push_back({r + "/reference", run_benchmark<R, Kind::reference>, run_calls<R, Kind::reference>});
  c.push_back({r + "/planner", run_benchmark<R, Kind::planner>, run_calls<R, Kind::planner>});
}

std::vector<Case> cases() {
  std::vector<Case> c;
  add_robot<FiveBar>(c);
  c.push_back({"five_bar/encoders", run_benchmark<FiveBar, Kind::encoders>, run_calls<FiveBar, Kind::encoders>});
  add_robot<RRR3>(c);
  add_robot<Delta>(c);
  add_robot<Orthoglide>(c);
  add_robot<GoughStewart>(c);
  add_robot<H4>(c);
  add_robot<Quattro>(c);
  return c;
}

void check_all(bool verbose) {
  check_robot<FiveBar>(verbose);
  check_robot<RRR3>(verbose);
  check_robot<Delta>(verbose);
  check_robot<Orthoglide>(verbose);
  check_robot<GoughStewart>(verbose);
  check_robot<H4>(verbose);
  check_robot<Quattro>(verbose);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<Case> all = cases();
  if (argc >= 2 && std::strcmp(argv[1], "--calls") == 0) {
    if (argc != 4) {
      std::fprintf(stderr, "usage: bench_kernels --calls CASE N\n");
      return 2;
    }
    const auto it = std::find_if(all.begin(), all.end(), [&](const Case& c) { return c.name == argv[2]; });
    const int n = std::atoi(argv[3]);
    if (it == all.end() || n < 0) {
      std::fprintf(stderr, "bench_kernels: unknown case %s (see --benchmark_list_tests=true)\n", argv[2]);
      return 2;
    }
    check_all(false);  // same start-up work for every N: cancels in Ir(2N) - Ir(N)
    it->calls(n);
    return 0;
  }
  bool listing = false;
  for (int k = 1; k < argc; ++k) listing = listing || std::strncmp(argv[k], "--benchmark_list_tests", 22) == 0;
  check_all(!listing);
  for (const Case& c : all) benchmark::RegisterBenchmark(c.name.c_str(), c.bench);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
