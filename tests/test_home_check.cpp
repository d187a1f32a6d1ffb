// The numerical self-check at home: legs that do not close and actuators
// that cannot determine the motion are robot-file errors; every bundled
// robot passes, and the static states it builds are consistent.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "check/home_check.hpp"
#include "model/error.hpp"
#include "model/exact.hpp"
#include "model/read_robot.hpp"
#include "pipeline.hpp"
#include "test_support.hpp"

using namespace kedyn;

namespace {

std::string home_error(const std::string& text) {
  try {
    const Model m = read_robot_text(text, "robot.yaml");
    const Generated g = generate(m, {}, "robot.yaml");
    check_home(*g.derivation, g.slp("idm"), &g.slp("fdm"));
  } catch (const RobotFileError& e) {
    return e.formatted();
  }
  return "no error";
}

// A planar biglide: two sliders along x (actuated strokes d), a bar from each
// carriage to the end-effector E. Dyadic numbers: its closures are exact.
const std::string biglide = R"(robot: biglide
plane: [0, 0, 1]
gravity: [0, -9.81, 0]
parameters: {l: 0.25, m: 0.2}
platform: {kind: point, mass: 0.1}
home: {p: [0, 0.125, 0]}
legs:
  - name: leg1
    base: [-0.5, 0, 0]
    elements:
      - {name: s1, type: telescopic, joint: {kind: fixed, direction: [1, 0, 0]}, actuator: {mobility: d},
         parts: [{mass: m, com: 0}]}
      - {name: a1, type: bar, length: l, joint: {kind: revolute}, parts: [{mass: m, com: 0.125}]}
  - name: leg2
    base: [0.5, 0, 0]
    elements:
      - {name: s2, type: telescopic, joint: {kind: fixed, direction: [-1, 0, 0]}, actuator: {mobility: d},
         parts: [{mass: m, com: 0}]}
      - {name: a2, type: bar, length: l, joint: {kind: revolute}, parts: [{mass: m, com: 0.125}]}
)";

}  // namespace

TEST_CASE("every bundled robot closes and has full rank at home and near it") {
  for (const char* robot : {"five_bar", "rrr3", "delta", "orthoglide", "gough_stewart", "h4", "quattro", "delta4"}) {
    INFO(robot);
    const Model m = read_robot_text(robot_text(robot), std::string(robot) + ".yaml");
    const Generated g = generate(m, {}, "x");
    // the fdm agrees with the idm there: static efforts give zero acceleration
    CHECK(check_home(*g.derivation, g.slp("idm"), &g.slp("fdm")).poses == 8);
    // the static state it builds satisfies check_state's residuals
    NumericInputs in;
    std::string why;
    int leg = -1;
    REQUIRE(static_state_at(*g.derivation, m.home.p, m.home.R, in, why, leg));
    const Interpretation r = interpret(g.slp("check_state"), g.derivation->layout, in);
    for (double v : r.gamma) CHECK(std::abs(v) < 1e-12);
    // the fdm check can fail: efforts other than the static ones accelerate the robot
    in.gamma = interpret(g.slp("idm"), g.derivation->layout, in).gamma;
    for (double& v : in.gamma) v += 0.1;
    double x2 = 0;
    for (double v : interpret(g.slp("fdm"), g.derivation->layout, in).gamma) x2 += v * v;
    CHECK(x2 > 1e-6);
  }
}

TEST_CASE("a leg that cannot reach its tip at home is an error naming the leg") {
  CHECK(home_error(replaced(robot_text("five_bar"), "home: {p: [0, 0.25, 0]", "home: {p: [0, 0.9, 0]")) ==
        "robot.yaml:14:5: leg leg1 does not close at the home pose: it cannot reach its tip (the tip is out of "
        "its workspace)");
}

TEST_CASE("actuators that cannot determine the motion are an error") {
  // Both legs on one base point in one working mode: their distal bars coincide, A has two parallel columns.
  CHECK(home_error(replaced(replaced(robot_text("five_bar"), "base: [0.10, 0, 0]", "base: [-0.10, 0, 0]"),
                            "branches: [1, -1]", "branches: [1, 1]")) ==
        "robot.yaml:12:1: the actuators cannot determine the motion at the home pose: A is rank-deficient");
}

TEST_CASE("a singular leg at home is an error naming the leg") {
  CHECK(home_error(biglide) == "no error");
  // E at the bars' full height: both bars stand perpendicular to their sliders
  CHECK(home_error(replaced(biglide, "p: [0, 0.125, 0]", "p: [0, 0.25, 0]")) ==
        "robot.yaml:8:5: leg leg1 is singular at the home pose (|x_a1 . x_s1| < 1e-9)");
}

TEST_CASE("legs that do not fit the supported structures are errors naming the leg") {
  // a spatial robot whose distal bar turns about a fixed revolute axis cannot follow its tip
  CHECK(home_error(replaced(robot_text("delta"), "joint: {kind: spherical, viscous: fs},\n         parts: [{mass: ma",
                            "joint: {kind: revolute, axis: [0, 1, 0]},\n         parts: [{mass: ma")) ==
        "robot.yaml:14:5: leg leg1 does not fit the supported leg structures: its last element a1 turns about a "
        "revolute axis, so its direction cannot follow a spatial tip (use universal or spherical) (supported: "
        "fixed elements, then one revolute or slider rate, then a last element whose direction is free)");
  // a ball joint cannot carry an actuator
  CHECK(home_error(replaced(robot_text("delta"), "joint: {kind: revolute, axis: [0, 1, 0]},\n         actuator",
                            "joint: {kind: spherical},\n         actuator")) ==
        "robot.yaml:20:31: only a revolute or cardan joint can be actuated (element p1)");
}

TEST_CASE("an under-actuated robot is an error") {
  // the Delta with its third motor removed: 2 actuators for 3 motion directions
  const std::string text =
      replaced(robot_text("delta"), "axis: [0.866025403784439, -0.5, 0]},\n         actuator: {mobility: joint, "
                                    "rotor_inertia: Irot, viscous: fv, coulomb: fc},",
               "axis: [0.866025403784439, -0.5, 0]},");
  CHECK(home_error(text) ==
        "robot.yaml:6:8: the robot has 2 actuators for 3 motion directions: it is under-actuated (a planar robot "
        "needs plane:)");
}

TEST_CASE("home branches choose the working mode the self-check builds") {
  // The five-bar's elbows out (leg 1 to the left of its base-E line, leg 2 to
  // the right), the Delta's arms pointing outward: what the robot files ask.
  auto rate_direction = [](const Generated& g, const NumericInputs& in, const std::string& element) {
    const int o = g.derivation->layout.state_offset(element + ".x");
    return std::array<double, 3>{in.s[o], in.s[o + 1], in.s[o + 2]};
  };
  for (const char* robot : {"five_bar", "delta"}) {
    INFO(robot);
    const Model m = read_robot_text(robot_text(robot), std::string(robot) + ".yaml");
    const Generated g = generate(m, {}, "x");
    NumericInputs in;
    std::string why;
    int leg = -1;
    REQUIRE(static_state_at(*g.derivation, m.home.p, m.home.R, in, why, leg));
    if (std::string(robot) == "five_bar") {
      CHECK(rate_direction(g, in, "p1")[0] < 0);  // base at x = -0.1: elbow further left
      CHECK(rate_direction(g, in, "p2")[0] > 0);
    } else {
      for (int l = 0; l < 3; ++l) {
        const std::string e = "p" + std::to_string(l + 1);
        const auto x = rate_direction(g, in, e);
        const double bx = to_double(m.legs[l].base[0]), by = to_double(m.legs[l].base[1]);
        CHECK(x[0] * bx + x[1] * by > 0);  // outward from the base circle's centre
      }
    }
    // the other branch is the other working mode
    Model flipped = m;
    for (int& b : flipped.home.branches) b = -b;
    const Generated gf = generate(flipped, {}, "x");
    NumericInputs inf;
    REQUIRE(static_state_at(*gf.derivation, flipped.home.p, flipped.home.R, inf, why, leg));
    CHECK(rate_direction(gf, inf, "p1")[0] != Approx(rate_direction(g, in, "p1")[0]));
  }
}

TEST_CASE("the near-home poses scale with the robot, and a failure there says how far they go") {
  // 2% of the shortest leg's length at home: the five-bar's legs are 0.15 + 0.20 m long
  const Model five_bar = read_robot_text(robot_text("five_bar"), "five_bar.yaml");
  const Generated g = generate(five_bar, {}, "x");
  NumericInputs in;
  std::string why;
  int leg = -1;
  REQUIRE(static_state_at(*g.derivation, five_bar.home.p, five_bar.home.R, in, why, leg));
  const NearHome nh = near_home(*g.derivation, in);
  CHECK(nh.leg_length == Approx(0.35));
  CHECK(nh.step == Approx(0.007));
  CHECK(nh.turn == 0);
  // the Gough-Stewart's platform turns so that its attach points (radius 0.3 m) move about as far
  const Model gs = read_robot_text(robot_text("gough_stewart"), "gough_stewart.yaml");
  const Generated gg = generate(gs, {}, "x");
  REQUIRE(static_state_at(*gg.derivation, gs.home.p, gs.home.R, in, why, leg));
  const NearHome gh = near_home(*gg.derivation, in);
  CHECK(gh.step == Approx(0.02 * gh.leg_length));
  CHECK(gh.turn == Approx(std::min(0.05, gh.step / 0.3)));
  // 5 mm below the biglide's reach: home closes, a pose 1 cm from it does not
  CHECK(home_error(replaced(biglide, "p: [0, 0.125, 0]", "p: [0, 0.245, 0]")) ==
        "robot.yaml:8:5: leg leg1 does not close at a pose near home, 0.0105 m from it (the near-home poses are "
        "seeded: each in-plane coordinate of p within 0.014 m of home, 2% of the shortest leg (0.7 m at home)): "
        "its last element is too short to reach the tip; move home: further inside the workspace");
}

TEST_CASE("a nacelle's home that its legs cannot reach, or where a leg is singular, is an error at that leg") {
  const std::string h4 = robot_text("h4");
  CHECK(home_error(h4) == "no error");
  // the nacelle 1.5 m below the base: out of every leg's reach (lp + la = 1.1 m)
  CHECK(home_error(replaced(h4, "home: {p: [0, 0, -0.70]", "home: {p: [0, 0, -1.5]")) ==
        "robot.yaml:28:5: leg leg1 does not close at the home pose: it cannot reach its tip (the tip is out of "
        "its workspace)");
  // p moved towards legs 1 and 2 (right part): they reach their tips, leg3's (left part, at
  // J_left + b = p - (L/2) x + b) is 0.82 m from the circle of its elbow, la = 0.8
  CHECK(home_error(replaced(h4, "home: {p: [0, 0, -0.70]", "home: {p: [0.45, 0.45, -0.8]")) ==
        "robot.yaml:50:5: leg leg3 does not close at the home pose: it cannot reach its tip (the tip is out of "
        "its workspace)");
  // leg1 (right part) stretched straight down at home: x = [1, 0, 0], L = 0.125, b = [0.0625, 0, 0] put its
  // tip p + b + (L/2) x at [0.25, 0, -1], right below its base [0.25, 0, 0], at lp + la = 0.25 + 0.75
  std::string singular = replaced(h4, "Ln: 0.12", "Ln: 0.125");
  singular = replaced(singular, "x: [0.707106781186548, 0.707106781186548, 0]", "x: [1, 0, 0]");
  singular = replaced(singular, "home: {p: [0, 0, -0.70]", "home: {p: [0.125, 0, -1]");
  singular = replaced(singular, "base: [0.275, 0, 0]", "base: [0.25, 0, 0]");
  singular = replaced(singular, "attach: [0.06, 0, 0]", "attach: [0.0625, 0, 0]");
  singular = replaced(singular, "name: p1, type: bar, length: lp", "name: p1, type: bar, length: 0.25");
  singular = replaced(singular, "name: a1, type: bar, length: la", "name: a1, type: bar, length: 0.75");
  CHECK(home_error(singular) == "robot.yaml:28:5: leg leg1 is singular at the home pose (|x_a1 . y_p1| < 1e-9)");
  // a home at the edge of leg1's workspace: home closes, a pose near it (p moved, x turned about the axis) does not
  CHECK(home_error(replaced(h4, "home: {p: [0, 0, -0.70]", "home: {p: [0, 0, -1.0805]")) ==
        "robot.yaml:28:5: leg leg1 does not close at a pose near home, 0.0241 m and 1.23 degrees from it (the "
        "near-home poses are seeded: each coordinate of p within 0.022 m of home, 2% of the shortest leg (1.1 m at "
        "home), x turned about the axis by up to 2.86 degrees): it cannot reach its tip (the tip is out of its "
        "workspace); move home: further inside the workspace");
}
