// The robot as read from its file: a constant description, kept apart from
// the derivation's scratch (the Model/Data split of Pinocchio). Every number
// is a GiNaC expression in the parameter symbols; geometry that the kinematics
// relies on (axes, directions, plane) is numeric and normalised by the reader.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace kedyn {

using GiNaC::ex;
using Vec3 = std::array<ex, 3>;
using Mat3 = std::array<Vec3, 3>;

struct SourcePos {
  int line = 0;  // 1-based; 0 = unknown
  int col = 0;   // 1-based
};

enum class ElementType { bar, telescopic };
// cardan: a base motor about axis z driving the element through a cardan
// (docs/robot-file.md, "The 4-axis Delta"); as a tip, the second cardan.
enum class JointKind { revolute, universal, spherical, fixed, cardan };
enum class PlatformKind { point, translating, spatial, nacelle };
enum class Mobility { joint, d };

struct Friction {
  ex viscous = 0;
  ex coulomb = 0;
};

struct Joint {
  JointKind kind = JointKind::revolute;
  Vec3 axis{0, 0, 1};       // revolute: unit world axis z
  Vec3 direction{1, 0, 0};  // fixed: unit world direction x
  Friction friction;
  SourcePos pos;
};

struct Actuator {
  Mobility mobility = Mobility::joint;
  ex rotor_inertia = 0;  // kg m^2 (joint) or kg (d)
  Friction friction;
  // mobility joint: the direction, unit and perpendicular to the joint axis,
  // from which the joint angle is measured; absent: the element's x at home.
  std::optional<Vec3> zero;
  SourcePos pos;
};

struct Part {
  bool at_output = false;
  ex mass = 0;
  ex com = 0;            // c along x, from A (input) or back from B (output)
  ex ecc1 = 0, ecc2 = 0; // e = ecc1 (z x x) + ecc2 z (revolute elements only)
  bool full_inertia = false;
  ex perp = 0, axial = 0;                      // axisymmetric central inertia
  Mat3 tensor{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 0, 0}};  // element frame (x, z x x, z)
  SourcePos pos;
};

struct Element {
  std::string name;
  ElementType type = ElementType::bar;
  ex length = 0;  // bar only: constant length d
  Joint joint;
  std::optional<Actuator> actuator;
  std::vector<Part> parts;
  // type screw (telescopic) or spindle (bar) with joint cardan: its spin
  // theta_dot follows from the two in-phase cardans and the tool direction
  // (docs/method.md, "The cardan-driven shaft"); slide: friction on d_dot.
  bool cardan = false;
  Friction slide;
  SourcePos pos;
};

struct Tip {
  JointKind kind = JointKind::spherical;
  Vec3 axis{0, 0, 1};
  Friction friction;
};

struct Leg {
  std::string name;
  Vec3 base{0, 0, 0};
  Vec3 attach{0, 0, 0};  // platform frame (spatial) or world offset (translating, nacelle)
  int part = 0;          // nacelle: the part the leg ends on, -1 left or +1 right
  Tip tip;
  std::vector<Element> elements;
  SourcePos pos;
};

// The articulated nacelle (H4 family, docs/robot-file.md): two translating
// parts joined by parallel links that turn about the fixed axis z.
struct NacellePart {
  ex mass = 0;
  Vec3 com{0, 0, 0};  // offset from the part's joint of the first link (no effect: the part translates)
};

struct NacelleLink {
  Vec3 offset{0, 0, 0};  // world offset of the link's midpoint from p (first link: 0)
  ex mass = 0;
  ex inertia = 0;        // about z through the midpoint
  SourcePos pos;
};

struct Nacelle {
  Vec3 axis{0, 0, 1};  // z, unit
  ex length = 0;       // L, joint to joint on every link
  NacellePart left, right;
  std::vector<NacelleLink> links;
  ex tool_inertia = 0;  // about z through p, spinning at ratio * theta_dot
  ex tool_ratio = 1;
};

// A tool on a translating platform (docs/robot-file.md, "The 4-axis
// Delta"): it turns about a platform-fixed axis z, driven by the one cardan
// leg; its direction t (unit, perpendicular to z) is part of the pose.
struct Tool {
  bool present = false;
  Vec3 axis{0, 0, 1};  // z, unit
  ex inertia = 0;      // about z
  Friction bearing;    // on psi_dot, between the tool and the platform
  SourcePos pos;
};

struct Platform {
  PlatformKind kind = PlatformKind::point;
  ex mass = 0;
  Mat3 inertia{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 0, 0}};  // central, platform frame
  Friction joint;  // point platform: revolute about n between the legs' last elements;
                   // nacelle: every link revolute
  Nacelle nacelle;
  Tool tool;  // translating only
  SourcePos pos;
};

struct Parameter {
  std::string name;
  double value = 0;
  GiNaC::symbol symbol;
};

struct Home {
  std::array<double, 3> p{0, 0, 0};
  std::array<std::array<double, 3>, 3> R{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::array<double, 3> x{1, 0, 0};  // nacelle: the links' direction, unit and perpendicular to the axis
  std::array<double, 3> t{1, 0, 0};  // tool: its direction, unit and perpendicular to the tool axis
  // Working mode per leg, +1 or -1 (home: branches): a revolute leg's rate
  // element turns to the left (+1) or right of the line from its joint to the
  // tip, seen along the joint axis; a slider takes its shorter (+1) or longer
  // stroke; a strut has one solution. Empty: +1 for every leg.
  std::vector<int> branches;
  bool given = false;
  SourcePos pos;  // the home: key, where the numerical self-check's findings point
};

struct Model {
  std::string file;  // as given on the command line, for messages
  std::string robot;
  std::string description;
  Vec3 gravity{0, 0, ex(-981) / 100};
  int plane_axis = -1;  // -1: spatial motion; else k with n = +-e_k
  std::vector<Parameter> parameters;
  Platform platform;
  std::vector<Leg> legs;
  Home home;
  SourcePos robot_pos;

  bool planar() const { return plane_axis >= 0; }
  // A rotation about a fixed axis besides the translation: the nacelle's
  // links or the tool; one more row (axis_row) in the motion basis.
  bool has_tool() const { return platform.kind == PlatformKind::translating && platform.tool.present; }
  bool turns_about_axis() const { return platform.kind == PlatformKind::nacelle || has_tool(); }
  // That axis, the direction that turns about it at home, and its state entry.
  const Vec3& turning_axis() const { return has_tool() ? platform.tool.axis : platform.nacelle.axis; }
  const std::array<double, 3>& turning_home() const { return has_tool() ? home.t : home.x; }
  const char* turning_state() const { return has_tool() ? "platform.t" : "platform.x"; }
};

// Elements of all legs in file order, with their leg index.
struct ElementRef {
  int leg;
  int index;  // within the leg
  const Element* element;
};
std::vector<ElementRef> elements_in_order(const Model& m);

}  // namespace kedyn
