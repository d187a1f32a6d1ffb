// The generator's numeric twin of from_joints (numeric/from_joints_twin)
// against every bundled robot's compiled from_joints: from the same readings
// and the same guess, the same status, the same number of Newton iterations,
// and the same s, sd, sdd to 1e-12 relative (in practice bit-equal). The
// readings are from_pose's states along a smooth motion near home, read by
// the joint coordinates' definition; the guesses from_pose's states 5 mm /
// 3 degrees, 2 mm / 0.5 degree and 0 away; then the failures: non-finite
// readings or guess (invalid_input), random readings near home and far from
// it, a wildly wrong guess, a strut or slider reading of -0.1 m, and other
// parameters (3 % larger, 4 times smaller). The same for the baked five-bar and for a redundantly
// actuated five-bar of three legs (tests/robots/five_bar3.yaml: Gauss-Newton
// steps, which no bundled robot takes). A robot without from_joints has no
// twin, and the caller can tell.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernel_table.hpp"
#include "model/exact.hpp"
#include "five_bar3_idm.hpp"
#include "five_bar_baked_idm.hpp"
#include "numeric/from_joints_twin.hpp"
#include "pipeline.hpp"
#include "platform_motion.hpp"

using namespace kedyn;
using namespace platform_motion;

namespace {


struct Run {
  int status = -1, iterations = -1;  // -1: untouched
  std::vector<double> s, sd, sdd;
};

Run compiled(const KernelAbi& k, const Joints& j, const std::vector<double>& guess, const double* params) {
  Run r{-1, -1, guess, std::vector<double>(k.n_rate, 7.0), std::vector<double>(k.n_rate, 7.0)};
  r.status = k.from_joints_counted(j.q.data(), j.qd.data(), j.qdd.data(), params, r.s.data(), r.sd.data(),
                                   r.sdd.data(), &r.iterations);
  return r;
}

Run twin_of(FromJointsTwin& twin, const KernelAbi& k, const Joints& j, const std::vector<double>& guess,
            const double* params) {
  Run r{-1, -1, guess, std::vector<double>(k.n_rate, 7.0), std::vector<double>(k.n_rate, 7.0)};
  r.status = twin(j.q.data(), j.qd.data(), j.qdd.data(), params, r.s.data(), r.sd.data(), r.sdd.data(),
                  &r.iterations);
  return r;
}

// max |a - b| over max |b| (0 when both are all zeros).
double relative(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 0, diff = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, std::abs(b[i]));
    diff = std::max(diff, std::abs(a[i] - b[i]));
  }
  if (diff == 0) return 0;
  return scale > 0 ? diff / scale : std::numeric_limits<double>::infinity();
}

bool all_zero(const Run& r) {
  for (const auto* v : {&r.s, &r.sd, &r.sdd})
    if (!std::all_of(v->begin(), v->end(), [](double x) { return x == 0.0; })) return false;
  return true;
}

// The twin against the kernel on one call: its worst relative difference and how many calls were bit-equal.
struct Tally {
  int calls = 0, bit_equal = 0;
  int statuses[6] = {0, 0, 0, 0, 0, 0};
  double worst = 0;
  void compare(const Run& kernel, const Run& twin) {
    ++calls;
    CHECK(twin.status == kernel.status);
    CHECK(twin.iterations == kernel.iterations);
    if (kernel.status >= 0 && kernel.status <= 5) ++statuses[kernel.status];
    const double d = std::max({relative(twin.s, kernel.s), relative(twin.sd, kernel.sd),
                               relative(twin.sdd, kernel.sdd)});
    CHECK(d <= 1e-12);
    worst = std::max(worst, d);
    if (twin.s == kernel.s && twin.sd == kernel.sd && twin.sdd == kernel.sdd) ++bit_equal;
    if (kernel.status != 0) {
      CHECK(all_zero(kernel));
      CHECK(all_zero(twin));
    }
  }
  int failures() const { return statuses[1] + statuses[2] + statuses[3] + statuses[4]; }
};

// The twin against kernel k along the motion, from perturbed guesses (and params == nullptr once).
void along_motion(const KernelAbi& k, const Model& m, bool bake) {
  INFO(k.name);
  GenerateOptions options;
  options.bake = bake;
  const Generated g = generate(m, options, "x.yaml");
  REQUIRE(from_joints_available(g));
  FromJointsTwin twin(g);
  REQUIRE(twin.n_state() == k.n_state);
  REQUIRE(twin.n_rate() == k.n_rate);
  REQUIRE(twin.n_joints() == k.n_actuators);
  REQUIRE(twin.n_dof() == k.n_dof);
  const auto readings = joint_readings(m);
  Tally tally;
  int most_iterations = 0;
  for (double t = 0.2; t < 3.0; t += 0.7) {
    const Motion motion = motion_at(m, t);
    const States truth = platform_motion::from_pose(k, motion);
    REQUIRE(truth.status == 0);
    const Joints j = joints_of(readings, truth);
    for (const auto& [dist, angle] : {std::pair{0.005, 3.0}, std::pair{0.002, 0.5}, std::pair{0.0, 0.0}}) {
      const States guess = platform_motion::from_pose(k, perturbed(m, motion, dist, angle * M_PI / 180));
      REQUIRE(guess.status == 0);
      const Run kernel = compiled(k, j, guess.s, k.params.data());
      REQUIRE(kernel.status == 0);
      tally.compare(kernel, twin_of(twin, k, j, guess.s, k.params.data()));
      most_iterations = std::max(most_iterations, kernel.iterations);
    }
  }
  // params == nullptr: the defaults, through the C ABI (which gives no iteration count)
  {
    const States truth = platform_motion::from_pose(k, motion_at(m, 1.1));
    const Joints j = joints_of(readings, truth);
    const States guess = platform_motion::from_pose(k, perturbed(m, motion_at(m, 1.1), 0.003, 1.0 * M_PI / 180));
    Run kernel{-1, -1, guess.s, std::vector<double>(k.n_rate, 7.0), std::vector<double>(k.n_rate, 7.0)};
    kernel.status = k.from_joints(j.q.data(), j.qd.data(), j.qdd.data(), nullptr, kernel.s.data(), kernel.sd.data(),
                                  kernel.sdd.data());
    Run t = twin_of(twin, k, j, guess.s, nullptr);
    t.iterations = -1;
    CHECK(kernel.status == 0);
    tally.compare(kernel, t);
  }
  CHECK(tally.statuses[0] == tally.calls);
  WARN(k.name << ": " << tally.calls << " calls, " << tally.bit_equal << " bit-equal, worst relative difference "
              << tally.worst << "; up to " << most_iterations << " iterations");
}

// The twin against kernel k on failing and random calls.
void failures(const KernelAbi& k, const Model& m, bool bake, std::mt19937& rng) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  std::uniform_real_distribution<double> u(-1, 1);
  INFO(k.name);
  GenerateOptions options;
  options.bake = bake;
  const Generated g = generate(m, options, "x.yaml");
  FromJointsTwin twin(g);
  const auto readings = joint_readings(m);
  const Motion motion = motion_at(m, 0.7);
  const States truth = platform_motion::from_pose(k, motion);
  REQUIRE(truth.status == 0);
  const Joints j = joints_of(readings, truth);
  const double* p = k.params.data();
  Tally tally;
  auto both = [&](const Joints& jj, const std::vector<double>& guess, const double* params) {
    const Run kernel = compiled(k, jj, guess, params);
    const Run t = twin_of(twin, k, jj, guess, params);
    tally.compare(kernel, t);
    return kernel.status;
  };
  // non-finite readings, guess or parameter: invalid_input before Newton (iterations untouched)
  for (int which = 0; which < 5; ++which) {
    Joints bad = j;
    std::vector<double> guess = truth.s, params = k.params;
    if (which == 0) bad.q.back() = nan;
    if (which == 1) bad.qd.front() = inf;
    if (which == 2) bad.qdd.back() = -inf;
    if (which == 3) (m.platform.kind == PlatformKind::point ? guess.front() : guess.back()) = nan;
    if (which == 4) {
      if (k.n_params == 0) continue;
      params.back() = nan;
    }
    CHECK(both(bad, guess, params.data()) == FromJointsTwin::invalid_input);
  }
  // a strut's or slider's reading of -0.1 m: a strut's is unreachable in fj_joint_points
  for (size_t a = 0; a < readings.size(); ++a)
    if (!readings[a].angle) {
      Joints bad = j;
      bad.q[a] = -0.1;
      both(bad, truth.s, p);
      break;
    }
  // a wildly wrong guess: 0.3 added to every entry of the state
  {
    std::vector<double> guess = truth.s;
    for (double& x : guess) x += 0.3;
    both(j, guess, p);
  }
  // random readings from home's state, as test_from_joints, then 4 times farther (mostly out of reach)
  const States home = platform_motion::from_pose(k, motion_at(m, 0.0));
  const Joints j0 = joints_of(readings, home);
  for (int trial = 0; trial < 48; ++trial) {
    const double far = trial < 32 ? 1.0 : 4.0;
    Joints jr = j0;
    for (size_t a = 0; a < jr.q.size(); ++a) {
      jr.q[a] += far * (readings[a].angle ? 0.6 * u(rng) : 0.3 * j0.q[a] * u(rng));
      jr.qd[a] = u(rng);
      jr.qdd[a] = 10 * u(rng);
    }
    both(jr, home.s, p);
  }
  // other parameters, every one 3 % larger, or 4 times smaller (legs too short for the base): a robot of
  // other lengths, from this state
  if (k.n_params > 0)
    for (double scale : {1.03, 0.25}) {
      std::vector<double> params = k.params;
      for (double& x : params) x *= scale;
      both(j, truth.s, params.data());
    }
  CHECK(tally.statuses[5] >= 4);
  CHECK(tally.failures() > 0);
  WARN(k.name << ": " << tally.calls << " calls, " << tally.bit_equal << " bit-equal, worst relative difference "
              << tally.worst << "; statuses ok " << tally.statuses[0] << ", leg_singular " << tally.statuses[1]
              << ", platform_singular " << tally.statuses[2] << ", not_converged " << tally.statuses[3]
              << ", unreachable " << tally.statuses[4] << ", invalid_input " << tally.statuses[5]);
}

// The baked five-bar's from_pose and from_joints as a KernelAbi row (it has
// no prepared functions, so no KEDYN_KERNEL_ROW); the rest left null.
KernelAbi baked_five_bar() {
  KernelAbi k{};
  k.name = "five_bar_baked";
  k.n_state = KEDYN_FIVE_BAR_BAKED_N_STATE;
  k.n_rate = KEDYN_FIVE_BAR_BAKED_N_RATE;
  k.n_actuators = KEDYN_FIVE_BAR_BAKED_N_ACTUATORS;
  k.n_params = KEDYN_FIVE_BAR_BAKED_N_PARAMS;
  k.n_dof = KEDYN_FIVE_BAR_BAKED_N_DOF;
  k.n_pose = KEDYN_FIVE_BAR_BAKED_N_POSE;
  k.n_twist = KEDYN_FIVE_BAR_BAKED_N_TWIST;
  k.params = {0.0};
  k.from_pose = kedyn_five_bar_baked_from_pose;
  k.from_joints = kedyn_five_bar_baked_from_joints;
  k.from_joints_counted = [](const double* q, const double* qd, const double* qdd, const double*, double* s,
                             double* sd, double* sdd, int* it) {
    return static_cast<int>(kedyn::five_bar_baked::from_joints(q, qd, qdd, {}, s, sd, sdd, *it));
  };
  return k;
}

}  // namespace

TEST_CASE("the twin gives the compiled from_joints' results along a motion, from perturbed guesses",
          "[from_joints_twin]") {
  for (const KernelAbi& k : kernels()) along_motion(k, model_of(k.name), false);
}

TEST_CASE("the twin fails as the compiled from_joints does: the same status, iterations and zeros",
          "[from_joints_twin]") {
  std::mt19937 rng(20261215);
  for (const KernelAbi& k : kernels()) failures(k, model_of(k.name), false, rng);
}

TEST_CASE("the twin of a baked kernel, and of a redundantly actuated robot (Gauss-Newton steps)",
          "[from_joints_twin]") {
  std::mt19937 rng(20261216);
  const KernelAbi baked = baked_five_bar();
  REQUIRE(baked.n_params == 0);
  along_motion(baked, model_of("five_bar"), true);
  failures(baked, model_of("five_bar"), true, rng);
  const KernelAbi redundant = KEDYN_KERNEL_ROW(five_bar3, FIVE_BAR3);
  REQUIRE(redundant.n_actuators == 3);
  REQUIRE(redundant.n_dof == 2);
  const Model m = read_robot_text(read_text(std::string(KEDYN_SOURCE_DIR) + "/tests/robots/five_bar3.yaml"),
                                  "five_bar3.yaml");
  along_motion(redundant, m, false);
  failures(redundant, m, false, rng);
}

TEST_CASE("a robot without from_joints has no twin, and the caller can tell", "[from_joints_twin]") {
  // The five-bar actuated at its distal joints (as test_from_joints): no from_joints.
  std::string text = robot_text("five_bar");
  const std::string act = "\n        actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc}";
  const size_t first = text.find(act);
  REQUIRE(first != std::string::npos);
  text.erase(first, act.size());
  const std::string distal = "joint: {kind: revolute, axis: [0, 0, 1], viscous: fp}";
  const size_t at = text.find(distal);
  REQUIRE(at != std::string::npos);
  text.insert(at + distal.size(), act);
  const Model m = read_robot_text(text, "five_bar.yaml");
  const Generated g = generate(m, {}, "five_bar.yaml");
  REQUIRE(g.omitted.size() == 1);
  CHECK(g.omitted[0].rfind("from_joints: ", 0) == 0);
  CHECK_FALSE(from_joints_available(g));
  CHECK_THROWS_AS(FromJointsTwin(g), std::logic_error);
  std::vector<double> q(2, 0.0), s(64, 0.0), sd(64, 0.0), sdd(64, 0.0);
  CHECK_THROWS_AS(from_joints_twin(g, q.data(), q.data(), q.data(), nullptr, s.data(), sd.data(), sdd.data()),
                  std::logic_error);
  // and the bundled five-bar has one, through the one-call form too
  const Model fb = model_of("five_bar");
  const Generated gf = generate(fb, {}, "x.yaml");
  REQUIRE(from_joints_available(gf));
  const KernelAbi& k = kernels().front();
  REQUIRE(k.name == "five_bar");
  const States truth = platform_motion::from_pose(k, motion_at(fb, 0.4));
  const Joints j = joints_of(joint_readings(fb), truth);
  std::vector<double> st = truth.s, rt(k.n_rate), at2(k.n_rate);
  int iterations = -1;
  CHECK(from_joints_twin(gf, j.q.data(), j.qd.data(), j.qdd.data(), k.params.data(), st.data(), rt.data(), at2.data(),
                         &iterations) == 0);
  CHECK(iterations <= 1);
  CHECK(max_abs_diff(st, truth.s) < 1e-12);
}
