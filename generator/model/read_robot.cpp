#include "model/read_robot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "model/error.hpp"
#include "model/exact.hpp"
#include "model/expression.hpp"

namespace kedyn {
namespace {

using GiNaC::numeric;

SourcePos pos_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

class Reader {
 public:
  Reader(std::string file, std::vector<std::string>* warnings)
      : file_(std::move(file)), warnings_(warnings) {}

  [[noreturn]] void fail(SourcePos pos, const std::string& msg) const {
    throw RobotFileError(file_, pos, msg);
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const { fail(pos_of(n), msg); }
  void warn(const YAML::Node& n, const std::string& msg) const {
    if (!warnings_) return;
    const SourcePos p = pos_of(n);
    warnings_->push_back(file_ + ":" + std::to_string(p.line) + ":" + std::to_string(p.col) +
                         ": warning: " + msg);
  }

  // A YAML mapping whose keys are checked against the allowed set: unknown
  // keys (with a did-you-mean) and duplicates are errors.
  class Map {
   public:
    Map(const Reader& r, const YAML::Node& node, const std::string& what,
        std::initializer_list<const char*> allowed)
        : r_(r), node_(node), what_(what) {
      if (!node.IsMap()) r.fail(node, what + " must be a mapping");
      std::set<std::string> seen;
      for (const auto& kv : node) {
        const std::string key = kv.first.as<std::string>();
        if (!seen.insert(key).second) r.fail(kv.first, "duplicate key '" + key + "' in " + what);
        bool ok = false;
        for (const char* a : allowed) ok = ok || key == a;
        if (!ok) {
          std::string best;
          size_t best_d = 3;
          for (const char* a : allowed) {
            const size_t d = edit_distance(key, a);
            if (d < best_d) best_d = d, best = a;
          }
          std::string msg = "unknown key '" + key + "' in " + what;
          if (!best.empty()) msg += " (did you mean '" + best + "'?)";
          r.fail(kv.first, msg);
        }
        entries_.emplace_back(key, kv.second);
        keys_.emplace_back(key, kv.first);
      }
    }
    bool has(const std::string& key) const { return find(key) != nullptr; }
    YAML::Node get(const std::string& key) const {
      const YAML::Node* n = find(key);
      return n ? *n : YAML::Node();
    }
    YAML::Node required(const std::string& key) const {
      const YAML::Node* n = find(key);
      if (!n) r_.fail(node_, what_ + ": missing required key '" + key + "'");
      return *n;
    }
    const std::vector<std::pair<std::string, YAML::Node>>& entries() const { return entries_; }
    YAML::Node key_node(const std::string& key) const {
      for (const auto& kv : keys_)
        if (kv.first == key) return kv.second;
      return node_;
    }
    const YAML::Node& node() const { return node_; }

   private:
    const YAML::Node* find(const std::string& key) const {
      for (const auto& kv : entries_)
        if (kv.first == key) return &kv.second;
      return nullptr;
    }
    const Reader& r_;
    YAML::Node node_;
    std::string what_;
    std::vector<std::pair<std::string, YAML::Node>> entries_;
    std::vector<std::pair<std::string, YAML::Node>> keys_;
  };

  std::string scalar(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, what + " must be a scalar");
    return n.Scalar();
  }

  std::string identifier(const YAML::Node& n, const std::string& what) const {
    const std::string s = scalar(n, what);
    static const std::regex ident("[A-Za-z_][A-Za-z0-9_]*");
    if (!std::regex_match(s, ident)) fail(n, what + " '" + s + "' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)");
    return s;
  }

  ex expr(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, what + " must be a number or an expression");
    return parse_expression(n.Scalar(), pos_of(n), ctx_);
  }

  // The value of an expression at the parameters' defaults.
  double at_defaults(const ex& e) const {
    GiNaC::exmap values;
    for (const auto& p : model_->parameters) values[p.symbol] = exact_from_double(p.value);
    return to_double(e.subs(values));
  }

  ex positive_expr(const YAML::Node& n, const std::string& what, bool allow_zero) const {
    ex e = expr(n, what);
    const double v = at_defaults(e);
    if (!(allow_zero ? v >= 0 : v > 0))
      fail(n, what + " must be " + (allow_zero ? "non-negative" : "positive") + " (it is " +
                  std::to_string(v) + ")");
    return e;
  }

  Vec3 vec3(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, what + " must be a list of 3 numbers");
    return {expr(n[0], what), expr(n[1], what), expr(n[2], what)};
  }

  // A direction: constant, non-zero, normalised; with a warning only when
  // its length is off 1 by more than 1e-6 (relative), so that unit vectors
  // written to 6 decimals, [0.707107, 0.707107, 0], pass quietly.
  Vec3 unit_vec3(const YAML::Node& n, const std::string& what) const {
    Vec3 v = vec3(n, what);
    double norm2 = 0;
    for (auto& c : v) {
      if (!GiNaC::is_a<numeric>(c.evalf()) || has_symbols(c)) fail(n, what + " must be a constant vector (no parameters)");
      const double d = to_double(c);
      norm2 += d * d;
    }
    if (norm2 == 0) fail(n, what + " must not be zero");
    if (std::fabs(norm2 - 1) > 1e-12) {
      if (std::fabs(std::sqrt(norm2) - 1) > 1e-6) warn(n, what + " is not a unit vector; it is normalised");
      const ex norm = GiNaC::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      for (auto& c : v) c = c / norm;
    }
    return v;
  }

  Mat3 mat3(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, what + " must be a 3x3 list of lists");
    Mat3 m;
    for (int i = 0; i < 3; ++i) m[i] = vec3(n[i], what + " row");
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < i; ++j)
        if (!(m[i][j] - m[j][i]).expand().is_zero()) fail(n, what + " must be symmetric");
    return m;
  }

  Friction friction(const Map& m, const std::string& what) const {
    Friction f;
    if (m.has("viscous")) f.viscous = positive_expr(m.get("viscous"), what + " viscous", true);
    if (m.has("coulomb")) f.coulomb = positive_expr(m.get("coulomb"), what + " coulomb", true);
    return f;
  }

  // Under plane:, the robot lies in the plane through the origin normal to
  // n: every point's n component is 0 (the kernel drops it, so a point off
  // the plane would make legs that close in the plane but not in 3-D).
  void point_in_plane(const Model& m, const YAML::Node& n, const Vec3& v, const std::string& what) const {
    if (!m.planar()) return;
    const double off = at_defaults(v[m.plane_axis]);
    if (std::fabs(off) > 1e-12)
      fail(n, fmt::format("{} is out of the plane by {:g} m (under plane:, every point of the robot has {} = 0)", what,
                          off, "xyz"[m.plane_axis]));
  }

  // A unit axis along +-n.
  static bool along_normal(const Model& m, const Vec3& axis) {
    return std::fabs(std::fabs(to_double(axis[m.plane_axis])) - 1) <= 1e-12;
  }

  Model read(const YAML::Node& root) {
    Model m;
    model_ = &m;
    m.file = file_;
    ctx_.file = file_;
    if (!root.IsMap()) fail(root, "a robot file must be a YAML mapping");
    // parameters first: every expression may use them
    std::set<std::string> top_seen;
    for (const auto& kv : root) {
      const std::string key = kv.first.as<std::string>();
      if (!top_seen.insert(key).second) fail(kv.first, "duplicate key '" + key + "'");
    }
    if (root["parameters"] && !root["parameters"].IsNull()) {
      const YAML::Node params = root["parameters"];
      if (!params.IsMap()) fail(params, "parameters must be a mapping of names to numbers");
      std::set<std::string> seen;
      for (const auto& kv : params) {
        const std::string name = identifier(kv.first, "parameter name");
        if (is_reserved_name(name)) fail(kv.first, "parameter name '" + name + "' is reserved");
        if (!seen.insert(name).second) fail(kv.first, "duplicate parameter '" + name + "'");
        const std::string text = scalar(kv.second, "parameter '" + name + "'");
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(v))
          fail(kv.second, "parameter '" + name + "' must be a numeric literal");
        m.parameters.push_back({name, v, GiNaC::symbol(name)});
        ctx_.parameters[name] = m.parameters.back().symbol;
        ctx_.defaults[name] = exact_from_double(v);
      }
    }
    const Map top(*this, root, "robot file",
                  {"robot", "description", "gravity", "plane", "parameters", "platform", "legs", "home"});
    m.robot = identifier(top.required("robot"), "robot");
    if (is_reserved_name(m.robot)) fail(top.get("robot"), "robot name '" + m.robot + "' is reserved");
    m.robot_pos = pos_of(top.get("robot"));
    if (top.has("description")) {
      // printed in comments of the kernel: one line, no control characters
      for (char c : scalar(top.get("description"), "description")) {
        if (c == '\n' || c == '\t' || c == '\r') c = ' ';
        if (static_cast<unsigned char>(c) < 0x20) fail(top.get("description"), "description has a control character");
        m.description += c;
      }
      while (!m.description.empty() && m.description.back() == ' ') m.description.pop_back();
    }
    if (top.has("gravity")) m.gravity = vec3(top.get("gravity"), "gravity");
    if (top.has("plane")) read_plane(m, top.get("plane"));
    read_platform(m, top.required("platform"));
    read_legs(m, top.required("legs"));
    if (top.has("home")) {
      m.home.pos = pos_of(top.key_node("home"));
      read_home(m, top.get("home"));
    }
    if (m.has_tool() && !m.home.given) default_tool_direction(m);
    check_model(m, top);
    return m;
  }

  void read_plane(Model& m, const YAML::Node& n) {
    if (!n.IsSequence() || n.size() != 3) fail(n, "plane must be a list of 3 numbers");
    int axis = -1;
    for (int k = 0; k < 3; ++k) {
      const std::string t = scalar(n[k], "plane");
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (t.empty() || *end != '\0') fail(n[k], "plane components must be literals");
      if (v != 0) {
        if (std::fabs(v) != 1 || axis >= 0) fail(n, "plane normal must be a coordinate axis (+-e_x, +-e_y or +-e_z)");
        axis = k;
      }
    }
    if (axis < 0) fail(n, "plane normal must not be zero");
    m.plane_axis = axis;
  }

  void read_platform(Model& m, const YAML::Node& n) {
    const Map map(*this, n, "platform", {"kind", "mass", "inertia", "joint", "axis", "length", "parts", "links", "tool"});
    Platform& p = m.platform;
    p.pos = pos_of(n);
    const std::string kind = scalar(map.required("kind"), "platform kind");
    if (kind == "point") p.kind = PlatformKind::point;
    else if (kind == "translating") p.kind = PlatformKind::translating;
    else if (kind == "spatial") p.kind = PlatformKind::spatial;
    else if (kind == "nacelle") p.kind = PlatformKind::nacelle;
    else fail(map.get("kind"), "unknown platform kind '" + kind + "' (point, translating, spatial or nacelle)");
    if (p.kind == PlatformKind::nacelle) return read_nacelle(m, map);
    for (const char* key : {"axis", "length", "parts", "links"})
      if (map.has(key)) fail(map.key_node(key), std::string(key) + ": is for a nacelle platform (kind: nacelle)");
    if (map.has("tool")) {
      if (p.kind != PlatformKind::translating)
        fail(map.key_node("tool"), "tool: is for a translating platform (or, geared, for a nacelle)");
      if (m.planar()) fail(map.key_node("tool"), "a tool turns in space: remove plane:");
      read_tool(p.tool, map.get("tool"));
    }
    if (map.has("mass")) p.mass = positive_expr(map.get("mass"), "platform mass", true);
    if (map.has("inertia")) {
      if (p.kind == PlatformKind::point) fail(map.get("inertia"), "a point platform has no inertia");
      p.inertia = mat3(map.get("inertia"), "platform inertia");
    }
    if (map.has("joint")) {
      if (p.kind != PlatformKind::point) fail(map.get("joint"), "platform joint: is for a point platform; use each leg's tip:");
      const Map j(*this, map.get("joint"), "platform joint", {"viscous", "coulomb"});
      p.joint = friction(j, "platform joint");
    }
  }

  // tool: on a translating platform, turning about a platform-fixed axis.
  void read_tool(Tool& tool, const YAML::Node& n) {
    const Map t(*this, n, "tool", {"axis", "inertia", "viscous", "coulomb"});
    tool.present = true;
    tool.pos = pos_of(n);
    tool.axis = unit_vec3(t.required("axis"), "tool axis");
    if (t.has("inertia")) tool.inertia = positive_expr(t.get("inertia"), "tool inertia", true);
    tool.bearing = friction(t, "tool");
  }

  // kind: nacelle: two translating parts, parallel links about one axis, a tool.
  void read_nacelle(Model& m, const Map& map) {
    Platform& p = m.platform;
    Nacelle& nc = p.nacelle;
    if (m.planar()) fail(map.get("kind"), "a nacelle moves in space: remove plane:");
    if (map.has("mass"))
      fail(map.key_node("mass"), "a nacelle has no mass of its own: give its parts' and links' masses (parts:, links:)");
    if (map.has("inertia"))
      fail(map.key_node("inertia"),
           "a nacelle has no inertia of its own: give its links' inertias and the tool's (links:, tool:)");
    nc.axis = unit_vec3(map.required("axis"), "nacelle axis");
    nc.length = positive_expr(map.required("length"), "nacelle length", false);
    const YAML::Node parts = map.required("parts");
    const Map pm(*this, parts, "nacelle parts", {"left", "right"});
    for (const char* side : {"left", "right"}) {
      const YAML::Node pn = pm.required(side);
      const Map part(*this, pn, std::string("nacelle part ") + side, {"mass", "com"});
      NacellePart& np = std::string(side) == "left" ? nc.left : nc.right;
      np.mass = positive_expr(part.required("mass"), std::string("nacelle part ") + side + " mass", true);
      if (part.has("com")) np.com = vec3(part.get("com"), std::string("nacelle part ") + side + " com");
    }
    const YAML::Node links = map.required("links");
    if (!links.IsSequence() || links.size() == 0)
      fail(links, "a nacelle needs at least one link: links: [{mass: ..., inertia: ...}, ...]");
    for (size_t j = 0; j < links.size(); ++j) {
      const Map lm(*this, links[j], "nacelle link", {"offset", "mass", "inertia"});
      NacelleLink link;
      link.pos = pos_of(links[j]);
      if (lm.has("offset")) {
        link.offset = vec3(lm.get("offset"), "nacelle link offset");
        if (j == 0)
          for (const auto& c : link.offset)
            if (!c.is_zero()) fail(lm.get("offset"), "the first link's midpoint is p: its offset is 0");
      } else if (j > 0) {
        fail(links[j], fmt::format("nacelle link {} needs offset: (its midpoint's offset from p, world frame; only "
                                   "the first link's midpoint is p)", j + 1));
      }
      if (lm.has("mass")) link.mass = positive_expr(lm.get("mass"), "nacelle link mass", true);
      if (lm.has("inertia")) link.inertia = positive_expr(lm.get("inertia"), "nacelle link inertia", true);
      nc.links.push_back(link);
    }
    if (map.has("tool")) {
      const Map t(*this, map.get("tool"), "nacelle tool", {"inertia", "ratio"});
      nc.tool_inertia = positive_expr(t.required("inertia"), "tool inertia", true);
      if (t.has("ratio")) {
        nc.tool_ratio = expr(t.get("ratio"), "tool ratio");
        if (at_defaults(nc.tool_ratio) == 0) fail(t.get("ratio"), "tool ratio must not be zero");
      }
    }
    if (map.has("joint")) {
      const Map j(*this, map.get("joint"), "nacelle joint", {"viscous", "coulomb"});
      p.joint = friction(j, "nacelle joint");
    }
  }

  void read_legs(Model& m, const YAML::Node& n) {
    if (!n.IsSequence() || n.size() == 0) fail(n, "legs must be a non-empty list");
    std::set<std::string> leg_names, element_names;
    for (const auto& ln : n) {
      const Map map(*this, ln, "leg", {"name", "base", "part", "attach", "tip", "elements"});
      Leg leg;
      leg.pos = pos_of(ln);
      leg.name = identifier(map.required("name"), "leg name");
      if (!leg_names.insert(leg.name).second) fail(map.get("name"), "duplicate leg name '" + leg.name + "'");
      leg.base = vec3(map.required("base"), "leg " + leg.name + " base");
      point_in_plane(m, map.get("base"), leg.base, "the base point of leg " + leg.name);
      if (map.has("part")) {
        if (m.platform.kind != PlatformKind::nacelle) fail(map.key_node("part"), "part: is for a leg of a nacelle platform");
        const std::string part = scalar(map.get("part"), "leg part");
        if (part == "left") leg.part = -1;
        else if (part == "right") leg.part = 1;
        else fail(map.get("part"), "unknown nacelle part '" + part + "' (left or right)");
      } else if (m.platform.kind == PlatformKind::nacelle) {
        fail(ln, "leg " + leg.name + " of a nacelle needs part: left or right (the part its tip joins)");
      }
      if (map.has("attach")) {
        if (m.platform.kind == PlatformKind::point) fail(map.get("attach"), "attach: needs a translating, spatial or nacelle platform");
        leg.attach = vec3(map.get("attach"), "leg " + leg.name + " attach");
        point_in_plane(m, map.get("attach"), leg.attach, "the attach point of leg " + leg.name);
      }
      bool tip_axis = false;
      if (map.has("tip")) {
        if (m.platform.kind == PlatformKind::point) fail(map.get("tip"), "tip: needs a translating, spatial or nacelle platform");
        const Map t(*this, map.get("tip"), "tip", {"kind", "axis", "viscous", "coulomb"});
        const std::string kind = scalar(t.required("kind"), "tip kind");
        if (kind == "revolute") leg.tip.kind = JointKind::revolute;
        else if (kind == "universal") leg.tip.kind = JointKind::universal;
        else if (kind == "spherical") leg.tip.kind = JointKind::spherical;
        else if (kind == "cardan") leg.tip.kind = JointKind::cardan;
        else fail(t.get("kind"), "unknown tip kind '" + kind + "' (revolute, universal, spherical or cardan)");
        if (leg.tip.kind == JointKind::cardan) {
          if (!m.has_tool()) fail(t.get("kind"), "a cardan tip drives a tool: it needs a translating platform with tool:");
          if (t.has("viscous") || t.has("coulomb"))
            fail(t.node(), "a cardan tip has no friction of its own (give the tool's bearing friction under tool:)");
          if (t.has("axis")) fail(t.key_node("axis"), "a cardan tip takes no axis: it turns the tool about the tool axis");
        }
        tip_axis = t.has("axis");
        if (tip_axis) leg.tip.axis = unit_vec3(t.get("axis"), "tip axis");
        else if (leg.tip.kind == JointKind::revolute && !m.planar()) fail(t.node(), "a revolute tip needs an axis");
        if (m.planar() && leg.tip.kind == JointKind::revolute && tip_axis && !along_normal(m, leg.tip.axis))
          fail(t.get("axis"), "under plane:, a revolute axis must be the plane normal");
        leg.tip.friction = friction(t, "tip");
      } else if (m.planar()) {
        leg.tip.kind = JointKind::revolute;
      }
      // In a plane every tip is a revolute about n.
      if (m.planar() && (leg.tip.kind != JointKind::revolute || !tip_axis)) {
        leg.tip.kind = JointKind::revolute;
        leg.tip.axis = Vec3{0, 0, 0};
        leg.tip.axis[m.plane_axis] = 1;
      }
      const YAML::Node elements = map.required("elements");
      if (!elements.IsSequence() || elements.size() == 0) fail(elements, "leg " + leg.name + ": elements must be a non-empty list");
      for (const auto& en : elements) {
        leg.elements.push_back(read_element(m, en));
        if (!element_names.insert(leg.elements.back().name).second)
          fail(en["name"], "duplicate element name '" + leg.elements.back().name + "' (element names are unique robot-wide)");
      }
      check_cardan_leg(leg, elements);
      m.legs.push_back(std::move(leg));
    }
  }

  // A screw or spindle (joint: cardan) is its leg's only element, and the
  // leg ends in a cardan tip; a cardan tip needs such an element.
  void check_cardan_leg(const Leg& leg, const YAML::Node& elements) const {
    bool cardan = false;
    for (size_t j = 0; j < leg.elements.size(); ++j) {
      if (!leg.elements[j].cardan) continue;
      cardan = true;
      if (j > 0 || leg.elements.size() > 1)
        fail(elements[j], "element " + leg.elements[j].name + " (joint: cardan) must be its leg's only element: the "
                          "cardans join it to the base motor and to the tool");
    }
    if (cardan && leg.tip.kind != JointKind::cardan)
      fail(elements[0], "leg " + leg.name + ": a " + std::string(leg.elements[0].type == ElementType::telescopic ? "screw" : "spindle") +
                            " turns the tool through a second cardan: give the leg tip: {kind: cardan}");
    if (!cardan && leg.tip.kind == JointKind::cardan)
      fail(elements, "leg " + leg.name + ": a cardan tip needs a screw or spindle element with joint: {kind: cardan}");
  }

  Element read_element(const Model& m, const YAML::Node& n) {
    const Map map(*this, n, "element", {"name", "type", "length", "joint", "actuator", "parts", "slide"});
    Element e;
    e.pos = pos_of(n);
    e.name = identifier(map.required("name"), "element name");
    const std::string type = scalar(map.required("type"), "element type");
    if (type == "bar") e.type = ElementType::bar;
    else if (type == "telescopic") e.type = ElementType::telescopic;
    else if (type == "screw") e.type = ElementType::telescopic, e.cardan = true;
    else if (type == "spindle") e.type = ElementType::bar, e.cardan = true;
    else fail(map.get("type"), "unknown element type '" + type + "' (bar, telescopic, screw or spindle)");
    if (e.type == ElementType::bar) e.length = positive_expr(map.required("length"), "element " + e.name + " length", false);
    else if (map.has("length")) fail(map.key_node("length"), "a " + type + " element has a varying length: remove length:");
    if (map.has("slide")) {
      if (e.type != ElementType::telescopic)
        fail(map.key_node("slide"), "slide: is the friction of a varying length (telescopic or screw element)");
      const Map sl(*this, map.get("slide"), "slide", {"viscous", "coulomb"});
      e.slide = friction(sl, "slide");
    }

    const YAML::Node jn = map.required("joint");
    const Map j(*this, jn, "joint", {"kind", "axis", "direction", "viscous", "coulomb"});
    e.joint.pos = pos_of(jn);
    const std::string kind = scalar(j.required("kind"), "joint kind");
    if (kind == "revolute") e.joint.kind = JointKind::revolute;
    else if (kind == "universal") e.joint.kind = JointKind::universal;
    else if (kind == "spherical") e.joint.kind = JointKind::spherical;
    else if (kind == "fixed") e.joint.kind = JointKind::fixed;
    else if (kind == "cardan") e.joint.kind = JointKind::cardan;
    else fail(j.get("kind"), "unknown joint kind '" + kind + "' (revolute, universal, spherical, fixed or cardan)");
    if (e.cardan != (e.joint.kind == JointKind::cardan)) {
      if (e.cardan) fail(j.get("kind"), "a " + type + " element is driven through cardans: give it joint: {kind: cardan, axis: [..]}");
      fail(j.get("kind"), "a cardan joint drives a screw or spindle element (type: screw or spindle), not a " + type);
    }
    if (e.cardan) {
      if (!m.has_tool()) fail(j.get("kind"), "a cardan joint turns a tool: it needs a translating platform with tool:");
      e.joint.axis = unit_vec3(j.required("axis"), "cardan axis");
      if (j.has("viscous") || j.has("coulomb"))
        fail(jn, "a cardan joint has no friction of its own: give the motor's under actuator:");
    } else if (e.joint.kind == JointKind::revolute) {
      if (j.has("axis")) e.joint.axis = unit_vec3(j.get("axis"), "joint axis");
      else if (m.planar()) { e.joint.axis = Vec3{0, 0, 0}; e.joint.axis[m.plane_axis] = 1; }
      else fail(jn, "a revolute joint needs an axis");
    } else if (j.has("axis") && e.joint.kind == JointKind::fixed) {
      fail(j.key_node("axis"), "a fixed joint takes direction:, not axis:");
    }
    if (e.joint.kind == JointKind::fixed) {
      const YAML::Node dn = j.required("direction");
      e.joint.direction = unit_vec3(dn, "joint direction");
      // a slider or a fixed offset across the plane: no leg could close in 3-D
      if (m.planar() && !e.joint.direction[m.plane_axis].is_zero())
        fail(dn, fmt::format("under plane:, a fixed joint's direction must lie in the plane: its {} component must be 0 (it is {})",
                             "xyz"[m.plane_axis], dn[m.plane_axis].Scalar()));
    } else if (j.has("direction")) {
      fail(j.key_node("direction"), "direction: is only for a fixed joint");
    }
    e.joint.friction = friction(j, "joint");
    if (m.planar() && e.joint.kind != JointKind::fixed) {
      // In a plane every moving joint turns about n.
      Vec3 n{0, 0, 0};
      n[m.plane_axis] = 1;
      if (e.joint.kind == JointKind::revolute) {
        if (!along_normal(m, e.joint.axis))
          fail(j.has("axis") ? j.get("axis") : jn, "under plane:, a revolute axis must be the plane normal");
      } else {
        e.joint.axis = n;
      }
    }

    if (map.has("actuator")) {
      const YAML::Node an = map.get("actuator");
      const Map a(*this, an, "actuator", {"mobility", "rotor_inertia", "viscous", "coulomb", "zero"});
      Actuator act;
      act.pos = pos_of(an);
      const std::string mob = scalar(a.required("mobility"), "actuator mobility");
      if (mob == "joint") act.mobility = Mobility::joint;
      else if (mob == "d") act.mobility = Mobility::d;
      else if (mob == "theta") fail(a.get("mobility"), "mobility theta needs a spindle or screw element, not supported yet");
      else fail(a.get("mobility"), "unknown actuator mobility '" + mob + "' (joint or d)");
      if (act.mobility == Mobility::d && e.type != ElementType::telescopic)
        fail(a.get("mobility"), "element " + e.name + " has a constant length: mobility d needs a telescopic element");
      if (act.mobility == Mobility::joint && e.joint.kind == JointKind::fixed)
        fail(a.get("mobility"), "element " + e.name + " has a fixed joint: nothing to actuate (use mobility d)");
      if (act.mobility == Mobility::joint && e.joint.kind != JointKind::revolute && !e.cardan)
        fail(a.get("mobility"), "only a revolute or cardan joint can be actuated (element " + e.name + ")");
      if (act.mobility == Mobility::d && e.cardan)
        fail(a.get("mobility"), "the motor of a cardan joint turns the tool: mobility joint (element " + e.name + ")");
      if (a.has("rotor_inertia")) act.rotor_inertia = positive_expr(a.get("rotor_inertia"), "rotor_inertia", true);
      act.friction = friction(a, "actuator");
      if (a.has("zero")) {
        if (e.cardan) fail(a.get("zero"), "a cardan motor's angle is the tool's: give home: t instead of zero:");
        if (act.mobility != Mobility::joint)
          fail(a.get("zero"), "zero: is the direction a joint angle is measured from; mobility d has none");
        const Vec3 zero = unit_vec3(a.get("zero"), "actuator zero");
        double along = 0;
        for (int k = 0; k < 3; ++k) along += to_double(zero[k] * e.joint.axis[k]);
        if (std::fabs(along) > 1e-6)
          fail(a.get("zero"), "actuator zero must be perpendicular to the joint axis of " + e.name);
        act.zero = zero;
      }
      e.actuator = act;
    }

    if (map.has("parts")) {
      const YAML::Node pn = map.get("parts");
      if (!pn.IsSequence()) fail(pn, "parts must be a list");
      for (const auto& part : pn) e.parts.push_back(read_part(e, part));
    }
    return e;
  }

  Part read_part(const Element& e, const YAML::Node& n) {
    const Map map(*this, n, "part", {"at", "mass", "com", "inertia"});
    Part p;
    p.pos = pos_of(n);
    if (map.has("at")) {
      const std::string at = scalar(map.get("at"), "at");
      if (at == "input") p.at_output = false;
      else if (at == "output") p.at_output = true;
      else fail(map.get("at"), "at must be input or output");
      if (p.at_output && e.type != ElementType::telescopic)
        fail(map.get("at"), "an output part needs a telescopic element (a bar is one rigid part: use at: input)");
    }
    p.mass = positive_expr(map.required("mass"), "part mass", false);
    const YAML::Node com = map.required("com");
    if (com.IsSequence()) {
      if (com.size() != 3) fail(com, "com must be a number or [c, e1, e2]");
      if (e.joint.kind != JointKind::revolute) fail(com, "an eccentric com [c, e1, e2] needs a revolute element");
      p.com = expr(com[0], "com");
      p.ecc1 = expr(com[1], "com");
      p.ecc2 = expr(com[2], "com");
    } else {
      p.com = expr(com, "com");
    }
    if (map.has("inertia")) {
      const YAML::Node in = map.get("inertia");
      if (in.IsMap()) {
        const Map i(*this, in, "inertia", {"perp", "axial"});
        p.perp = positive_expr(i.required("perp"), "inertia perp", true);
        if (i.has("axial")) p.axial = positive_expr(i.get("axial"), "inertia axial", true);
      } else {
        if (e.cardan) fail(in, "a shaft's parts are axisymmetric: inertia: {perp: .., axial: ..}");
        if (e.joint.kind != JointKind::revolute) fail(in, "a full inertia tensor needs a revolute element (its frame is x, z x x, z)");
        p.full_inertia = true;
        p.tensor = mat3(in, "inertia");
      }
    }
    return p;
  }

  void read_home(Model& m, const YAML::Node& n) {
    const Map map(*this, n, "home", {"p", "R", "x", "t", "branches"});
    auto number = [&](const YAML::Node& c) { return at_defaults(expr(c, "home")); };
    const YAML::Node p = map.required("p");
    if (!p.IsSequence() || p.size() != 3) fail(p, "home p must be a list of 3 numbers");
    for (int k = 0; k < 3; ++k) m.home.p[k] = number(p[k]);
    if (m.planar() && std::fabs(m.home.p[m.plane_axis]) > 1e-12)
      fail(p[m.plane_axis], fmt::format("home p is out of the plane by {:g} m (under plane:, every point of the robot "
                                        "has {} = 0)", m.home.p[m.plane_axis], "xyz"[m.plane_axis]));
    if (map.has("R")) {
      if (m.platform.kind != PlatformKind::spatial) fail(map.get("R"), "home R needs a spatial platform");
      const YAML::Node r = map.get("R");
      if (!r.IsSequence() || r.size() != 3) fail(r, "home R must be a 3x3 list of lists");
      for (int i = 0; i < 3; ++i) {
        if (!r[i].IsSequence() || r[i].size() != 3) fail(r[i], "home R rows must have 3 numbers");
        for (int k = 0; k < 3; ++k) m.home.R[i][k] = number(r[i][k]);
      }
    }
    if (map.has("x")) {
      if (m.platform.kind != PlatformKind::nacelle) fail(map.key_node("x"), "home x needs a nacelle platform");
      const YAML::Node x = map.get("x");
      if (!x.IsSequence() || x.size() != 3) fail(x, "home x must be a list of 3 numbers");
      for (int k = 0; k < 3; ++k) m.home.x[k] = number(x[k]);
    }
    if (map.has("t")) {
      if (!m.has_tool()) fail(map.key_node("t"), "home t needs a translating platform with tool:");
      const YAML::Node t = map.get("t");
      if (!t.IsSequence() || t.size() != 3) fail(t, "home t must be a list of 3 numbers");
      for (int k = 0; k < 3; ++k) m.home.t[k] = number(t[k]);
    }
    if (m.platform.kind == PlatformKind::nacelle) home_direction(map, n, "x", m.home.x, m.platform.nacelle.axis, "nacelle axis");
    if (m.has_tool()) home_direction(map, n, "t", m.home.t, m.platform.tool.axis, "tool axis");
    if (map.has("branches")) {
      const YAML::Node b = map.get("branches");
      if (!b.IsSequence() || b.size() != m.legs.size())
        fail(b, "home branches must be a list of " + std::to_string(m.legs.size()) + " entries, one per leg, each 1 or -1");
      for (size_t l = 0; l < b.size(); ++l) {
        const double v = number(b[l]);
        if (v != 1 && v != -1) fail(b[l], "home branches: each entry is 1 or -1");
        m.home.branches.push_back(static_cast<int>(v));
      }
    }
    m.home.given = true;
  }

  // home x (nacelle) or t (tool): unit (normalised; a warning when off by
  // more than 1e-6, as for a direction) and perpendicular to the axis.
  void home_direction(const Map& map, const YAML::Node& n, const char* key, std::array<double, 3>& v,
                      const Vec3& axis, const char* axis_name) const {
    const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const YAML::Node where = map.has(key) ? map.get(key) : n;
    if (norm == 0) fail(where, fmt::format("home {} must not be zero", key));
    if (std::fabs(norm - 1) > 1e-6) warn(where, fmt::format("home {} is not a unit vector; it is normalised", key));
    for (auto& c : v) c /= norm;
    double along = 0;
    for (int k = 0; k < 3; ++k) along += v[k] * at_defaults(axis[k]);
    if (std::fabs(along) > 1e-9)
      fail(where, fmt::format("home {}{} must be perpendicular to the {} ({} . axis = {:g})", key,
                              map.has(key) ? "" : " (default [1, 0, 0])", axis_name, key, along));
  }

  // Without home:, t at home (the motor angle's zero) is e_x, or e_y for an
  // axis near e_x, made perpendicular to the tool axis.
  void default_tool_direction(Model& m) const {
    const Vec3& z = m.platform.tool.axis;
    const double zc[3] = {at_defaults(z[0]), at_defaults(z[1]), at_defaults(z[2])};
    std::array<double, 3> e{1, 0, 0};
    if (std::fabs(zc[0]) > 0.9) e = {0, 1, 0};
    const double along = e[0] * zc[0] + e[1] * zc[1] + e[2] * zc[2];
    double norm = 0;
    for (int c = 0; c < 3; ++c) e[c] -= along * zc[c], norm += e[c] * e[c];
    for (int c = 0; c < 3; ++c) m.home.t[c] = e[c] / std::sqrt(norm);
  }

  // The tool and its one cardan leg: the motor axis is the tool axis.
  void check_tool(const Model& m, const Map& top) const {
    if (!m.has_tool()) return;
    const Leg* driver = nullptr;
    for (const auto& leg : m.legs) {
      if (leg.tip.kind != JointKind::cardan) continue;
      if (driver)
        fail(leg.pos, "a tool is driven by exactly one cardan leg: legs " + driver->name + " and " + leg.name + " both are");
      driver = &leg;
    }
    if (!driver) fail(top.get("platform"), "a tool: needs exactly one leg that drives it (a screw or spindle with cardans)");
    const Element& e = driver->elements[0];
    double cross2 = 0, along = 0;
    const Vec3& z = m.platform.tool.axis;
    for (int k = 0; k < 3; ++k) along += to_double(z[k] * e.joint.axis[k]);
    cross2 = 1 - along * along;
    if (along < 0 || cross2 > 1e-12)
      fail(e.joint.pos, "the cardan motor's axis of " + e.name + " must be the tool axis (the cardans are in phase "
                        "only between parallel axes)");
    if (!e.actuator) fail(e.pos, "element " + e.name + " turns the tool: it needs actuator: {mobility: joint}");
  }

  void check_model(const Model& m, const Map& top) const {
    check_tool(m, top);
    if (m.platform.kind == PlatformKind::point && m.legs.size() < 2)
      fail(top.get("legs"), "a point platform needs at least two legs");
    if (m.platform.kind == PlatformKind::point && m.planar() == false && m.platform.joint.viscous != 0)
      fail(top.get("platform"), "a point platform's joint: is a revolute about n and needs plane:");
    bool any_actuator = false;
    for (const auto& leg : m.legs)
      for (const auto& e : leg.elements) any_actuator = any_actuator || e.actuator.has_value();
    if (!any_actuator) fail(top.get("legs"), "the robot has no actuator");
  }

 private:
  std::string file_;
  std::vector<std::string>* warnings_;
  ExpressionContext ctx_;
  const Model* model_ = nullptr;
};

}  // namespace

std::string RobotFileError::formatted() const {
  return file_ + ":" + std::to_string(pos_.line) + ":" + std::to_string(pos_.col) + ": " + what();
}

std::vector<ElementRef> elements_in_order(const Model& m) {
  std::vector<ElementRef> out;
  for (size_t l = 0; l < m.legs.size(); ++l)
    for (size_t j = 0; j < m.legs[l].elements.size(); ++j)
      out.push_back({static_cast<int>(l), static_cast<int>(j), &m.legs[l].elements[j]});
  return out;
}

Model read_robot_text(const std::string& text, const std::string& file_name, std::vector<std::string>* warnings) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw RobotFileError(file_name, {e.mark.line + 1, e.mark.column + 1}, "invalid YAML: " + e.msg);
  }
  Reader reader(file_name, warnings);
  try {
    return reader.read(root);
  } catch (const YAML::Exception& e) {
    throw RobotFileError(file_name, {e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
}

Model read_robot_file(const std::string& path, std::vector<std::string>* warnings) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RobotFileError(path, {1, 1}, "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return read_robot_text(ss.str(), path, warnings);
}

}  // namespace kedyn
