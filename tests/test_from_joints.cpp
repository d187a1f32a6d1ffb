// from_joints of every bundled robot, through the C ABI and the C++ API
// (for its iteration count): it inverts from_pose. Along a smooth motion
// near home, the joint coordinates q, q_dot, q_ddot of from_pose's state,
// computed here from the robot file alone (a revolute's angle from its zero:
// direction, a slider's or strut's length), give back that state from
// guesses 5 mm and 3 degrees away, within the iteration bound, and in at
// most 5 iterations from 2 mm and 0.5 degree. Bad readings end in a status
// with zeros, never NaN: non-finite input, random readings, a reading at a
// platform singularity; a guess in the five-bar's other assembly mode gives
// that mode's state.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "kernel_table.hpp"
#include "model/exact.hpp"
#include "pipeline.hpp"
#include "platform_motion.hpp"

using namespace kedyn;
using namespace platform_motion;

namespace {


struct Solved {
  int status = -1, iterations = -1;
  States st;
};

Solved from_joints(const KernelAbi& k, const Joints& j, std::vector<double> guess) {
  Solved r;
  r.st = {0, std::move(guess), std::vector<double>(k.n_rate, 7.0), std::vector<double>(k.n_rate, 7.0)};
  r.status = k.from_joints_counted(j.q.data(), j.qd.data(), j.qdd.data(), k.params.data(), r.st.s.data(),
                                   r.st.sd.data(), r.st.sdd.data(), &r.iterations);
  return r;
}

bool all_zero(const Solved& r) {
  for (const auto* v : {&r.st.s, &r.st.sd, &r.st.sdd})
    if (!std::all_of(v->begin(), v->end(), [](double x) { return x == 0.0; })) return false;
  return true;
}

bool all_finite(const Solved& r) {
  for (const auto* v : {&r.st.s, &r.st.sd, &r.st.sdd})
    if (!std::all_of(v->begin(), v->end(), [](double x) { return std::isfinite(x); })) return false;
  return true;
}

double relative_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 1e-3;
  for (double x : b) scale = std::max(scale, std::abs(x));
  return max_abs_diff(a, b) / scale;
}

}  // namespace

TEST_CASE("from_joints inverts from_pose from guesses up to 5 mm and 3 degrees away", "[from_joints]") {
  int worst_near = 0;
  for (const KernelAbi& k : kernels()) {
    INFO(k.name);
    const Model m = model_of(k.name);
    const auto readings = joint_readings(m);
    double worst_s = 0, worst_sd = 0, worst_sdd = 0, worst_q = 0;
    int worst_far = 0, robot_near = 0;
    for (double t = 0.2; t < 3.0; t += 0.4) {
      const Motion motion = motion_at(m, t);
      const States truth = platform_motion::from_pose(k, motion);
      REQUIRE(truth.status == 0);
      const Joints j = joints_of(readings, truth);
      for (const auto& [dist, angle] : {std::pair{0.005, 3.0}, std::pair{0.002, 0.5}}) {
        const States guess = platform_motion::from_pose(k, perturbed(m, motion, dist, angle * M_PI / 180));
        REQUIRE(guess.status == 0);
        const Solved r = from_joints(k, j, guess.s);
        REQUIRE(r.status == 0);
        worst_s = std::max(worst_s, max_abs_diff(r.st.s, truth.s));
        worst_sd = std::max(worst_sd, relative_diff(r.st.sd, truth.sd));
        worst_sdd = std::max(worst_sdd, relative_diff(r.st.sdd, truth.sdd));
        const Joints back = joints_of(readings, r.st);
        worst_q = std::max({worst_q, max_abs_diff(back.q, j.q), max_abs_diff(back.qd, j.qd)});
        (dist > 0.004 ? worst_far : robot_near) = std::max(dist > 0.004 ? worst_far : robot_near, r.iterations);
      }
    }
    CHECK(worst_s < 1e-12);
    CHECK(worst_sd < 1e-11);
    CHECK(worst_sdd < 1e-10);
    CHECK(worst_q < 1e-12);
    CHECK(worst_far <= 8);
    CHECK(robot_near <= 5);
    worst_near = std::max(worst_near, robot_near);
    WARN(k.name << ": s " << worst_s << ", sd " << worst_sd << " rel, sdd " << worst_sdd << " rel, q round trip "
                << worst_q << "; iterations " << robot_near << " (2 mm, 0.5 deg), " << worst_far << " (5 mm, 3 deg)");
  }
  WARN("worst iterations from 2 mm / 0.5 deg over every robot: " << worst_near);
}

TEST_CASE("from_joints: non-finite readings are invalid_input, with zeros", "[from_joints]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const KernelAbi& k : kernels()) {
    INFO(k.name);
    const Model m = model_of(k.name);
    const auto readings = joint_readings(m);
    const States truth = platform_motion::from_pose(k, motion_at(m, 0.7));
    const Joints j = joints_of(readings, truth);
    for (int which = 0; which < 4; ++which) {
      Joints bad = j;
      std::vector<double> guess = truth.s;
      if (which == 0) bad.q.back() = nan;
      if (which == 1) bad.qd.front() = inf;
      if (which == 2) bad.qdd.back() = -inf;
      // the guess's pose: the platform's last entry, a point platform's leg 1
      if (which == 3) (m.platform.kind == PlatformKind::point ? guess.front() : guess.back()) = nan;
      const Solved r = from_joints(k, bad, guess);
      CHECK(r.status == 5);
      CHECK(all_zero(r));
    }
  }
}

TEST_CASE("from_joints on random readings: a status, never NaN, and ok only when consistent", "[from_joints]") {
  std::mt19937 rng(20261215);
  for (const KernelAbi& k : kernels()) {
    INFO(k.name);
    const Model m = model_of(k.name);
    const auto readings = joint_readings(m);
    const States home = platform_motion::from_pose(k, motion_at(m, 0.0));
    const Joints j0 = joints_of(readings, home);
    std::uniform_real_distribution<double> u(-1, 1);
    int counts[6] = {0, 0, 0, 0, 0, 0};
    for (int trial = 0; trial < 300; ++trial) {
      Joints j = j0;
      for (size_t a = 0; a < j.q.size(); ++a) {
        j.q[a] += readings[a].angle ? 0.6 * u(rng) : 0.3 * j0.q[a] * u(rng);
        j.qd[a] = u(rng);
        j.qdd[a] = 10 * u(rng);
      }
      const Solved r = from_joints(k, j, home.s);
      REQUIRE(r.status >= 0);
      REQUIRE(r.status <= 4);
      ++counts[r.status];
      REQUIRE(all_finite(r));
      if (r.status != 0) {
        CHECK(all_zero(r));
        continue;
      }
      std::vector<double> res(static_cast<size_t>(k.n_residuals));
      k.check_state(r.st.s.data(), r.st.sd.data(), k.params.data(), res.data());
      double worst = 0;
      for (double x : res) worst = std::max(worst, std::abs(x));
      CHECK(worst < 1e-9);
      const Joints back = joints_of(readings, r.st);
      CHECK(max_abs_diff(back.q, j.q) < 1e-9);
    }
    WARN(k.name << ": of 300 random readings " << counts[0] << " ok, " << counts[1] << " leg_singular, " << counts[2]
                << " platform_singular, " << counts[3] << " not_converged, " << counts[4] << " unreachable");
  }
}

TEST_CASE("from_joints: the five-bar from a guess in its other assembly mode, and at a platform singularity",
          "[from_joints]") {
  const KernelAbi& k = kernels().front();
  REQUIRE(k.name == "five_bar");
  const Model m = model_of(k.name);
  const auto readings = joint_readings(m);
  const States home = platform_motion::from_pose(k, motion_at(m, 0.0));
  const Joints j = joints_of(readings, home);
  // The elbows P_i = E - la x_n,i; the other assembly mode mirrors E across P1 P2.
  const double la = k.params[2];
  REQUIRE(std::abs(la - 0.2) < 1e-12);  // p.la of robots/five_bar.yaml
  GenerateOptions idm_only;
  idm_only.only = {"idm"};
  const Generated g = generate(m, idm_only, "x");
  const Layout& L = g.derivation->layout;
  const int x1 = L.state_offset("a1.x"), x2 = L.state_offset("a2.x");
  V E{motion_at(m, 0.0).pose[0], motion_at(m, 0.0).pose[1], 0};
  V P1, P2;
  for (int c = 0; c < 3; ++c) P1[c] = E[c] - la * home.s[x1 + c], P2[c] = E[c] - la * home.s[x2 + c];
  V u{P2[0] - P1[0], P2[1] - P1[1], 0};
  const double nu = std::sqrt(dot(u, u));
  for (double& c : u) c /= nu;
  V rel{E[0] - P1[0], E[1] - P1[1], 0};
  const double along = dot(rel, u);
  V mirrored;
  for (int c = 0; c < 3; ++c) mirrored[c] = P1[c] + 2 * along * u[c] - rel[c];
  mirrored[2] = 0;
  Motion other = motion_at(m, 0.0);
  for (int c = 0; c < 2; ++c) other.pose[c] = mirrored[c] + 0.002 * (c ? -1 : 1);
  const States guess = platform_motion::from_pose(k, other);
  REQUIRE(guess.status == 0);
  const Solved r = from_joints(k, j, guess.s);
  // documented: Newton converges to the assembly mode of the guess
  REQUIRE(r.status == 0);
  const V E_other{P1[0] + la * r.st.s[x1], P1[1] + la * r.st.s[x1 + 1], 0};
  CHECK(std::hypot(E_other[0] - mirrored[0], E_other[1] - mirrored[1]) < 1e-12);
  CHECK(max_abs_diff(joints_of(readings, r.st).q, j.q) < 1e-12);

  // A platform singularity: both distal links along P1 P2 (|P1 P2| = 2 la).
  // Turn actuator 2 until its elbow is 2 la from elbow 1 (bisection), E midway.
  const double lp = k.params[1];
  const V b2{0.1, 0, 0};  // leg2 base
  auto elbow2 = [&](double q2) {
    const auto& r2 = readings[1];
    const V y = cross(r2.z, r2.zero);
    return V{b2[0] + lp * (std::cos(q2) * r2.zero[0] + std::sin(q2) * y[0]),
             b2[1] + lp * (std::cos(q2) * r2.zero[1] + std::sin(q2) * y[1]), 0};
  };
  REQUIRE(std::hypot(elbow2(j.q[1])[0] - P1[0], elbow2(j.q[1])[1] - P1[1]) < 2 * la);
  double lo = j.q[1], hi = j.q[1];
  for (int i = 0; i < 64 && std::hypot(elbow2(hi)[0] - P1[0], elbow2(hi)[1] - P1[1]) < 2 * la; ++i) hi -= 0.05;
  REQUIRE(std::hypot(elbow2(hi)[0] - P1[0], elbow2(hi)[1] - P1[1]) > 2 * la);
  for (int i = 0; i < 200; ++i) {
    const double mid = (lo + hi) / 2;
    (std::hypot(elbow2(mid)[0] - P1[0], elbow2(mid)[1] - P1[1]) < 2 * la ? lo : hi) = mid;
  }
  Joints singular = j;
  singular.q[1] = lo;
  const V P2s = elbow2(lo);
  Motion near = motion_at(m, 0.0);
  near.pose[0] = (P1[0] + P2s[0]) / 2 + 0.003;
  near.pose[1] = (P1[1] + P2s[1]) / 2 + 0.003;
  const States guess_s = platform_motion::from_pose(k, near);
  REQUIRE(guess_s.status == 0);
  const Solved rs = from_joints(k, singular, guess_s.s);
  INFO("status " << rs.status << " after " << rs.iterations << " iterations");
  CHECK((rs.status == 2 || rs.status == 3));
  CHECK(all_zero(rs));
}

TEST_CASE("zero: sets the direction a joint angle is measured from", "[from_joints]") {
  // The five-bar with both angles measured from the base's x axis: its joint
  // points are then base + lp (cos q, sin q, 0), by the interpreter of the
  // generator's own fj_joint_points program.
  std::string text = robot_text("five_bar");
  const std::string act = "actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc}";
  for (size_t at = text.find(act); at != std::string::npos; at = text.find(act, at + 1))
    text.replace(at, act.size(), "actuator: {mobility: joint, rotor_inertia: Irot, viscous: fv, coulomb: fc, zero: [1, 0, 0]}");
  const Model m = read_robot_text(text, "five_bar.yaml");
  GenerateOptions steps_only;
  steps_only.only = {"from_joints"};
  const Generated g = generate(m, steps_only, "five_bar.yaml");
  NumericInputs in;
  for (const auto& prm : m.parameters) in.params.push_back(prm.value);
  in.q = {0.3, 1.2};
  in.qd = {0.5, -0.25};
  in.qdd = {2.0, 1.0};
  const Interpretation r = interpret(g.slp("fj_joint_points"), g.function("fj_joint_points").derivation->layout, in);
  REQUIRE(r.status == 0);
  const double lp = 0.15, bases[2] = {-0.10, 0.10};
  for (int l = 0; l < 2; ++l) {
    const double q = in.q[l], qd = in.qd[l], qdd = in.qdd[l];
    CHECK(std::abs(r.gamma[9 * l + 0] - (bases[l] + lp * std::cos(q))) < 1e-15);
    CHECK(std::abs(r.gamma[9 * l + 1] - lp * std::sin(q)) < 1e-15);
    // P_dot = lp q_dot (-sin q, cos q), P_ddot = lp (q_ddot (-sin q, cos q) - q_dot^2 (cos q, sin q))
    CHECK(std::abs(r.gamma[9 * l + 3] + lp * qd * std::sin(q)) < 1e-15);
    CHECK(std::abs(r.gamma[9 * l + 4] - lp * qd * std::cos(q)) < 1e-15);
    CHECK(std::abs(r.gamma[9 * l + 6] - lp * (-qdd * std::sin(q) - qd * qd * std::cos(q))) < 1e-15);
    CHECK(std::abs(r.gamma[9 * l + 7] - lp * (qdd * std::cos(q) - qd * qd * std::sin(q))) < 1e-15);
  }
}

TEST_CASE("a robot whose actuator does not drive its leg's rate has no from_joints, and is told so", "[from_joints]") {
  // The five-bar actuated at its distal joints: idm and the rest are generated, from_joints is not.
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
  CHECK(g.omitted[0] == "from_joints: leg leg1 has no actuator on its rate element p1");
  CHECK(g.kernel.header.find("Status from_joints(") == std::string::npos);
  CHECK(g.kernel.source.find("fj_") == std::string::npos);
  CHECK(g.report_json.find("ops_from_joints") == std::string::npos);
  CHECK(g.kernel.header.find("Status idm(") != std::string::npos);
}

TEST_CASE("without home: a revolute's angle is measured from the world x axis", "[from_joints]") {
  std::string text = robot_text("five_bar");
  const size_t home = text.find("home: {p: [0, 0.25, 0]");
  REQUIRE(home != std::string::npos);
  text.erase(home, text.find('\n', home) - home);
  const Model m = read_robot_text(text, "five_bar.yaml");
  REQUIRE_FALSE(m.home.given);
  const Generated g = generate(m, {}, "five_bar.yaml");
  // from_joints is there; only regressor_base, which samples states near home:, is not
  REQUIRE(g.omitted.size() == 1);
  CHECK(g.omitted.front().rfind("regressor_base: ", 0) == 0);
  CHECK(g.omitted.front().find("home:") != std::string::npos);
  NumericInputs in;
  for (const auto& prm : m.parameters) in.params.push_back(prm.value);
  in.q = {0.0, M_PI / 2};
  in.qd = in.qdd = {0.0, 0.0};
  const Interpretation r = interpret(g.slp("fj_joint_points"), g.function("fj_joint_points").derivation->layout, in);
  REQUIRE(r.status == 0);
  CHECK(std::abs(r.gamma[0] - (-0.10 + 0.15)) < 1e-15);  // leg1: q = 0 along +x
  CHECK(std::abs(r.gamma[1]) < 1e-15);
  CHECK(std::abs(r.gamma[9] - 0.10) < 1e-15);  // leg2: q = pi/2 along +y
  CHECK(std::abs(r.gamma[10] - 0.15) < 1e-15);
}
