// Robot-file reader: a valid file gives the expected Model; every class of
// mistake gives FILE:LINE:COL: message (the expected text, exactly located).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <cmath>

#include "model/error.hpp"
#include "model/exact.hpp"
#include "derive/derivation.hpp"
#include "model/read_robot.hpp"
#include "test_support.hpp"

using namespace kedyn;

namespace {

std::string error_of(const std::string& text) {
  try {
    read_robot_text(text, "robot.yaml");
  } catch (const RobotFileError& e) {
    return e.formatted();
  }
  return "no error";
}

const std::string minimal = R"(robot: r
plane: [0, 0, 1]
parameters: {l: 0.5}
platform: {kind: point}
legs:
  - name: leg1
    base: [0, 0, 0]
    elements:
      - {name: p1, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint}}
      - {name: a1, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}}
  - name: leg2
    base: [0.2, 0, 0]
    elements:
      - {name: p2, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}, actuator: {mobility: joint}}
      - {name: a2, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}}
)";

}  // namespace

TEST_CASE("the five-bar file is read into the expected model") {
  const Model m = read_robot_text(robot_text("five_bar"), "five_bar.yaml");
  CHECK(m.robot == "five_bar");
  CHECK(m.plane_axis == 2);
  REQUIRE(m.parameters.size() == 10);
  CHECK(m.parameters[0].name == "g0");
  CHECK(m.parameters[1].name == "lp");
  CHECK(m.parameters[1].value == 0.15);
  REQUIRE(m.legs.size() == 2);
  CHECK(m.legs[1].elements[0].name == "p2");
  CHECK(m.legs[0].elements[0].actuator.has_value());
  CHECK_FALSE(m.legs[0].elements[1].actuator.has_value());
  CHECK(m.platform.kind == PlatformKind::point);
  CHECK(to_double(m.legs[1].base[0]) == 0.10);
  CHECK(m.home.given);
}

TEST_CASE("decimal literals are exact doubles, not CLN floats") {
  const Model m = read_robot_text(replaced(minimal, "length: l,", "length: 0.1*l + 0.15,"), "robot.yaml");
  const ex len = m.legs[0].elements[0].length;
  GiNaC::exmap v{{m.parameters[0].symbol, exact_from_double(0.5)}};
  CHECK(to_double(len.subs(v)) == 0.1 * 0.5 + 0.15);
  CHECK(GiNaC::is_a<GiNaC::numeric>(exact_from_double(0.15)));
  CHECK(ex_to<GiNaC::numeric>(exact_from_double(0.15)).is_rational());
}

TEST_CASE("malformed files are located and explained") {
  CHECK(error_of(minimal) == "no error");
  CHECK(error_of("robot: [unclosed\n") == "robot.yaml:2:1: invalid YAML: end of sequence flow not found");
  CHECK(error_of(replaced(minimal, "length: l, joint", "lenght: l, joint")) ==
        "robot.yaml:9:31: unknown key 'lenght' in element (did you mean 'length'?)");
  CHECK(error_of(replaced(minimal, "robot: r\n", "")) == "robot.yaml:1:1: robot file: missing required key 'robot'");
  CHECK(error_of(replaced(minimal, "length: l, joint", "length: l2, joint")) ==
        "robot.yaml:9:39: unknown parameter 'l2' (declare it under parameters:)");
  CHECK(error_of(replaced(minimal, "length: l, joint", "length: l*, joint")) ==
        "robot.yaml:9:39: cannot parse expression 'l*': unexpected token, got: EOF");
  CHECK(error_of(replaced(minimal, "length: l, joint", "length: -l, joint")) ==
        "robot.yaml:9:39: element p1 length must be positive (it is -0.500000)");
  CHECK(error_of(replaced(minimal, "base: [0, 0, 0]", "base: [0, 0]")) ==
        "robot.yaml:7:11: leg leg1 base must be a list of 3 numbers");
  CHECK(error_of(replaced(minimal, "axis: [0, 0, 1]}, actuator", "axis: [0, 0, 0]}, actuator")) ==
        "robot.yaml:9:72: joint axis must not be zero");
  CHECK(error_of(replaced(minimal, "name: a2", "name: a1")) ==
        "robot.yaml:15:16: duplicate element name 'a1' (element names are unique robot-wide)");
  CHECK(error_of(replaced(minimal, "name: leg2", "name: leg1")) == "robot.yaml:11:11: duplicate leg name 'leg1'");
  CHECK(error_of(replaced(minimal, "{mobility: joint}}\n      - {name: a1", "{mobility: d}}\n      - {name: a1")) ==
        "robot.yaml:9:105: element p1 has a constant length: mobility d needs a telescopic element");
  CHECK(error_of(replaced(minimal, "kind: point", "kind: pointy")) ==
        "robot.yaml:4:18: unknown platform kind 'pointy' (point, translating, spatial or nacelle)");
  CHECK(error_of(replaced(minimal, "{l: 0.5}", "{Pi: 0.5}")) == "robot.yaml:3:14: parameter name 'Pi' is reserved");
  CHECK(error_of(replaced(minimal, "{l: 0.5}", "{l: 0.5, l: 1}")) == "robot.yaml:3:22: duplicate parameter 'l'");
  CHECK(error_of(replaced(minimal, "{l: 0.5}", "{l: abc}")) == "robot.yaml:3:17: parameter 'l' must be a numeric literal");
  CHECK(error_of(replaced(minimal, "length: l, joint", "length: sin(l), joint")) ==
        "robot.yaml:9:39: in 'sin(l)': function sin of a parameter cannot reach the kernel (only sqrt can); use a "
        "literal or --bake");
  CHECK(error_of(replaced(minimal, "type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}, actuator",
                          "type: spindle, length: l, joint: {kind: revolute, axis: [0, 0, 1]}, actuator")) ==
        "robot.yaml:9:60: a spindle element is driven through cardans: give it joint: {kind: cardan, axis: [..]}");
  CHECK(error_of(replaced(minimal, "plane: [0, 0, 1]", "plane: [0, 1, 1]")) ==
        "robot.yaml:2:8: plane normal must be a coordinate axis (+-e_x, +-e_y or +-e_z)");
  CHECK(error_of(replaced(replaced(minimal, ", actuator: {mobility: joint}}", "}"), ", actuator: {mobility: joint}}", "}")) ==
        "robot.yaml:6:3: the robot has no actuator");
}

TEST_CASE("home branches choose each leg's working mode, one entry of 1 or -1 per leg") {
  const std::string with_home = minimal + "home: {p: [0.1, 0.6, 0], branches: [1, -1]}\n";
  CHECK(error_of(with_home) == "no error");
  const Model m = read_robot_text(with_home, "robot.yaml");
  CHECK(m.home.branches == std::vector<int>{1, -1});
  CHECK(error_of(replaced(with_home, "branches: [1, -1]", "branches: [1]")) ==
        "robot.yaml:16:36: home branches must be a list of 2 entries, one per leg, each 1 or -1");
  CHECK(error_of(replaced(with_home, "branches: [1, -1]", "branches: [1, 0]")) ==
        "robot.yaml:16:40: home branches: each entry is 1 or -1");
  CHECK(error_of(replaced(with_home, "branches: [1, -1]", "branchs: [1, -1]")) ==
        "robot.yaml:16:26: unknown key 'branchs' in home (did you mean 'branches'?)");
}

TEST_CASE("masses, types and empty robots") {
  const std::string with_part = replaced(minimal, "actuator: {mobility: joint}}\n      - {name: a1",
                                         "actuator: {mobility: joint}, parts: [{mass: M, com: 0.1}]}\n      - {name: a1");
  CHECK(error_of(replaced(with_part, "{l: 0.5}", "{l: 0.5, M: 0}")) == "robot.yaml:9:128: part mass must be positive (it is 0.000000)");
  CHECK(error_of(replaced(with_part, "mass: M", "mass: [1, 2]")) == "robot.yaml:9:128: part mass must be a number or an expression");
  CHECK(error_of(replaced(replaced(with_part, "{l: 0.5}", "{l: 0.5, M: 1}"), "com: 0.1", "com: [0.1, 0]")) ==
        "robot.yaml:9:136: com must be a number or [c, e1, e2]");
  const std::string no_legs = minimal.substr(0, minimal.find("legs:")) + "legs: []\n";
  CHECK(error_of(no_legs) == "robot.yaml:5:7: legs must be a non-empty list");
}

TEST_CASE("a non-unit axis is normalised with a warning") {
  std::vector<std::string> warnings;
  const Model m = read_robot_text(replaced(minimal, "axis: [0, 0, 1]}, actuator", "axis: [0, 0, 2]}, actuator"),
                                  "robot.yaml", &warnings);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "robot.yaml:9:72: warning: joint axis is not a unit vector; it is normalised");
  CHECK(to_double(m.legs[0].elements[0].joint.axis[2]) == 1.0);
}

TEST_CASE("under plane:, every point and direction of the robot lies in the plane") {
  const std::string with_home = minimal + "home: {p: [0.1, 0.6, 0]}\n";
  CHECK(error_of(with_home) == "no error");
  CHECK(error_of(replaced(with_home, "p: [0.1, 0.6, 0]", "p: [0.1, 0.6, 0.05]")) ==
        "robot.yaml:16:22: home p is out of the plane by 0.05 m (under plane:, every point of the robot has z = 0)");
  CHECK(error_of(replaced(with_home, "base: [0.2, 0, 0]", "base: [0.2, 0, -l/10]")) ==
        "robot.yaml:12:11: the base point of leg leg2 is out of the plane by -0.05 m (under plane:, every point of "
        "the robot has z = 0)");
  // a slider across the plane: no leg could close in 3-D
  const std::string slider = replaced(with_home, "{name: a1, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}}",
                                      "{name: s1, type: telescopic, joint: {kind: fixed, direction: [1, 0, 0]}}\n"
                                      "      - {name: a1, type: bar, length: l, joint: {kind: revolute, axis: [0, 0, 1]}}");
  CHECK(error_of(slider) == "no error");
  CHECK(error_of(replaced(slider, "direction: [1, 0, 0]", "direction: [1, 0, 0.1]")) ==
        "robot.yaml:10:70: under plane:, a fixed joint's direction must lie in the plane: its z component must be 0 "
        "(it is 0.1)");
  CHECK(error_of(replaced(minimal, "axis: [0, 0, 1]}, actuator", "axis: [0, 1, 0]}, actuator")) ==
        "robot.yaml:9:72: under plane:, a revolute axis must be the plane normal");
}

TEST_CASE("under plane:, a revolute tip turns about the plane normal") {
  const std::string spatial = replaced(replaced(minimal, "platform: {kind: point}", "platform: {kind: spatial}"),
                                       "base: [0, 0, 0]\n", "base: [0, 0, 0]\n    tip: {kind: revolute, axis: [0, 0, 1]}\n");
  CHECK(error_of(spatial) == "no error");
  CHECK(error_of(replaced(spatial, "tip: {kind: revolute, axis: [0, 0, 1]}", "tip: {kind: revolute, axis: [1, 0, 0]}")) ==
        "robot.yaml:8:33: under plane:, a revolute axis must be the plane normal");
  CHECK(error_of(replaced(spatial, "base: [0, 0, 0]\n", "base: [0, 0, 0]\n    attach: [0, 0.1, 0.01]\n")) ==
        "robot.yaml:8:13: the attach point of leg leg1 is out of the plane by 0.01 m (under plane:, every point of "
        "the robot has z = 0)");
  // without an axis, the tip's axis is the normal, whichever it is
  std::string about_y = replaced(replaced(spatial, "plane: [0, 0, 1]", "plane: [0, 1, 0]"),
                                 "tip: {kind: revolute, axis: [0, 0, 1]}", "tip: {kind: revolute}");
  for (int joint = 0; joint < 4; ++joint) about_y = replaced(about_y, "axis: [0, 0, 1]", "axis: [0, 1, 0]");
  const Model m = read_robot_text(about_y, "robot.yaml");
  CHECK(to_double(m.legs[0].tip.axis[1]) == 1.0);
  CHECK(to_double(m.legs[0].tip.axis[2]) == 0.0);
}

TEST_CASE("a unit vector written to 6 decimals is normalised without a warning") {
  const std::string spatial_axes = replaced(minimal, "plane: [0, 0, 1]\n", "");
  for (const char* axis : {"[0.707107, 0, 0.707107]", "[0, 0, 1.0000009]", "[0, 0, 0.9999991]"}) {
    INFO(axis);
    std::vector<std::string> warnings;
    const Model m = read_robot_text(
        replaced(spatial_axes, "axis: [0, 0, 1]}, actuator", std::string("axis: ") + axis + "}, actuator"), "robot.yaml",
        &warnings);
    CHECK(warnings.empty());
    const Vec3& a = m.legs[0].elements[0].joint.axis;
    CHECK(std::sqrt(to_double(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])) == Approx(1).epsilon(1e-15));
  }
  // off by more than 1e-6: normalised with a warning
  std::vector<std::string> warnings;
  read_robot_text(replaced(spatial_axes, "axis: [0, 0, 1]}, actuator", "axis: [0, 0, 1.0000011]}, actuator"), "robot.yaml",
                  &warnings);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "robot.yaml:8:72: warning: joint axis is not a unit vector; it is normalised");
}

TEST_CASE("a nacelle is read into its parts, links, tool and home x") {
  const Model m = read_robot_text(robot_text("quattro"), "quattro.yaml");
  CHECK(m.platform.kind == PlatformKind::nacelle);
  const Nacelle& nc = m.platform.nacelle;
  CHECK(to_double(nc.axis[2]) == 1.0);
  CHECK(to_double(nc.length.subs(GiNaC::exmap{{m.parameters[3].symbol, exact_from_double(0.12)}})) == 0.12);
  REQUIRE(nc.links.size() == 2);
  CHECK(to_double(nc.links[0].offset[1]) == 0.0);
  CHECK(to_double(nc.links[1].offset[1]) == 0.05);
  CHECK(m.legs[0].part == 1);   // right
  CHECK(m.legs[2].part == -1);  // left
  CHECK(m.home.x[0] == Approx(std::sqrt(0.5)));
  CHECK(m.home.x[1] == Approx(std::sqrt(0.5)));
  // a single link without offset, no tool: the defaults
  const Model h4 = read_robot_text(replaced(robot_text("h4"), "  tool: {inertia: It}\n", ""), "h4.yaml");
  CHECK(h4.platform.nacelle.links.size() == 1);
  CHECK(h4.platform.nacelle.tool_inertia.is_zero());
  CHECK(to_double(h4.platform.nacelle.tool_ratio) == 1.0);
}

TEST_CASE("nacelle mistakes are located and explained") {
  const std::string h4 = robot_text("h4");
  const std::string quattro = robot_text("quattro");
  CHECK(error_of(h4) == "no error");
  CHECK(error_of(quattro) == "no error");
  // a leg of a nacelle ends on one part, left or right
  CHECK(error_of(replaced(h4, "    part: right\n", "")) ==
        "robot.yaml:28:5: leg leg1 of a nacelle needs part: left or right (the part its tip joins)");
  CHECK(error_of(replaced(h4, "part: right", "part: middle")) ==
        "robot.yaml:30:11: unknown nacelle part 'middle' (left or right)");
  CHECK(error_of(replaced(h4, "part: right", "part: [right]")) == "robot.yaml:30:11: leg part must be a scalar");
  // the axis: a constant non-zero direction
  CHECK(error_of(replaced(h4, "axis: [0, 0, 1]\n  length", "axis: [0, 0, 0]\n  length")) ==
        "robot.yaml:17:9: nacelle axis must not be zero");
  CHECK(error_of(replaced(h4, "axis: [0, 0, 1]\n  length", "axis: [0, 0, Ln]\n  length")) ==
        "robot.yaml:17:9: nacelle axis must be a constant vector (no parameters)");
  CHECK(error_of(replaced(h4, "  axis: [0, 0, 1]\n", "")) == "robot.yaml:16:3: platform: missing required key 'axis'");
  // home x: unit (normalised), perpendicular to the axis, only for a nacelle
  const std::string x_home = "x: [0.707106781186548, 0.707106781186548, 0]";
  CHECK(error_of(replaced(h4, x_home, "x: [0.6, 0, 0.8]")) ==
        "robot.yaml:26:29: home x must be perpendicular to the nacelle axis (x . axis = 0.8)");
  CHECK(error_of(replaced(h4, x_home, "x: [0, 0, 0]")) == "robot.yaml:26:29: home x must not be zero");
  CHECK(error_of(replaced(h4, x_home, "x: [1, 0]")) == "robot.yaml:26:29: home x must be a list of 3 numbers");
  // without x (default [1, 0, 0]) on a nacelle turning about x: at home:
  CHECK(error_of(replaced(replaced(h4, x_home + ", ", ""), "axis: [0, 0, 1]\n  length", "axis: [1, 0, 0]\n  length")) ==
        "robot.yaml:26:7: home x (default [1, 0, 0]) must be perpendicular to the nacelle axis (x . axis = 1)");
  // mass: and inertia: belong to the parts and the links
  CHECK(error_of(replaced(h4, "  kind: nacelle\n", "  kind: nacelle\n  mass: 1\n")) ==
        "robot.yaml:17:3: a nacelle has no mass of its own: give its parts' and links' masses (parts:, links:)");
  CHECK(error_of(replaced(h4, "  kind: nacelle\n", "  kind: nacelle\n  inertia: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n")) ==
        "robot.yaml:17:3: a nacelle has no inertia of its own: give its links' inertias and the tool's (links:, tool:)");
  // links: at least one; every link after the first has an offset; the first one's is 0
  CHECK(error_of(replaced(h4, "  links:\n    - {mass: mc, inertia: mc*Ln^2/12}\n", "")) ==
        "robot.yaml:16:3: platform: missing required key 'links'");
  CHECK(error_of(replaced(h4, "  links:\n    - {mass: mc, inertia: mc*Ln^2/12}\n", "  links: []\n")) ==
        "robot.yaml:22:10: a nacelle needs at least one link: links: [{mass: ..., inertia: ...}, ...]");
  CHECK(error_of(replaced(quattro, "{offset: [0, 0.05, 0], mass: mc2", "{mass: mc2")) ==
        "robot.yaml:19:7: nacelle link 2 needs offset: (its midpoint's offset from p, world frame; only the first "
        "link's midpoint is p)");
  CHECK(error_of(replaced(quattro, "- {mass: mc, inertia", "- {offset: [0, 0.01, 0], mass: mc, inertia")) ==
        "robot.yaml:18:16: the first link's midpoint is p: its offset is 0");
  CHECK(error_of(replaced(h4, "- {mass: mc, inertia", "- {mas: mc, inertia")) ==
        "robot.yaml:23:8: unknown key 'mas' in nacelle link (did you mean 'mass'?)");
  // the parts, the tool
  CHECK(error_of(replaced(h4, "    right: {mass: mpart}\n", "")) ==
        "robot.yaml:20:5: nacelle parts: missing required key 'right'");
  CHECK(error_of(replaced(h4, "tool: {inertia: It}", "tool: {inertia: It, ratio: 0}")) ==
        "robot.yaml:24:30: tool ratio must not be zero");
  CHECK(error_of(replaced(h4, "length: Ln", "length: 0")) == "robot.yaml:18:11: nacelle length must be positive (it is 0.000000)");
  // a nacelle moves in space
  CHECK(error_of(replaced(h4, "gravity: [0, 0, -g0]\n", "gravity: [0, 0, -g0]\nplane: [0, 0, 1]\n")) ==
        "robot.yaml:17:9: a nacelle moves in space: remove plane:");
}

TEST_CASE("a nacelle's non-unit axis and home x are normalised with a warning") {
  const std::string h4 = robot_text("h4");
  std::vector<std::string> warnings;
  const Model m = read_robot_text(replaced(h4, "axis: [0, 0, 1]\n  length", "axis: [0, 0, 2]\n  length"), "robot.yaml",
                                  &warnings);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "robot.yaml:17:9: warning: nacelle axis is not a unit vector; it is normalised");
  CHECK(to_double(m.platform.nacelle.axis[2]) == 1.0);
  warnings.clear();
  const Model mx = read_robot_text(replaced(h4, "x: [0.707106781186548, 0.707106781186548, 0]", "x: [2, 2, 0]"),
                                   "robot.yaml", &warnings);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "robot.yaml:26:29: warning: home x is not a unit vector; it is normalised");
  CHECK(mx.home.x[0] == Approx(std::sqrt(0.5)));
  // six decimals pass quietly
  warnings.clear();
  read_robot_text(replaced(h4, "x: [0.707106781186548, 0.707106781186548, 0]", "x: [0.707107, 0.707107, 0]"),
                  "robot.yaml", &warnings);
  CHECK(warnings.empty());
}

TEST_CASE("nacelle keys on another platform kind, and other kinds' keys on a nacelle, are errors") {
  const std::string delta = robot_text("delta");
  for (const char* key : {"axis: [0, 0, 1]", "length: 0.1", "parts: {}", "links: []"}) {
    INFO(key);
    const std::string name = std::string(key).substr(0, std::string(key).find(':'));
    CHECK(error_of(replaced(delta, "{kind: translating, mass: mP}",
                            std::string("{kind: translating, mass: mP, ") + key + "}")) ==
          "robot.yaml:11:41: " + name + ": is for a nacelle platform (kind: nacelle)");
  }
  CHECK(error_of(replaced(delta, "    base: [0.20, 0, 0]\n", "    base: [0.20, 0, 0]\n    part: left\n")) ==
        "robot.yaml:16:5: part: is for a leg of a nacelle platform");
  CHECK(error_of(replaced(delta, "home: {p: [0, 0, -0.45], ", "home: {p: [0, 0, -0.45], x: [1, 0, 0], ")) ==
        "robot.yaml:12:26: home x needs a nacelle platform");
  // and a nacelle has no home R
  CHECK(error_of(replaced(robot_text("h4"), "home: {p: [0, 0, -0.70], ",
                          "home: {p: [0, 0, -0.70], R: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], ")) ==
        "robot.yaml:26:29: home R needs a spatial platform");
}

TEST_CASE("an actuator's zero: is a unit direction perpendicular to its joint axis, for mobility joint") {
  const std::string with_zero =
      replaced(minimal, "actuator: {mobility: joint}}\n      - {name: a1", "actuator: {mobility: joint, zero: [0, 2, 0]}}\n      - {name: a1");
  std::vector<std::string> warnings;
  const Model m = read_robot_text(with_zero, "robot.yaml", &warnings);
  const auto& zero = m.legs[0].elements[0].actuator->zero;
  REQUIRE(zero.has_value());
  CHECK(to_double((*zero)[0]) == 0.0);
  CHECK(to_double((*zero)[1]) == 1.0);  // normalised, with a warning
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "robot.yaml:9:118: warning: actuator zero is not a unit vector; it is normalised");
  CHECK_FALSE(m.legs[1].elements[0].actuator->zero.has_value());  // default: x at home
  CHECK(error_of(replaced(with_zero, "zero: [0, 2, 0]", "zero: [0, 0.6, 0.8]")) ==
        "robot.yaml:9:118: actuator zero must be perpendicular to the joint axis of p1");
  CHECK(error_of(replaced(with_zero, "zero: [0, 2, 0]", "zero: [0, 0, 0]")) ==
        "robot.yaml:9:118: actuator zero must not be zero");
  CHECK(error_of(replaced(with_zero, "zero: [0, 2, 0]", "zero: [l, 0, 0]")) ==
        "robot.yaml:9:118: actuator zero must be a constant vector (no parameters)");
  CHECK(error_of(replaced(with_zero, "zero: [0, 2, 0]", "zeros: [0, 1, 0]")) ==
        "robot.yaml:9:112: unknown key 'zeros' in actuator (did you mean 'zero'?)");
}

// The 4-axis Delta (docs/robot-file.md, "The 4-axis Delta"): a tool on a
// translating platform, turned by one screw leg through two cardans.
TEST_CASE("the 4-axis Delta's tool, cardans and screw: read, and every misuse located") {
  const std::string d4 = robot_text("delta4");
  const Model m = read_robot_text(d4, "delta4.yaml");
  REQUIRE(m.has_tool());
  CHECK(m.turns_about_axis());
  const Element& s4 = m.legs[3].elements[0];
  CHECK(s4.cardan);
  CHECK(s4.type == ElementType::telescopic);
  CHECK(s4.joint.kind == JointKind::cardan);
  CHECK(m.legs[3].tip.kind == JointKind::cardan);
  CHECK(GiNaC::is_a<GiNaC::symbol>(s4.slide.viscous));
  CHECK(GiNaC::is_a<GiNaC::symbol>(s4.parts[1].axial));
  CHECK(m.home.t == std::array<double, 3>{1, 0, 0});

  const std::string screw = "        type: screw          # telescopic and splined: x and d vary, its spin follows from the cardans\n";
  const std::string leg4 = d4.substr(d4.find("  - name: leg4"));
  CHECK(error_of(replaced(d4, "joint: {kind: cardan, axis: [0, 0, 1]}", "joint: {kind: universal}")) ==
        "robot.yaml:59:23: a screw element is driven through cardans: give it joint: {kind: cardan, axis: [..]}");
  CHECK(error_of(replaced(replaced(d4, screw, "        type: telescopic\n"), "{kind: cardan, axis", "{kind: cardan, axis")) ==
        "robot.yaml:59:23: a cardan joint drives a screw or spindle element (type: screw or spindle), not a telescopic");
  CHECK(error_of(replaced(d4, "    tip: {kind: cardan}      # to the tool, in phase with the base cardan\n", "")) ==
        "robot.yaml:56:9: leg leg4: a screw turns the tool through a second cardan: give the leg tip: {kind: cardan}");
  CHECK(error_of(replaced(d4, "tool: {axis: [0, 0, 1]", "tool: {axis: [0, 0, 0]")) ==
        "robot.yaml:19:16: tool axis must not be zero");
  CHECK(error_of(replaced(d4, "t: [1, 0, 0]", "t: [0.6, 0, 0.8]")) ==
        "robot.yaml:20:29: home t must be perpendicular to the tool axis (t . axis = 0.8)");
  CHECK(error_of(replaced(d4, "joint: {kind: cardan, axis: [0, 0, 1]}", "joint: {kind: cardan, axis: [0, 1, 0]}")) ==
        "robot.yaml:59:16: the cardan motor's axis of s4 must be the tool axis (the cardans are in phase only between "
        "parallel axes)");
  CHECK(error_of(replaced(d4, "      - name: s4\n",
                          "      - {name: f4, type: bar, length: 0.01, joint: {kind: fixed, direction: [0, 0, -1]}}\n"
                          "      - name: s4\n")) ==
        "robot.yaml:58:9: element s4 (joint: cardan) must be its leg's only element: the cardans join it to the base "
        "motor and to the tool");
  CHECK(error_of(replaced(d4, "  tool: {axis: [0, 0, 1], inertia: It, viscous: fvt}\n", "")) ==
        "robot.yaml:54:17: a cardan tip drives a tool: it needs a translating platform with tool:");
  CHECK(error_of(replaced(replaced(d4, leg4, ""), "branches: [-1, -1, -1, 1]", "branches: [-1, -1, -1]")) ==
        "robot.yaml:17:3: a tool: needs exactly one leg that drives it (a screw or spindle with cardans)");
  CHECK(error_of(replaced(replaced(d4, leg4, leg4 + replaced(replaced(leg4, "leg4", "leg5"), "s4", "s5")),
                          "branches: [-1, -1, -1, 1]", "branches: [-1, -1, -1, 1, 1]")) ==
        "robot.yaml:64:5: a tool is driven by exactly one cardan leg: legs leg4 and leg5 both are");
  CHECK(error_of(replaced(d4, "inertia: {perp: I1p, axial: I1a}", "inertia: [[I1a, 0, 0], [0, I1p, 0], [0, 0, I1p]]")) ==
        "robot.yaml:62:57: a shaft's parts are axisymmetric: inertia: {perp: .., axial: ..}");
  CHECK(error_of(replaced(d4, "actuator: {mobility: joint, rotor_inertia: Im", "actuator: {mobility: d, rotor_inertia: Im")) ==
        "robot.yaml:60:30: the motor of a cardan joint turns the tool: mobility joint (element s4)");
  CHECK(error_of(replaced(d4, "joint: {kind: cardan, axis: [0, 0, 1]}", "joint: {kind: cardan, axis: [0, 0, 1], viscous: 0.1}")) ==
        "robot.yaml:59:16: a cardan joint has no friction of its own: give the motor's under actuator:");
  CHECK(error_of(replaced(d4, "kind: translating", "kind: spatial")) ==
        "robot.yaml:19:3: tool: is for a translating platform (or, geared, for a nacelle)");
  CHECK(error_of(replaced(d4, "        slide: {viscous: fvs}\n", "")) == "no error");
  // a spindle (fixed length) would hold the tool cardan on a sphere: a located error of the leg structure
  const std::string spindle = replaced(replaced(replaced(d4, screw, "        type: spindle\n        length: 0.65\n"),
                                               "        slide: {viscous: fvs}\n", ""), "{at: output, mass: m2", "{at: input, mass: m2");
  REQUIRE(error_of(spindle) == "no error");
  try {
    derive(read_robot_text(spindle, "robot.yaml"));
    FAIL("a spindle leg derived");
  } catch (const RobotFileError& e) {
    CHECK(e.formatted() ==
          "robot.yaml:52:5: leg leg4 does not fit the supported leg structures: its spindle s4 has a fixed length, which "
          "would hold the tool cardan on a sphere about the base cardan; only a screw (telescopic) shaft leaves the "
          "platform free (supported: fixed elements, then one revolute or slider rate, then a last element whose "
          "direction is free)");
  }
}
