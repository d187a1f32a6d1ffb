// Timings of the generated kernels against the numeric reference of the
// same method (tests/physics), for every bundled robot, all on the same
// consistent states:
//   (a) ROBOT/kernel     kernel with run-time parameters (kedyn_ROBOT),
//   (b) ROBOT/baked      the --bake kernel (kedyn_ROBOT_baked),
//   (b') ROBOT/prepared  the run-time kernel's prepared overload: prepare()
//       once, when the states are built (outside every timed loop), then
//       idm(s, sd, sdd, prepared, gamma),
//   (c) ROBOT/reference  the hand-written fixed-size Eigen reference,
//   (d) ROBOT/planner    the planner path: from_pose (the platform's pose, twist
//       and acceleration to s, sd, sdd), then the kernel,
//   (e) ROBOT/encoders   the generated encoder path: from_joints (joint
//       readings q, q_dot, q_ddot to s, sd, sdd by Newton on the closures),
//       then the kernel,
//   (f) five_bar/encoders_hand  the five-bar's hand-written encoder path
//       (closed-form forward kinematics, bench/five_bar_encoders.hpp, then
//       the kernel), the baseline of (e),
//   (g) ROBOT/fdm_prepared  the prepared fdm, on the same states with the
//       efforts the prepared idm gives there (computed once, untimed).
// Per robot, 64 random consistent states are built once, before any timing,
// and cycled; cases (a)-(d), (b') and (f) read the same states, and the
// run-time kernel gets the reference's parameter values (which are the robot
// file's, the values --bake folds in). The 4-axis Delta (delta4) has no
// encoder case (its fourth joint reading, the motor angle, is not a direction
// of the state that encoder_ticks.hpp could read). At start-up every one of these cases is
// checked against the reference on all 64 states (relative deviation <= 1e-9,
// status ok), and (g) by its round trip fdm -> accelerations -> idm to the
// same efforts; the program aborts otherwise.
// Case (e) runs as a control loop does: along a closed platform motion sampled
// at 1 kHz (bench/encoder_ticks.hpp, 256 ticks), from_joints gets the encoder
// readings of tick k and, as its guess, the state it returned at tick k - 1
// (it writes its solution over the guess, as a controller keeps it), so
// Newton starts one tick (up to about 0.8 mm) away. At start-up one loop is
// checked: status ok and gamma equal to the kernel's on from_pose's state of
// the same tick (relative deviation <= 1e-9); it prints Newton's iterations.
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
#include <type_traits>
#include <utility>
#include <vector>

#include "delta4_baked_idm.hpp"
#include "delta4_kernel_access.hpp"
#include "delta_baked_idm.hpp"
#include "delta_idm.hpp"
#include "delta_model.hpp"
#include "encoder_ticks.hpp"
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
  static constexpr int ns = kedyn::ROBOT::n_state, nr = kedyn::ROBOT::n_rate;                          \
  static constexpr int max_iterations = kedyn::ROBOT::from_joints_max_iterations;                       \
  static_assert(kedyn::ROBOT::n_joints == kedyn::ROBOT::n_actuators, "one joint per actuator");       \
  static int from_pose(const double* pose, const double* twist, const double* accel, const KernelParams& p, \
                       double* s, double* sd, double* sdd) noexcept {                                   \
    return static_cast<int>(kedyn::ROBOT::from_pose(pose, twist, accel, p, s, sd, sdd));               \
  }                                                                                                     \
  static int from_joints(const double* q, const double* qd, const double* qdd, const KernelParams& p,  \
                         double* s, double* sd, double* sdd, int& iterations) noexcept {                \
    return static_cast<int>(kedyn::ROBOT::from_joints(q, qd, qdd, p, s, sd, sdd, iterations));         \
  }                                                                                                     \
  /* s holds the guess on entry and the solution on return */                                          \
  static int encoders(const double* q, const double* qd, const double* qdd, const KernelParams& p,     \
                      double* s, double* sd, double* sdd, double* g) noexcept {                         \
    const kedyn::ROBOT::Status st = kedyn::ROBOT::from_joints(q, qd, qdd, p, s, sd, sdd);               \
    if (st != kedyn::ROBOT::Status::ok) return static_cast<int>(st);                                    \
    return static_cast<int>(kedyn::ROBOT::idm(s, sd, sdd, p, g));                                       \
  }                                                                                                     \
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
  }                                                                                                     \
  using Prepared = kedyn::ROBOT::Prepared;                                                              \
  static Prepared prepare(const KernelParams& p) noexcept { return kedyn::ROBOT::prepare(p); }          \
  static int prepared(const double* s, const double* sd, const double* sdd, const Prepared& pr,         \
                      double* g) noexcept {                                                             \
    return static_cast<int>(kedyn::ROBOT::idm(s, sd, sdd, pr, g));                                      \
  }                                                                                                     \
  static constexpr int nx = kedyn::ROBOT::n_xdd;                                                        \
  static int fdm(const double* s, const double* sd, const double* g, const Prepared& pr,                \
                 double* xdd) noexcept {                                                                \
    return static_cast<int>(kedyn::ROBOT::fdm(s, sd, g, pr, xdd));                                      \
  }                                                                                                     \
  static int accelerations(const double* s, const double* sd, const double* xdd, const Prepared& pr,    \
                           double* sdd) noexcept {                                                      \
    return static_cast<int>(kedyn::ROBOT::accelerations(s, sd, xdd, pr, sdd));                          \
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

// The 4-axis Delta: its oracle (tests/physics/delta4_model.hpp, Kane's
// equations in the task coordinates (p, psi) with a 4x4 Eigen LU; it reads
// only the platform's entries of the arrays), wired as the nacelle robots'.
struct Delta4 {
  static constexpr const char* name = "delta4";
  static constexpr int na = kedyn::delta4::n_actuators;
  using State = kedyn_physics::delta4::State;
  using RefParams = kedyn_physics::delta4::Desc;
  using KernelParams = kedyn::delta4::Params;
  static_assert(kedyn::delta4::n_state == kedyn_physics::delta4::n_state, "state size");
  static KernelParams kernel_params(const RefParams& p) { return kedyn_physics::delta4::kernel_params(p); }
  KEDYN_BENCH_KERNELS(delta4)
  KEDYN_BENCH_NOINLINE static int reference(const double* s, const double* sd, const double* sdd,
                                            const RefParams& p, double* g) noexcept {
    return kedyn_physics::delta4::reference_idm(s, sd, sdd, p, g);
  }
  static bool random(std::mt19937& rng, const RefParams& p, State& st) {
    return kedyn_physics::delta4::random_state(rng, p, st);
  }
};

// Whether a robot has the encoder case (bench/encoder_ticks.hpp's motion and
// an encoder_spec below): every robot but delta4.
template <class R>
constexpr bool has_encoders = !std::is_same<R, Delta4>::value;

// The encoder path's robot data: from_pose's pose at the robot file's home:
// (the angles' zero: directions are the elements' x there, none of the files
// sets zero:), how the motion of encoder_ticks.hpp moves it, and each
// actuator's joint reading in gamma's order, with the joint axes of the robot
// files (robots/*.yaml).
struct EncoderSpec {
  kedyn_bench::MotionSpec motion;
  int n_joints;
  kedyn_bench::JointReading joints[6];
};
#define KEDYN_BENCH_REVOLUTE(ROBOT, E, ZX, ZY, ZZ) \
  kedyn_bench::JointReading{true, kedyn::ROBOT::layout::E##_x, kedyn::ROBOT::layout::E##_x_dot, {ZX, ZY, ZZ}}
#define KEDYN_BENCH_SLIDER(ROBOT, E) \
  kedyn_bench::JointReading{false, kedyn::ROBOT::layout::E##_d, kedyn::ROBOT::layout::E##_d_dot, {0, 0, 0}}
template <class R>
EncoderSpec encoder_spec();
template <>
EncoderSpec encoder_spec<FiveBar>() {  // home: p [0, 0.25, 0]; axes +z
  return {{3, {0, 0.25, 0}, true, {0, 0, 1}}, 2,
          {KEDYN_BENCH_REVOLUTE(five_bar, p1, 0, 0, 1), KEDYN_BENCH_REVOLUTE(five_bar, p2, 0, 0, 1)}};
}
template <>
EncoderSpec encoder_spec<RRR3>() {  // home: p 0, R identity; axes +z
  return {{12, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, true, {0, 0, 1}}, 3,
          {KEDYN_BENCH_REVOLUTE(rrr3, p1, 0, 0, 1), KEDYN_BENCH_REVOLUTE(rrr3, p2, 0, 0, 1),
           KEDYN_BENCH_REVOLUTE(rrr3, p3, 0, 0, 1)}};
}
template <>
EncoderSpec encoder_spec<Delta>() {  // home: p [0, 0, -0.45]
  return {{3, {0, 0, -0.45}, false, {0, 0, 1}}, 3,
          {KEDYN_BENCH_REVOLUTE(delta, p1, 0, 1, 0),
           KEDYN_BENCH_REVOLUTE(delta, p2, -0.866025403784439, -0.5, 0),
           KEDYN_BENCH_REVOLUTE(delta, p3, 0.866025403784439, -0.5, 0)}};
}
template <>
EncoderSpec encoder_spec<Orthoglide>() {  // home: p 0; slider travels
  return {{3, {0, 0, 0}, false, {0, 0, 1}}, 3,
          {KEDYN_BENCH_SLIDER(orthoglide, s1), KEDYN_BENCH_SLIDER(orthoglide, s2), KEDYN_BENCH_SLIDER(orthoglide, s3)}};
}
template <>
EncoderSpec encoder_spec<GoughStewart>() {  // home: p [0, 0, 0.7], R identity; strut lengths
  return {{12, {0, 0, 0.7, 1, 0, 0, 0, 1, 0, 0, 0, 1}, false, {0, 0, 1}}, 6,
          {KEDYN_BENCH_SLIDER(gough_stewart, s1), KEDYN_BENCH_SLIDER(gough_stewart, s2),
           KEDYN_BENCH_SLIDER(gough_stewart, s3), KEDYN_BENCH_SLIDER(gough_stewart, s4),
           KEDYN_BENCH_SLIDER(gough_stewart, s5), KEDYN_BENCH_SLIDER(gough_stewart, s6)}};
}
// The nacelle robots: home p [0, 0, -0.70], x at 45 degrees; nacelle axis +z.
#define KEDYN_BENCH_NACELLE_ENCODERS(NAME, ROBOT)                                                          \
  template <>                                                                                             \
  EncoderSpec encoder_spec<NAME>() {                                                                      \
    return {{6, {0, 0, -0.70, 0.707106781186548, 0.707106781186548, 0}, false, {0, 0, 1}}, 4,             \
            {KEDYN_BENCH_REVOLUTE(ROBOT, p1, 0, 1, 0), KEDYN_BENCH_REVOLUTE(ROBOT, p2, -1, 0, 0),          \
             KEDYN_BENCH_REVOLUTE(ROBOT, p3, 0, -1, 0), KEDYN_BENCH_REVOLUTE(ROBOT, p4, 1, 0, 0)}};        \
  }
KEDYN_BENCH_NACELLE_ENCODERS(H4, h4)
KEDYN_BENCH_NACELLE_ENCODERS(Quattro, quattro)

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

// One control tick of the encoder path: from_pose's state on the motion and
// the encoder readings of it.
struct Tick {
  std::vector<double> s, sd, sdd, q, qd, qdd;
};

// The states and parameters of one robot, built once.
template <class R>
struct Samples {
  std::vector<typename R::State> states;
  std::vector<PlannerInputs> planner;               // the same states as the planner sees them
  typename R::RefParams params{};                   // the oracle's defaults = the robot file's
  typename R::KernelParams kp = R::kernel_params(params);  // the same values, in the kernel's struct
  typename R::Prepared pr = R::prepare(kp);         // prepare() once, outside every timed loop
  std::vector<Tick> ticks;                          // the encoder path's control loop (empty without encoders)
  std::vector<std::vector<double>> gamma;           // the prepared idm's efforts on the states: the fdm's inputs
  Samples() {
    std::mt19937 rng(seed);
    states.resize(n_states);
    for (auto& st : states) {
      if (!R::random(rng, params, st)) {
        std::fprintf(stderr, "bench_kernels: %s: no consistent random state\n", R::name);
        std::abort();
      }
      planner.push_back(planner_inputs<R>(st));
      gamma.emplace_back(R::na);
      if (R::prepared(st.s.data(), st.sd.data(), st.sdd.data(), pr, gamma.back().data()) != 0) {
        std::fprintf(stderr, "bench_kernels: %s: the idm fails on a random state\n", R::name);
        std::abort();
      }
    }
    if constexpr (has_encoders<R>) build_ticks();
  }

 private:
  Tick state_of(const kedyn_bench::Motion& m, const char* what) const {
    Tick t{std::vector<double>(R::ns), std::vector<double>(R::nr), std::vector<double>(R::nr), {}, {}, {}};
    if (R::from_pose(m.pose.data(), m.twist.data(), m.accel.data(), kp, t.s.data(), t.sd.data(), t.sdd.data()) != 0) {
      std::fprintf(stderr, "bench_kernels: %s: from_pose fails at %s\n", R::name, what);
      std::abort();
    }
    return t;
  }
  void build_ticks() {
    const EncoderSpec spec = encoder_spec<R>();
    if (spec.motion.n_pose != R::n_pose || spec.n_joints != R::na) {
      std::fprintf(stderr, "bench_kernels: %s: encoder spec does not fit the kernel\n", R::name);
      std::abort();
    }
    const std::vector<double> rest(R::n_twist, 0.0);
    const Tick home = state_of({{spec.motion.home, spec.motion.home + R::n_pose}, rest, rest}, "home");
    for (int k = 0; k < kedyn_bench::n_ticks; ++k) {
      Tick t = state_of(kedyn_bench::motion_at(spec.motion, k * kedyn_bench::tick_s), "a tick");
      t.q.resize(R::na), t.qd.resize(R::na), t.qdd.resize(R::na);
      kedyn_bench::read_joints(spec.joints, spec.n_joints, home.s.data(), t.s.data(), t.sd.data(), t.sdd.data(), t.q.data(),
                               t.qd.data(), t.qdd.data());
      ticks.push_back(std::move(t));
    }
  }
};
template <class R>
const Samples<R>& samples() {
  static const Samples<R> s;
  return s;
}

enum class Kind { kernel, baked, prepared, reference, encoders_hand, planner, encoders, fdm };

// The outputs a case writes: gamma, or the fdm's xdd.
template <class R>
constexpr int n_out = R::na > R::nx ? R::na : R::nx;

// The encoder path's state between calls, as a controller keeps it: the
// state from_joints returned at the previous tick, its next guess. It starts
// at the last tick's state, the one before tick 0 on the closed motion (zeros
// for a robot without the encoder case, which never reads it).
template <class R>
struct Warm {
  double s[R::ns] = {}, sd[R::nr] = {}, sdd[R::nr] = {};
  explicit Warm(const Samples<R>& S) {
    if (S.ticks.empty()) return;
    const Tick& last = S.ticks.back();
    std::copy(last.s.begin(), last.s.end(), s);
    std::copy(last.sd.begin(), last.sd.end(), sd);
    std::copy(last.sdd.begin(), last.sdd.end(), sdd);
  }
};

// One evaluation of case (R, K) on state i of the cycle (tick i for the
// encoder path, which also reads and updates w); g gets gamma, or xdd (fdm,
// with the efforts the idm gives on the state).
template <class R, Kind K>
inline int evaluate(const Samples<R>& S, int i, Warm<R>& w, double* g) {
  const auto& st = S.states[i & (n_states - 1)];
  if constexpr (K == Kind::kernel) {
    return R::kernel(st.s.data(), st.sd.data(), st.sdd.data(), S.kp, g);
  } else if constexpr (K == Kind::baked) {
    return R::baked(st.s.data(), st.sd.data(), st.sdd.data(), g);
  } else if constexpr (K == Kind::prepared) {
    return R::prepared(st.s.data(), st.sd.data(), st.sdd.data(), S.pr, g);
  } else if constexpr (K == Kind::reference) {
    return R::reference(st.s.data(), st.sd.data(), st.sdd.data(), S.params, g);
  } else if constexpr (K == Kind::planner) {
    const PlannerInputs& in = S.planner[i & (n_states - 1)];
    return R::planner(in.pose.data(), in.twist.data(), in.accel.data(), S.kp, g);
  } else if constexpr (K == Kind::fdm) {
    return R::fdm(st.s.data(), st.sd.data(), S.gamma[i & (n_states - 1)].data(), S.pr, g);
  } else if constexpr (K == Kind::encoders) {
    const Tick& t = S.ticks[i & (kedyn_bench::n_ticks - 1)];
    return R::encoders(t.q.data(), t.qd.data(), t.qdd.data(), S.kp, w.s, w.sd, w.sdd, g);
  } else {
    static_assert(std::is_same<R, FiveBar>::value, "encoders_hand: five-bar only");
    double s[12], sd[12], sdd[12];
    kedyn_bench::five_bar_state_from_encoders(st.q, st.qd, st.qdd, {}, s, sd, sdd);
    return R::kernel(s, sd, sdd, S.kp, g);
  }
}

template <class R, Kind K>
void run_benchmark(benchmark::State& state) {
  const Samples<R>& S = samples<R>();
  Warm<R> w(S);
  double g[n_out<R>];
  int i = 0;
  for (auto _ : state) {
    int status = evaluate<R, K>(S, i++, w, g);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(g);
  }
}

template <class R, Kind K>
void run_calls(int n) {
  const Samples<R>& S = samples<R>();
  Warm<R> w(S);
  double g[n_out<R>];
  for (int i = 0; i < n; ++i) {
    int status = evaluate<R, K>(S, i, w, g);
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
template <class R, Kind K>
double check_case(const Samples<R>& S, const char* label) {
  static_assert(K != Kind::encoders && K != Kind::fdm, "the encoder path: check_encoders; the fdm: check_fdm");
  Warm<R> unused(S);
  double worst = 0.0;
  for (int i = 0; i < n_states; ++i) {
    double ref[R::na], g[R::na];
    int rs = R::reference(S.states[i].s.data(), S.states[i].sd.data(), S.states[i].sdd.data(), S.params, ref);
    int ks = evaluate<R, K>(S, i, unused, g);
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

// The fdm on every state: fdm -> accelerations -> idm returns the efforts it was given.
template <class R>
double check_fdm(const Samples<R>& S) {
  Warm<R> unused(S);
  double worst = 0.0;
  for (int i = 0; i < n_states; ++i) {
    double xdd[R::nx], sdd[R::nr], g[R::na];
    const int fs = evaluate<R, Kind::fdm>(S, i, unused, xdd);
    const int as = R::accelerations(S.states[i].s.data(), S.states[i].sd.data(), xdd, S.pr, sdd);
    const int is = R::prepared(S.states[i].s.data(), S.states[i].sd.data(), sdd, S.pr, g);
    const double dev = rel_dev<R::na>(g, S.gamma[i].data());
    if (fs != 0 || as != 0 || is != 0 || !(dev <= tolerance)) {
      std::fprintf(stderr, "bench_kernels: %s/fdm_prepared: its round trip fails on state %d: status %d %d %d, rel dev %.3e\n",
                   R::name, i, fs, as, is, dev);
      std::abort();
    }
    worst = std::max(worst, dev);
  }
  return worst;
}

// The encoder path over one loop of the motion, warm-started as it is timed:
// its gamma against the kernel's on from_pose's state of the same tick, and
// Newton's iterations (counted on a copy of the same guess).
struct EncoderCheck {
  double worst = 0.0;
  int it_min = 1 << 30, it_max = 0, it_sum = 0;
};
template <class R>
EncoderCheck check_encoders(const Samples<R>& S) {
  EncoderCheck c;
  Warm<R> w(S);
  for (int i = 0; i < kedyn_bench::n_ticks; ++i) {
    const Tick& t = S.ticks[i];
    Warm<R> copy = w;
    int it = -1;
    R::from_joints(t.q.data(), t.qd.data(), t.qdd.data(), S.kp, copy.s, copy.sd, copy.sdd, it);
    double ref[R::na], g[R::na];
    const int rs = R::kernel(t.s.data(), t.sd.data(), t.sdd.data(), S.kp, ref);
    const int es = evaluate<R, Kind::encoders>(S, i, w, g);
    const double dev = rel_dev<R::na>(g, ref);
    if (rs != 0 || es != 0 || !(dev <= tolerance)) {
      std::fprintf(stderr, "bench_kernels: %s/encoders disagrees with the kernel on tick %d: status %d vs %d, rel dev %.3e\n",
                   R::name, i, es, rs, dev);
      std::abort();
    }
    c.worst = std::max(c.worst, dev);
    c.it_min = std::min(c.it_min, it), c.it_max = std::max(c.it_max, it), c.it_sum += it;
  }
  return c;
}

template <class R>
void check_robot(bool verbose) {
  const Samples<R>& S = samples<R>();
  const typename R::KernelParams defaults{};
  if (std::memcmp(&defaults, &S.kp, sizeof defaults) != 0) {
    std::fprintf(stderr, "bench_kernels: %s: reference parameters differ from the robot file's defaults\n", R::name);
    std::abort();
  }
  const double dk = check_case<R, Kind::kernel>(S, "kernel");
  const double db = check_case<R, Kind::baked>(S, "baked");
  const double dq = check_case<R, Kind::prepared>(S, "prepared");
  const double dp = check_case<R, Kind::planner>(S, "planner");
  const double df = check_fdm(S);
  double dh = -1.0;
  if constexpr (std::is_same<R, FiveBar>::value) dh = check_case<R, Kind::encoders_hand>(S, "encoders_hand");
  EncoderCheck e;
  if constexpr (has_encoders<R>) e = check_encoders(S);
  if (verbose) {
    std::fprintf(stderr,
                 "[check] %-14s %d states: max rel dev vs reference: kernel %.2e, baked %.2e, prepared %.2e, planner %.2e; "
                 "fdm round trip %.2e",
                 R::name, n_states, dk, db, dq, dp, df);
    if (dh >= 0.0) std::fprintf(stderr, ", encoders_hand %.2e", dh);
    std::fprintf(stderr, "\n");
    if (has_encoders<R>)
      std::fprintf(stderr, "[check] %-14s %d ticks: encoders vs kernel max rel dev %.2e, Newton iterations per tick "
                   "min %d, mean %.2f, max %d (of %d)\n",
                   R::name, kedyn_bench::n_ticks, e.worst, e.it_min, double(e.it_sum) / kedyn_bench::n_ticks, e.it_max,
                   R::max_iterations);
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
  c.push_back({r + "/prepared", run_benchmark<R, Kind::prepared>, run_calls<R, Kind::prepared>});
  c.push_back({r + "/reference", run_benchmark<R, Kind::reference>, run_calls<R, Kind::reference>});
  c.push_back({r + "/planner", run_benchmark<R, Kind::planner>, run_calls<R, Kind::planner>});
  if constexpr (has_encoders<R>)
    c.push_back({r + "/encoders", run_benchmark<R, Kind::encoders>, run_calls<R, Kind::encoders>});
  c.push_back({r + "/fdm_prepared", run_benchmark<R, Kind::fdm>, run_calls<R, Kind::fdm>});
}

std::vector<Case> cases() {
  std::vector<Case> c;
  add_robot<FiveBar>(c);
  c.push_back({"five_bar/encoders_hand", run_benchmark<FiveBar, Kind::encoders_hand>,
               run_calls<FiveBar, Kind::encoders_hand>});
  add_robot<RRR3>(c);
  add_robot<Delta>(c);
  add_robot<Orthoglide>(c);
  add_robot<GoughStewart>(c);
  add_robot<H4>(c);
  add_robot<Quattro>(c);
  add_robot<Delta4>(c);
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
  check_robot<Delta4>(verbose);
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
