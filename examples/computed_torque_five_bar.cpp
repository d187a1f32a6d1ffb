// Computed-torque control of the planar five-bar with kedyn's generated kernel,
// fed by the motors' encoders.
//
// The end-effector E follows a circle in task space. Each control period the
// controller
//   1. reads the two motor encoders: the joint angles q (each proximal link's
//      direction x about +z, from its direction at the robot file's home
//      pose) and their rates q_dot;
//   2. turns the task-space reference (E_ref, v_ref, a_ref) into joint space,
//      q_ref, q_dot_ref, q_ddot_ref (from_pose of the reference, then the
//      same reading as the encoders'), and asks for the joint acceleration
//        q_ddot_cmd = q_ddot_ref + Kd (q_dot_ref - q_dot) + Kp (q_ref - q);
//   3. turns the joint readings into the state of every element,
//        (s, sd, sdd) = from_joints(q, q_dot, q_ddot_cmd),
//      warm-started from the state it returned the period before (Newton on
//      the closures, a few iterations), and those into motor torques,
//      gamma = idm(s, sd, sdd).
// Step 3 is the two kernel calls, and only they are timed.
//
// The "robot" is a simulation by the same kernel's forward dynamics: fdm gives
// E's acceleration under the torques, accelerations() the element
// accelerations, and RK4 integrates (s, sd) with several substeps per control
// period. The encoders are simulated from that state by the definition of the
// joint angle (atan2: it is the sensor, not the controller). The simulated
// robot has its own parameters: by default it carries a 50 % heavier payload
// and 20 % more friction than the controller's model. Nothing is
// renormalised: the residual of check_state at the end shows how far the
// integrated state drifted from a consistent one. The tracking error is E's,
// measured on the simulated robot's links (the controller never sees it).
//
// Exit status: 0 success, 1 the controller failed (a kernel reported a
// singularity or no convergence, or the RMS tracking error exceeded its
// bound), 2 bad usage.
#include "five_bar_idm.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

namespace kb = kedyn::five_bar;
namespace lay = kedyn::five_bar::layout;

using State = std::array<double, kb::n_state>;  // s: x of p1, a1, p2, a2
using Rates = std::array<double, kb::n_rate>;   // sd or sdd, same layout

constexpr double kPi = 3.14159265358979323846;

// Base points of the legs and the home pose of E, whose link directions are
// the encoders' zeros (literals of robots/five_bar.yaml, not parameters).
constexpr double kBase[2][2] = {{-0.10, 0.0}, {0.10, 0.0}};
constexpr double kHome[kb::n_pose] = {0.0, 0.25, 0.0};

// Settings of the run. Geometry and gains are fixed; see --help for the rest.
struct Settings {
  double duration = 5.0;   // s
  double period = 1e-3;    // control period, s
  int substeps = 10;       // plant RK4 steps per control period
  bool mismatch = true;    // plant parameters differ from the controller's
  // Reference: circle about (cx, cy), 1 revolution per second, reached from
  // rest by a quintic ramp of the angular speed.
  double cx = 0.0, cy = 0.25, radius = 0.03;  // m
  double rev_per_s = 1.0;
  double ramp = 0.25;  // s
  // Joint-space PD: critically damped, natural frequency 10 Hz.
  double bandwidth_hz = 10.0;
  // A healthy controller tracks to a few hundredths of a millimetre; 1 mm RMS
  // means it is broken.
  double rms_bound_mm = 1.0;
};

const char* status_name(kb::Status st) {
  switch (st) {
    case kb::Status::ok: return "ok";
    case kb::Status::leg_singular: return "leg_singular";
    case kb::Status::platform_singular: return "platform_singular";
    case kb::Status::not_converged: return "not_converged";
    case kb::Status::unreachable: return "unreachable";
    case kb::Status::invalid_input: return "invalid_input";
  }
  return "unknown";
}

// ---------------------------------------------------------------------------
// Reference trajectory of E
// ---------------------------------------------------------------------------
struct TaskReference {
  double E[2], v[2], a[2];  // position, velocity, acceleration (m, m/s, m/s^2)
};

// The reference as from_pose's inputs (pose, twist, accel of E; planar: z = 0).
struct PoseInputs {
  double pose[kb::n_pose], twist[kb::n_twist], accel[kb::n_twist];
};
PoseInputs pose_inputs(const TaskReference& r) {
  return {{r.E[0], r.E[1], 0.0}, {r.v[0], r.v[1], 0.0}, {r.a[0], r.a[1], 0.0}};
}

// Phase th(t): its rate rises from 0 to w by the quintic smoothstep
// h(u) = 10u^3 - 15u^4 + 6u^5 over the ramp (u = t/T), so E starts at rest
// with zero acceleration and the jerk stays finite.
TaskReference circle_reference(const Settings& cfg, double t) {
  const double w = 2.0 * kPi * cfg.rev_per_s, T = cfg.ramp;
  double th, thd, thdd;
  if (t < T) {
    const double u = t / T, u2 = u * u, u3 = u2 * u;
    th = w * T * u2 * u2 * (2.5 - 3.0 * u + u2);       // w T * integral of h
    thd = w * u3 * (10.0 - 15.0 * u + 6.0 * u2);        // w h(u)
    thdd = w / T * 30.0 * u2 * (1.0 - 2.0 * u + u2);    // w h'(u) / T
  } else {
    th = w * (0.5 * T + (t - T));
    thd = w;
    thdd = 0.0;
  }
  const double c = std::cos(th), s = std::sin(th), r = cfg.radius;
  TaskReference ref;
  ref.E[0] = cfg.cx + r * c;
  ref.E[1] = cfg.cy + r * s;
  ref.v[0] = -r * thd * s;
  ref.v[1] = r * thd * c;
  ref.a[0] = -r * thdd * s - r * thd * thd * c;
  ref.a[1] = r * thdd * c - r * thd * thd * s;
  return ref;
}

// ---------------------------------------------------------------------------
// Inverse kinematics at rest (only to place the robot at the start point)
// ---------------------------------------------------------------------------
// Leg i reaches E with its elbow on the outside: leg 1's elbow on the left
// of the line from its base to E, leg 2's on the right. False if out of reach.
bool state_at(const double E[2], const kb::Params& p, State& s) {
  const double side[2] = {+1.0, -1.0};
  for (int i = 0; i < 2; ++i) {
    const double dx = E[0] - kBase[i][0], dy = E[1] - kBase[i][1];
    const double r = std::sqrt(dx * dx + dy * dy);
    if (!(r < p.lp + p.la) || !(r > std::fabs(p.la - p.lp))) return false;
    const double a = (p.lp * p.lp - p.la * p.la + r * r) / (2.0 * r);  // along base -> E
    const double h = std::sqrt(std::max(p.lp * p.lp - a * a, 0.0));    // across it
    const double ux = dx / r, uy = dy / r;
    // elbow A = base + a u + side h (z x u)
    const double ax = a * ux - side[i] * h * uy, ay = a * uy + side[i] * h * ux;
    const double bx = dx - ax, by = dy - ay;  // A -> E
    const int op = i == 0 ? lay::p1_x : lay::p2_x, oa = i == 0 ? lay::a1_x : lay::a2_x;
    s[op] = ax / p.lp;
    s[op + 1] = ay / p.lp;
    s[op + 2] = 0.0;
    s[oa] = bx / p.la;
    s[oa + 1] = by / p.la;
    s[oa + 2] = 0.0;
  }
  return true;
}

// The encoders: each motor's angle q (p_i.x about +z, from p_i.x at home),
// q_dot and q_ddot, read off a state by their definition. For x = (cos q,
// sin q) turned by q from the zero direction x0: with y = z x x,
// q_dot = y . x_dot, q_ddot = y . x_ddot. sdd may be null (no q_ddot).
struct Joints {
  double q[kb::n_joints], qd[kb::n_joints], qdd[kb::n_joints];
};
constexpr int kMotor[kb::n_joints] = {lay::p1_x, lay::p2_x};  // gamma's order; rates share the offsets

void read_encoders(const double* zero_s, const double* s, const double* sd, const double* sdd, Joints& j) {
  for (int i = 0; i < kb::n_joints; ++i) {
    const int o = kMotor[i];
    const double* x = s + o;
    const double* x0 = zero_s + o;
    j.q[i] = std::atan2(x0[0] * x[1] - x0[1] * x[0], x0[0] * x[0] + x0[1] * x[1]);
    const double y[2] = {-x[1], x[0]};
    j.qd[i] = y[0] * sd[o] + y[1] * sd[o + 1];
    j.qdd[i] = sdd ? y[0] * sdd[o] + y[1] * sdd[o + 1] : 0.0;
  }
}

// E and its velocity from leg 1's kinematic elements.
void measure_end_effector(const double* s, const double* sd, const kb::Params& p, double E[2], double v[2]) {
  for (int k = 0; k < 2; ++k) {
    E[k] = kBase[0][k] + p.lp * s[lay::p1_x + k] + p.la * s[lay::a1_x + k];
    v[k] = p.lp * sd[lay::p1_x_dot + k] + p.la * sd[lay::a1_x_dot + k];
  }
}

// ---------------------------------------------------------------------------
// Plant: the five-bar simulated by its forward dynamics
// ---------------------------------------------------------------------------
class Plant {
 public:
  Plant(const kb::Params& p, int substeps, const State& s0, const Rates& sd0)
      : p_(p), substeps_(substeps), s_(s0), sd_(sd0) {}

  // Integrates over dt with the torques gamma held (zero-order hold).
  // Returns the first non-ok status of the plant's kernels, if any.
  kb::Status step(const double gamma[kb::n_actuators], double dt) {
    const double h = dt / substeps_;
    for (int i = 0; i < substeps_; ++i) {
      const kb::Status st = rk4(gamma, h);
      if (st != kb::Status::ok) return st;
    }
    return kb::Status::ok;
  }

  const double* s() const { return s_.data(); }
  const double* sd() const { return sd_.data(); }
  const kb::Params& params() const { return p_; }

 private:
  // d/dt (s, sd) = (sd, sdd), sdd = accelerations(s, sd, fdm(s, sd, gamma)).
  kb::Status rates(const State& s, const Rates& sd, const double* gamma, Rates& sdd) const {
    double xdd[kb::n_xdd];
    const kb::Status st = kb::fdm(s.data(), sd.data(), gamma, p_, xdd);
    if (st != kb::Status::ok) return st;
    return kb::accelerations(s.data(), sd.data(), xdd, p_, sdd.data());
  }

  kb::Status rk4(const double* gamma, double h) {
    State s2, s3, s4;
    Rates sd2, sd3, sd4, a1, a2, a3, a4;
    kb::Status st = rates(s_, sd_, gamma, a1);
    for (int j = 0; j < kb::n_state; ++j) {
      s2[j] = s_[j] + 0.5 * h * sd_[j];
      sd2[j] = sd_[j] + 0.5 * h * a1[j];
    }
    if (st == kb::Status::ok) st = rates(s2, sd2, gamma, a2);
    for (int j = 0; j < kb::n_state; ++j) {
      s3[j] = s_[j] + 0.5 * h * sd2[j];
      sd3[j] = sd_[j] + 0.5 * h * a2[j];
    }
    if (st == kb::Status::ok) st = rates(s3, sd3, gamma, a3);
    for (int j = 0; j < kb::n_state; ++j) {
      s4[j] = s_[j] + h * sd3[j];
      sd4[j] = sd_[j] + h * a3[j];
    }
    if (st == kb::Status::ok) st = rates(s4, sd4, gamma, a4);
    if (st != kb::Status::ok) return st;
    for (int j = 0; j < kb::n_state; ++j) {
      s_[j] += h / 6.0 * (sd_[j] + 2.0 * sd2[j] + 2.0 * sd3[j] + sd4[j]);
      sd_[j] += h / 6.0 * (a1[j] + 2.0 * a2[j] + 2.0 * a3[j] + a4[j]);
    }
    return kb::Status::ok;
  }

  kb::Params p_;
  int substeps_;
  State s_;
  Rates sd_;
};

// ---------------------------------------------------------------------------
// Command line
// ---------------------------------------------------------------------------
void usage(std::FILE* out, const char* argv0) {
  std::fprintf(out,
               "usage: %s [--duration SECONDS] [--period SECONDS] [--substeps N] [--no-mismatch]\n"
               "Computed-torque control of the five-bar (kedyn kernel, fed by the motor encoders)\n"
               "along a circle of E.\n"
               "  --duration SECONDS  simulated time, more than the 0.25 s ramp (default 5)\n"
               "  --period SECONDS    control period (default 0.001, i.e. 1 kHz)\n"
               "  --substeps N        plant RK4 steps per control period (default 10)\n"
               "  --no-mismatch       simulate the robot with the controller's own parameters\n"
               "                      (default: payload mE +50 %%, friction fv, fc, fp +20 %%)\n"
               "  --help              this text\n"
               "Exit status: 0 success, 1 controller failure (singular state, no convergence,\n"
               "or RMS tracking error above 1 mm), 2 bad usage.\n",
               argv0);
}

bool parse_double(const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(out);
}

// Returns -1 to go on, else the exit status.
int parse(int argc, char** argv, Settings& cfg) {
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    const bool has_value = i + 1 < argc;
    double value = 0.0;
    if (std::strcmp(a, "--help") == 0 || std::strcmp(a, "-h") == 0) {
      usage(stdout, argv[0]);
      return 0;
    } else if (std::strcmp(a, "--no-mismatch") == 0) {
      cfg.mismatch = false;
    } else if (std::strcmp(a, "--duration") == 0 && has_value && parse_double(argv[++i], value)) {
      cfg.duration = value;
    } else if (std::strcmp(a, "--period") == 0 && has_value && parse_double(argv[++i], value)) {
      cfg.period = value;
    } else if (std::strcmp(a, "--substeps") == 0 && has_value && parse_double(argv[++i], value) &&
               value == std::floor(value) && value >= 1 && value <= 1000) {
      cfg.substeps = static_cast<int>(value);
    } else {
      std::fprintf(stderr, "%s: bad argument '%s'\n", argv[0], a);
      usage(stderr, argv[0]);
      return 2;
    }
  }
  if (!(cfg.period > 0.0 && cfg.period <= 0.01)) {
    std::fprintf(stderr, "%s: --period must be in (0, 0.01] s\n", argv[0]);
    return 2;
  }
  if (!(cfg.duration > cfg.ramp && cfg.duration / cfg.period <= 1e8)) {
    std::fprintf(stderr, "%s: --duration must exceed the %g s ramp (and span at most 1e8 periods)\n", argv[0],
                 cfg.ramp);
    return 2;
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  Settings cfg;
  if (const int rc = parse(argc, argv, cfg); rc >= 0) return rc;

  // The controller's model: the robot file's nominal parameters.
  const kb::Params model{};
  // The simulated robot.
  kb::Params real = model;
  if (cfg.mismatch) {
    real.mE *= 1.5;
    real.fv *= 1.2;
    real.fc *= 1.2;
    real.fp *= 1.2;
  }

  const double wn = 2.0 * kPi * cfg.bandwidth_hz;
  const double kp = wn * wn, kd = 2.0 * wn;  // critically damped error dynamics

  // Start at rest on the circle, where the reference starts.
  State s0{};
  const Rates sd0{};
  const TaskReference start = circle_reference(cfg, 0.0);
  if (!state_at(start.E, real, s0)) {
    std::fprintf(stderr, "start point out of reach\n");
    return 1;
  }
  Plant plant(real, cfg.substeps, s0, sd0);

  // The encoders' zeros: the link directions at home. The controller's
  // state (s, sd, sdd), from_joints' guess of the next period, starts at the
  // reference's start point.
  State s_home{}, s_ctl{};
  Rates sd_ctl{}, sdd_ctl{}, rest{};
  const PoseInputs start_in = pose_inputs(start);
  if (kb::from_pose(kHome, rest.data(), rest.data(), model, s_home.data(), sd_ctl.data(), sdd_ctl.data()) !=
          kb::Status::ok ||
      kb::from_pose(start_in.pose, start_in.twist, start_in.accel, model, s_ctl.data(), sd_ctl.data(),
                    sdd_ctl.data()) != kb::Status::ok) {
    std::fprintf(stderr, "home or start point out of reach\n");
    return 1;
  }

  const long steps = std::lround(cfg.duration / cfg.period);
  std::vector<std::int64_t> latency_ns;
  latency_ns.reserve(static_cast<std::size_t>(steps));

  std::printf("kedyn computed-torque example: five-bar, E on a circle r = %.0f mm about (%.3f, %.3f) m, %.3g rev/s\n",
              cfg.radius * 1e3, cfg.cx, cfg.cy, cfg.rev_per_s);
  std::printf("controller: %.0f Hz, encoders, joint-space PD %.0f Hz critically damped (Kp = %.1f 1/s^2, "
              "Kd = %.2f 1/s), nominal model\n",
              1.0 / cfg.period, cfg.bandwidth_hz, kp, kd);
  std::printf("plant:      RK4, %d substeps (%.0f Hz), %s\n", cfg.substeps, cfg.substeps / cfg.period,
              cfg.mismatch ? "mismatch: payload mE +50 %, friction fv fc fp +20 %" : "no mismatch");
  std::printf("run:        %.3f s, %ld control steps, quintic start-up ramp %.2f s\n", cfg.duration, steps, cfg.ramp);

  // ---- control loop: no heap allocation from here on ----------------------
  using clock = std::chrono::steady_clock;
  double err_sq = 0.0, err_max = 0.0, gamma_max[kb::n_actuators] = {0.0, 0.0};
  long err_n = 0, iterations_sum = 0;
  int iterations_max = 0;
  const char* failure = nullptr;
  kb::Status failure_status = kb::Status::ok;
  double failure_t = 0.0;
  long done = 0;
  for (long k = 0; k < steps; ++k) {
    const double t = k * cfg.period;
    const double* s = plant.s();
    const double* sd = plant.sd();

    // 1. read the encoders (q, q_dot; q_ddot is the controller's to choose)
    Joints enc;
    read_encoders(s_home.data(), s, sd, nullptr, enc);
    if (!std::isfinite(enc.q[0]) || !std::isfinite(enc.q[1]) || !std::isfinite(enc.qd[0]) ||
        !std::isfinite(enc.qd[1])) {
      failure = "measured joint state is not finite";
      failure_t = t;
      break;
    }
    // E on the simulated robot, for the tracking error only
    double E[2], v[2];
    measure_end_effector(s, sd, model, E, v);
    const TaskReference ref = circle_reference(cfg, t);
    if (t >= cfg.ramp) {
      const double e2 = (ref.E[0] - E[0]) * (ref.E[0] - E[0]) + (ref.E[1] - E[1]) * (ref.E[1] - E[1]);
      err_sq += e2;
      err_max = std::max(err_max, std::sqrt(e2));
      ++err_n;
    }

    // 2. the reference in joint space, and the joint-space computed-torque law
    const PoseInputs ref_in = pose_inputs(ref);
    State s_ref;
    Rates sd_ref, sdd_ref;
    kb::Status st = kb::from_pose(ref_in.pose, ref_in.twist, ref_in.accel, model, s_ref.data(), sd_ref.data(),
                                  sdd_ref.data());
    if (st != kb::Status::ok) {
      failure = "the reference's from_pose";
      failure_status = st;
      failure_t = t;
      break;
    }
    Joints jref;
    read_encoders(s_home.data(), s_ref.data(), sd_ref.data(), sdd_ref.data(), jref);
    double qdd_cmd[kb::n_joints];
    for (int j = 0; j < kb::n_joints; ++j)
      qdd_cmd[j] = jref.qdd[j] + kd * (jref.qd[j] - enc.qd[j]) + kp * (jref.q[j] - enc.q[j]);

    // 3. kernels: element states from the joints (s_ctl: last period's state
    //    in, this period's out), then torques
    double gamma[kb::n_actuators];
    int iterations = 0;
    const clock::time_point t0 = clock::now();
    st = kb::from_joints(enc.q, enc.qd, qdd_cmd, model, s_ctl.data(), sd_ctl.data(), sdd_ctl.data(), iterations);
    if (st == kb::Status::ok) st = kb::idm(s_ctl.data(), sd_ctl.data(), sdd_ctl.data(), model, gamma);
    const clock::time_point t1 = clock::now();
    latency_ns.push_back(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
    iterations_sum += iterations;
    iterations_max = std::max(iterations_max, iterations);
    if (st != kb::Status::ok) {
      // A real drive would brake here; the simulation just stops.
      failure = "the controller's kernel";
      failure_status = st;
      failure_t = t;
      break;
    }
    for (int j = 0; j < kb::n_actuators; ++j) gamma_max[j] = std::max(gamma_max[j], std::fabs(gamma[j]));

    // 4. apply the torques for one period
    st = plant.step(gamma, cfg.period);
    ++done;
    if (st != kb::Status::ok) {
      failure = "the simulated robot's kernel";
      failure_status = st;
      failure_t = t;
      break;
    }
  }
  // ---- end of control loop --------------------------------------------------

  if (failure) {
    std::printf("FAIL: stopped at t = %.4f s after %ld control steps: %s", failure_t, done, failure);
    if (failure_status != kb::Status::ok) std::printf(" returned %s", status_name(failure_status));
    std::printf("; motors switched off (gamma = 0)\n");
    return 1;
  }

  const double rms_mm = err_n > 0 ? std::sqrt(err_sq / err_n) * 1e3 : 0.0;
  std::printf("tracking error (t >= %.2f s, %ld samples): RMS %.4f mm, max %.4f mm\n", cfg.ramp, err_n, rms_mm,
              err_max * 1e3);
  std::printf("max |torque|: p1.tau %.4f N m, p2.tau %.4f N m\n", gamma_max[0], gamma_max[1]);

  double residual[kb::n_residuals];
  kb::check_state(plant.s(), plant.sd(), plant.params(), residual);
  double res_max = 0.0;
  int res_at = 0;
  for (int j = 0; j < kb::n_residuals; ++j)
    if (std::fabs(residual[j]) > res_max) res_max = std::fabs(residual[j]), res_at = j;
  std::printf("final state, not renormalised: max |check_state residual| = %.2e (entry %d)\n", res_max, res_at);

  std::sort(latency_ns.begin(), latency_ns.end());
  const std::size_t n = latency_ns.size();
  const std::size_t p99 = std::min(n - 1, static_cast<std::size_t>(std::ceil(0.99 * n)) - 1);
  std::printf("from_joints: Newton iterations per control step, warm-started from the last one: mean %.2f, "
              "max %d (of %d)\n",
              double(iterations_sum) / double(n), iterations_max, kb::from_joints_max_iterations);
  std::printf("kernel latency per control step (from_joints + idm), %zu steps: median %lld ns, p99 %lld ns, "
              "max %lld ns\n",
              n, static_cast<long long>(latency_ns[n / 2]), static_cast<long long>(latency_ns[p99]),
              static_cast<long long>(latency_ns[n - 1]));

  if (!(rms_mm <= cfg.rms_bound_mm)) {
    std::printf("FAIL: RMS tracking error %.4f mm exceeds %.1f mm\n", rms_mm, cfg.rms_bound_mm);
    return 1;
  }
  std::printf("PASS: RMS tracking error within %.1f mm\n", cfg.rms_bound_mm);
  return 0;
}
