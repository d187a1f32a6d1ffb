// `kedyn check --plot`: the SVG of every bundled robot is well-formed XML
// (checked by a small parser below), has one effort polyline per actuator
// and one polyline per leg and view, prints no nan or inf, and is the same
// bytes on every run; the states along the test trajectory are consistent.
// A plane: robot is drawn with its first in-plane axis to the right and
// gravity down; the test circle's default radius comes from the distal
// lengths only; --radius and --view (PlotOptions) do what they say.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>

#include "check/home_check.hpp"
#include "check/plot_svg.hpp"
#include "check/sample_trajectory.hpp"
#include "model/error.hpp"
#include "model/read_robot.hpp"
#include "pipeline.hpp"
#include "test_support.hpp"

using namespace kedyn;

namespace {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attrs;
};

struct XmlCheck {
  bool ok = true;
  std::string why;
  std::vector<XmlElement> elements;  // in document order
  std::string root;
  int roots = 0;
};

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == '.'; }

// '&' must start one of XML's entities or a character reference.
bool entities_ok(const std::string& s) {
  static const std::regex entity("^&(amp|lt|gt|quot|apos|#[0-9]+|#x[0-9a-fA-F]+);");
  for (size_t i = 0; i < s.size(); ++i)
    if (s[i] == '&' && !std::regex_search(s.substr(i, 12), entity)) return false;
  return true;
}

// A small well-formedness checker: one root, balanced tags, quoted
// attributes, no raw '<' or bare '&' in text or attribute values.
XmlCheck check_xml(const std::string& doc) {
  XmlCheck r;
  auto fail = [&](const std::string& why, size_t at) {
    if (r.ok) r.why = why + " at offset " + std::to_string(at);
    r.ok = false;
  };
  std::vector<std::string> stack;
  size_t i = 0;
  if (doc.compare(0, 5, "<?xml") == 0) {
    i = doc.find("?>");
    if (i == std::string::npos) return fail("unterminated declaration", 0), r;
    i += 2;
  }
  while (i < doc.size() && r.ok) {
    if (doc[i] != '<') {
      const size_t end = doc.find('<', i);
      const std::string text = doc.substr(i, end == std::string::npos ? std::string::npos : end - i);
      if (!entities_ok(text)) fail("bare & in text", i);
      if (stack.empty() && text.find_first_not_of(" \t\r\n") != std::string::npos) fail("text outside the root", i);
      if (end == std::string::npos) break;
      i = end;
      continue;
    }
    if (doc.compare(i, 4, "<!--") == 0) {
      const size_t end = doc.find("-->", i);
      if (end == std::string::npos) return fail("unterminated comment", i), r;
      i = end + 3;
      continue;
    }
    if (doc.compare(i, 2, "</") == 0) {
      size_t j = i + 2;
      while (j < doc.size() && name_char(doc[j])) ++j;
      const std::string name = doc.substr(i + 2, j - i - 2);
      while (j < doc.size() && std::isspace(static_cast<unsigned char>(doc[j]))) ++j;
      if (j >= doc.size() || doc[j] != '>') return fail("bad end tag", i), r;
      if (stack.empty() || stack.back() != name) return fail("unbalanced </" + name + ">", i), r;
      stack.pop_back();
      i = j + 1;
      continue;
    }
    size_t j = i + 1;
    while (j < doc.size() && name_char(doc[j])) ++j;
    XmlElement e;
    e.name = doc.substr(i + 1, j - i - 1);
    if (e.name.empty() || !(std::isalpha(static_cast<unsigned char>(e.name[0])) || e.name[0] == '_'))
      return fail("raw < or bad tag name", i), r;
    bool empty = false;
    for (;;) {
      const size_t ws = j;
      while (j < doc.size() && std::isspace(static_cast<unsigned char>(doc[j]))) ++j;
      if (j >= doc.size()) return fail("unterminated tag", i), r;
      if (doc[j] == '>') { ++j; break; }
      if (doc.compare(j, 2, "/>") == 0) { j += 2, empty = true; break; }
      if (j == ws) return fail("attributes must be separated by white space", j), r;
      const size_t a = j;
      while (j < doc.size() && name_char(doc[j])) ++j;
      const std::string attr = doc.substr(a, j - a);
      if (attr.empty() || j >= doc.size() || doc[j] != '=') return fail("bad attribute", a), r;
      ++j;
      if (j >= doc.size() || (doc[j] != '"' && doc[j] != '\'')) return fail("unquoted attribute " + attr, j), r;
      const char q = doc[j];
      const size_t end = doc.find(q, j + 1);
      if (end == std::string::npos) return fail("unterminated attribute", j), r;
      const std::string value = doc.substr(j + 1, end - j - 1);
      if (value.find('<') != std::string::npos) return fail("< in attribute " + attr, j), r;
      if (!entities_ok(value)) return fail("bare & in attribute " + attr, j), r;
      if (e.attrs.count(attr)) return fail("duplicate attribute " + attr, a), r;
      e.attrs[attr] = value;
      j = end + 1;
    }
    if (stack.empty()) {
      ++r.roots;
      r.root = e.name;
      if (r.roots > 1) return fail("a second root element", i), r;
    }
    if (!empty) stack.push_back(e.name);
    r.elements.push_back(std::move(e));
    i = j;
  }
  if (r.ok && !stack.empty()) fail("unclosed <" + stack.back() + ">", doc.size());
  if (r.ok && r.roots != 1) fail("no root element", 0);
  return r;
}

int count(const XmlCheck& x, const std::string& element, const std::string& cls) {
  return static_cast<int>(std::count_if(x.elements.begin(), x.elements.end(), [&](const XmlElement& e) {
    const auto c = e.attrs.find("class");
    return e.name == element && c != e.attrs.end() && c->second == cls;
  }));
}

bool has_nan_or_inf(const std::string& doc) {
  static const std::regex bad("(^|[^A-Za-z])(nan|inf)([^A-Za-z]|$)", std::regex::icase);
  return std::regex_search(doc, bad);
}

std::vector<std::string> bundled_robots() {
  std::vector<std::string> names;
  for (const auto& f : std::filesystem::directory_iterator(std::string(KEDYN_SOURCE_DIR) + "/robots"))
    if (f.path().extension() == ".yaml") names.push_back(f.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_CASE("the XML checker of this test rejects what it should") {
  CHECK(check_xml("<svg a=\"1\"><g/></svg>").ok);
  CHECK(check_xml("<?xml version=\"1.0\"?>\n<svg>a &amp; b<!-- c --></svg>\n").ok);
  CHECK_FALSE(check_xml("<svg><g></svg>").ok);
  CHECK_FALSE(check_xml("<svg a=1></svg>").ok);
  CHECK_FALSE(check_xml("<svg>a < b</svg>").ok);
  CHECK_FALSE(check_xml("<svg>a & b</svg>").ok);
  CHECK_FALSE(check_xml("<svg/><svg/>").ok);
  CHECK_FALSE(check_xml("<svg a=\"x<y\"/>").ok);
  CHECK(has_nan_or_inf("x=\"nan\""));
  CHECK(has_nan_or_inf("-inf,3"));
  CHECK_FALSE(has_nan_or_inf("information, finance"));
}

TEST_CASE("xml_escape escapes markup and replaces what XML cannot hold") {
  CHECK(xml_escape("a<b>&\"c\"'d'") == "a&lt;b&gt;&amp;&quot;c&quot;&apos;d&apos;");
  CHECK(xml_escape("\x01x\x7f") == "?x?");
  CHECK(xml_escape("\xce\x93 ok") == "\xce\x93 ok");        // Gamma, valid UTF-8
  CHECK(xml_escape("\xff\xc0\x80 x") == "??? x");          // invalid bytes and an overlong form
}

TEST_CASE("every bundled robot's plot is well-formed, complete, finite and deterministic") {
  const auto robots = bundled_robots();
  REQUIRE(robots.size() >= 5);
  for (const auto& robot : robots) {
    INFO(robot);
    const Model m = read_robot_text(robot_text(robot), robot + ".yaml");
    const Generated g = generate(m, {}, "x");
    const std::string svg = plot_svg(*g.derivation, g.slp("idm"));
    const XmlCheck x = check_xml(svg);
    INFO(x.why);
    REQUIRE(x.ok);
    CHECK(x.root == "svg");
    CHECK(x.elements.front().attrs.at("xmlns") == "http://www.w3.org/2000/svg");
    CHECK(x.elements.front().attrs.at("version") == "1.1");
    const int views = m.planar() ? 1 : 2;
    CHECK(count(x, "polyline", "effort") == static_cast<int>(g.derivation->layout.actuators().size()));
    CHECK(count(x, "polyline", "leg") == static_cast<int>(m.legs.size()) * views);
    CHECK(count(x, "polyline", "path") == views);
    CHECK(count(x, "path", "not-ok") == 0);
    for (const auto& a : g.derivation->layout.actuators()) CHECK(svg.find(">" + a.name + " (") != std::string::npos);
    CHECK(svg.find(">" + m.robot + "</text>") != std::string::npos);
    CHECK_FALSE(has_nan_or_inf(svg));
    // no external resources, no scripts
    CHECK(svg.find("<script") == std::string::npos);
    CHECK(svg.find("href") == std::string::npos);
    CHECK(svg.find("@import") == std::string::npos);
    // the same bytes again, also from a fresh derivation
    CHECK(plot_svg(*g.derivation, g.slp("idm")) == svg);
    const Model m2 = read_robot_text(robot_text(robot), robot + ".yaml");  // outlives g2
    const Generated g2 = generate(m2, {}, "x");
    CHECK(plot_svg(*g2.derivation, g2.slp("idm")) == svg);
  }
}

TEST_CASE("the test trajectory's states are consistent and every sample is ok") {
  for (const auto& robot : bundled_robots()) {
    INFO(robot);
    const Model m = read_robot_text(robot_text(robot), robot + ".yaml");
    const Generated g = generate(m, {}, "x");
    const TestTrajectory traj = sample_trajectory(*g.derivation, g.slp("idm"));
    REQUIRE(traj.samples.size() == 201);
    CHECK(traj.radius > 0.005);
    CHECK(traj.samples.back().t == Approx(traj.period));
    for (const auto& s : traj.samples) {
      CHECK(s.status == 0);
      for (double v : s.gamma) CHECK(std::isfinite(v));
    }
    // the efforts move along the path (rates and accelerations are not zero)
    double spread = 0;
    for (const auto& s : traj.samples) spread = std::max(spread, std::fabs(s.gamma[0] - traj.samples[0].gamma[0]));
    CHECK(spread > 0);
    // positions consistent to rounding, rates to the finite differences' O(h^2)
    for (double t : {0.0, 0.13, 0.5, 0.77}) {
      NumericInputs in;
      REQUIRE(trajectory_state(*g.derivation, traj, t, in));
      const Interpretation r = interpret(g.slp("check_state"), g.derivation->layout, in);
      for (double v : r.gamma) CHECK(std::abs(v) < 1e-6);
    }
  }
}

TEST_CASE("samples where the robot cannot follow the test path are marked, not plotted") {
  // E near the top of the five-bar's workspace: the circle leaves it (the legs reach 0.335 m on the axis)
  const std::string text = replaced(robot_text("five_bar"), "home: {p: [0, 0.25, 0]", "home: {p: [0, 0.33, 0]");
  const Model m = read_robot_text(text, "five_bar.yaml");
  const Generated g = generate(m, {}, "x");
  const TestTrajectory traj = sample_trajectory(*g.derivation, g.slp("idm"));
  int bad = 0;
  for (const auto& s : traj.samples) bad += s.status != 0;
  CHECK(bad > 0);
  CHECK(bad < static_cast<int>(traj.samples.size()));
  const std::string svg = plot_svg(*g.derivation, g.slp("idm"));
  const XmlCheck x = check_xml(svg);
  INFO(x.why);
  REQUIRE(x.ok);
  CHECK(count(x, "path", "not-ok") == 2 * bad);  // on the path and on the time axis
  CHECK(count(x, "polyline", "effort") >= 2);
  CHECK_FALSE(has_nan_or_inf(svg));
  CHECK(svg.find("not ok: " + std::to_string(bad) + " of 201 samples") != std::string::npos);
}

TEST_CASE("names and descriptions from the robot file are escaped") {
  std::string text = replaced(robot_text("five_bar"), "description: planar 2-dof five-bar, the paper's running example",
                              "description: 'a <b> & \"c\" ''d'' </svg>'");
  const Model m = read_robot_text(text, "five_bar.yaml");
  const Generated g = generate(m, {}, "x");
  const std::string svg = plot_svg(*g.derivation, g.slp("idm"));
  const XmlCheck x = check_xml(svg);
  INFO(x.why);
  REQUIRE(x.ok);
  CHECK(svg.find("a &lt;b&gt; &amp; &quot;c&quot; &apos;d&apos; &lt;/svg&gt;") != std::string::npos);
}

TEST_CASE("a robot without home: cannot be plotted, and the error names the file") {
  const std::string text = replaced(robot_text("five_bar"), "home: {p: [0, 0.25, 0], branches: [1, -1]}", "");
  const Model m = read_robot_text(text, "five_bar.yaml");
  const Generated g = generate(m, {}, "x");
  try {
    plot_svg(*g.derivation, g.slp("idm"));
    FAIL("no error");
  } catch (const RobotFileError& e) {
    CHECK(e.formatted().rfind("five_bar.yaml:", 0) == 0);
    CHECK(e.formatted().find("--plot needs a home:") != std::string::npos);
  }
}

namespace {

// A biglide in the x-z plane (plane: [0, 1, 0]): two sliders along x on the
// line z = 0, their rails starting at x = rail1 and x = 0.8, and bars of
// length 0.3 to E, which hangs at home 0.25 m below the rails.
std::string biglide_text(const std::string& rail1 = "-0.80", const std::string& gravity = "[0, 0, -9.81]") {
  return "robot: biglide\n"
         "description: planar biglide in the x-z plane\n"
         "gravity: " + gravity + "\n"
         "plane: [0, 1, 0]\n"
         "parameters: {L: 0.30, mc: 0.5, mb: 0.2, mE: 0.1}\n"
         "platform: {kind: point, mass: mE}\n"
         "home: {p: [0, 0, -0.25]}\n"
         "legs:\n"
         "  - name: leg1\n"
         "    base: [" + rail1 + ", 0, 0]\n"
         "    elements:\n"
         "      - {name: s1, type: telescopic, joint: {kind: fixed, direction: [1, 0, 0]},\n"
         "         actuator: {mobility: d}, parts: [{at: output, mass: mc, com: 0}]}\n"
         "      - {name: b1, type: bar, length: L, joint: {kind: revolute, axis: [0, 1, 0]},\n"
         "         parts: [{mass: mb, com: L/2, inertia: {perp: mb*L^2/12}}]}\n"
         "  - name: leg2\n"
         "    base: [0.80, 0, 0]\n"
         "    elements:\n"
         "      - {name: s2, type: telescopic, joint: {kind: fixed, direction: [-1, 0, 0]},\n"
         "         actuator: {mobility: d}, parts: [{at: output, mass: mc, com: 0}]}\n"
         "      - {name: b2, type: bar, length: L, joint: {kind: revolute, axis: [0, 1, 0]},\n"
         "         parts: [{mass: mb, com: L/2, inertia: {perp: mb*L^2/12}}]}\n";
}

// The elements of class `cls`, in document order.
std::vector<XmlElement> of_class(const XmlCheck& x, const std::string& element, const std::string& cls) {
  std::vector<XmlElement> out;
  for (const auto& e : x.elements) {
    const auto c = e.attrs.find("class");
    if (e.name == element && c != e.attrs.end() && c->second == cls) out.push_back(e);
  }
  return out;
}

double num(const XmlElement& e, const std::string& attr) { return std::stod(e.attrs.at(attr)); }

// A polyline's points as (x, y) pairs.
std::vector<std::array<double, 2>> points_of(const XmlElement& e) {
  std::vector<std::array<double, 2>> pts;
  std::istringstream in(e.attrs.at("points"));
  std::string pair;
  while (in >> pair) {
    const auto comma = pair.find(',');
    pts.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
  }
  return pts;
}

struct Plotted {
  std::string svg;
  XmlCheck x;
};

Plotted plot_of(const std::string& text, const PlotOptions& options = {}) {
  const Model m = read_robot_text(text, "robot.yaml");
  const Generated g = generate(m, {}, "x");
  Plotted p;
  p.svg = plot_svg(*g.derivation, g.slp("idm"), options);
  p.x = check_xml(p.svg);
  return p;
}

// The gravity arrow (a line) points straight down the page.
bool gravity_points_down(const XmlCheck& x, size_t view = 0) {
  const auto g = of_class(x, "line", "gravity");
  if (g.size() <= view) return false;
  return std::fabs(num(g[view], "x1") - num(g[view], "x2")) < 1e-9 && num(g[view], "y2") > num(g[view], "y1");
}

}  // namespace

TEST_CASE("a planar robot in the x-z plane is drawn with x to the right and gravity down") {
  SECTION("gravity -z: z up") {
    const Plotted p = plot_of(biglide_text());
    INFO(p.x.why);
    REQUIRE(p.x.ok);
    CHECK(p.svg.find(">x-z view, in the robot&apos;s plane</text>") != std::string::npos);
    CHECK(p.svg.find("(z-x)") == std::string::npos);
    CHECK(p.svg.find("about home in the x-z plane") != std::string::npos);
    CHECK(p.svg.find(">x (m)</text>") < p.svg.find(">z (m)</text>"));  // horizontal label first
    const auto bases = of_class(p.x, "rect", "base");
    REQUIRE(bases.size() == 2);
    CHECK(num(bases[0], "x") < num(bases[1], "x"));  // leg1 (x = -0.8) left of leg2 (x = 0.8)
    CHECK(num(bases[0], "y") == num(bases[1], "y"));  // both at z = 0
    const auto e = of_class(p.x, "circle", "platform");
    REQUIRE(e.size() == 1);
    CHECK(num(e[0], "cy") > num(bases[0], "y") + 3.5 + 50);  // E (z = -0.25) below the rails (z = 0)
    CHECK(gravity_points_down(p.x));
  }
  SECTION("gravity +z: z down, the picture upside down") {
    const Plotted p = plot_of(biglide_text("-0.80", "[0, 0, 9.81]"));
    REQUIRE(p.x.ok);
    CHECK(p.svg.find(">x-z view (z down), in the robot&apos;s plane</text>") != std::string::npos);
    const auto bases = of_class(p.x, "rect", "base");
    const auto e = of_class(p.x, "circle", "platform");
    REQUIRE(bases.size() == 2);
    REQUIRE(e.size() == 1);
    CHECK(num(bases[0], "x") < num(bases[1], "x"));
    CHECK(num(e[0], "cy") < num(bases[0], "y"));
    CHECK(gravity_points_down(p.x));
  }
  SECTION("gravity -x: x up, z to the right") {
    const Plotted p = plot_of(biglide_text("-0.80", "[-9.81, 0, 0]"));
    REQUIRE(p.x.ok);
    CHECK(p.svg.find(">z-x view, in the robot&apos;s plane</text>") != std::string::npos);
    const auto bases = of_class(p.x, "rect", "base");
    REQUIRE(bases.size() == 2);
    CHECK(num(bases[0], "y") > num(bases[1], "y"));  // leg1 (x = -0.8) below leg2
    CHECK(gravity_points_down(p.x));
  }
  SECTION("the bundled planar robots: x-y, gravity down or into the picture") {
    const Plotted five_bar = plot_of(robot_text("five_bar"));  // gravity -y
    CHECK(five_bar.svg.find(">x-y view, in the robot&apos;s plane</text>") != std::string::npos);
    CHECK(gravity_points_down(five_bar.x));
    const Plotted rrr3 = plot_of(robot_text("rrr3"));  // gravity -z, normal to the plane
    CHECK(rrr3.svg.find(">x-y view, in the robot&apos;s plane</text>") != std::string::npos);
    CHECK(count(rrr3.x, "line", "gravity") == 0);
  }
  SECTION("a spatial robot: top (x-y) and front (x-z, z up) views") {
    const Plotted p = plot_of(robot_text("delta"));
    REQUIRE(p.x.ok);
    CHECK(p.svg.find(">top view (x-y)</text>") != std::string::npos);
    CHECK(p.svg.find(">front view (x-z)</text>") != std::string::npos);
    const auto legs = of_class(p.x, "polyline", "leg");
    REQUIRE(legs.size() == 6);
    for (size_t l = 3; l < 6; ++l) {  // the front view: each base (z = 0) above its tip (z = -0.45)
      const auto pts = points_of(legs[l]);
      CHECK(pts.front()[1] < pts.back()[1] - 50);
    }
    CHECK(gravity_points_down(p.x, 0));  // the front view's arrow (the top view shows a cross)
  }
}

TEST_CASE("the test circle's radius does not depend on where a rail starts") {
  double radius[2] = {0, 0};
  const char* rails[2] = {"-0.80", "-2.00"};
  for (int k = 0; k < 2; ++k) {
    INFO(rails[k]);
    const Model m = read_robot_text(biglide_text(rails[k]), "biglide.yaml");
    const Generated g = generate(m, {}, "x");
    const TestTrajectory traj = sample_trajectory(*g.derivation, g.slp("idm"));
    radius[k] = traj.radius;
    REQUIRE(traj.samples.size() == 201);
    int bad = 0;
    for (const auto& s : traj.samples) bad += s.status != 0;
    CHECK(bad == 0);
    CHECK(traj.axis_u == 0);  // in the x-z plane, x first
    CHECK(traj.axis_v == 2);
  }
  CHECK(radius[0] == radius[1]);
  CHECK(radius[0] == Approx(0.05 * 0.30));  // 5 % of the shortest distal length (the bars)
}

TEST_CASE("the default radius is 5 % of the shortest distal length, a strut's at home") {
  const Model m = read_robot_text(robot_text("gough_stewart"), "gough_stewart.yaml");
  const Generated g = generate(m, {}, "x");
  NumericInputs home;
  std::string why;
  int leg = 0;
  REQUIRE(static_state_at(*g.derivation, m.home.p, m.home.R, home, why, leg));
  const RobotGeometry geo = robot_geometry(*g.derivation, home);
  double shortest = 1e300;
  for (const auto& pl : geo.legs) {
    const Point3 a = pl.points[pl.points.size() - 2], b = pl.points.back();
    shortest = std::min(shortest, std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]));
  }
  CHECK(default_test_radius(*g.derivation) == Approx(0.05 * shortest));
  const Model fb = read_robot_text(robot_text("five_bar"), "five_bar.yaml");
  const Generated gfb = generate(fb, {}, "x");
  CHECK(default_test_radius(*gfb.derivation) == Approx(0.05 * 0.20));  // la
}

TEST_CASE("the radius option sets the test circle's radius (--radius)") {
  CHECK(parse_plot_radius("0.02") == 0.02);
  CHECK(parse_plot_radius("2e-2") == 0.02);
  CHECK(parse_plot_radius("1") == 1.0);
  for (const char* bad : {"", "0", "-0.02", "-0", "abc", "0.02m", " 0.02", "0.02 ", "inf", "nan", "1e999", "+0.02"}) {
    INFO(bad);
    CHECK_FALSE(parse_plot_radius(bad).has_value());
  }
  const Model m = read_robot_text(robot_text("five_bar"), "five_bar.yaml");
  const Generated g = generate(m, {}, "x");
  const TestTrajectory traj = sample_trajectory(*g.derivation, g.slp("idm"), 200, 0.004);
  CHECK(traj.radius == 0.004);
  for (const auto& s : traj.samples) {
    const double dx = s.p[0] - m.home.p[0], dy = s.p[1] - m.home.p[1];
    CHECK(std::hypot(dx, dy) == Approx(0.004));
  }
  const std::string by_default = plot_svg(*g.derivation, g.slp("idm"));
  PlotOptions options;
  options.radius = 0.004;
  const std::string svg = plot_svg(*g.derivation, g.slp("idm"), options);
  CHECK(svg.find("circle of radius 4.0 mm") != std::string::npos);
  CHECK(by_default.find("circle of radius 10.0 mm") != std::string::npos);
  CHECK(plot_svg(*g.derivation, g.slp("idm"), options) == svg);  // deterministic
  // a radius too large for the workspace: marked, not an error
  options.radius = 0.2;
  const std::string far = plot_svg(*g.derivation, g.slp("idm"), options);
  CHECK(check_xml(far).ok);
  CHECK(far.find("not ok: ") != std::string::npos);
}

TEST_CASE("the view option picks the drawing's view (--view)") {
  CHECK(parse_plot_view("auto") == PlotView::automatic);
  CHECK(parse_plot_view("top") == PlotView::top);
  CHECK(parse_plot_view("front") == PlotView::front);
  CHECK(parse_plot_view("side") == PlotView::side);
  for (const char* bad : {"", "Top", "TOP", "x-y", "xy", "automatic", "top ", "left", "3d"}) {
    INFO(bad);
    CHECK_FALSE(parse_plot_view(bad).has_value());
  }
  const Model m = read_robot_text(robot_text("delta"), "delta.yaml");
  const Generated g = generate(m, {}, "x");
  PlotOptions options;
  CHECK(plot_svg(*g.derivation, g.slp("idm"), options) == plot_svg(*g.derivation, g.slp("idm")));
  const std::pair<PlotView, const char*> views[] = {
      {PlotView::top, ">top view (x-y)</text>"},
      {PlotView::front, ">front view (x-z)</text>"},
      {PlotView::side, ">side view (y-z)</text>"}};
  for (const auto& [view, title] : views) {
    INFO(title);
    options.view = view;
    const std::string svg = plot_svg(*g.derivation, g.slp("idm"), options);
    const XmlCheck x = check_xml(svg);
    REQUIRE(x.ok);
    CHECK(svg.find(title) != std::string::npos);
    CHECK(count(x, "polyline", "leg") == 3);  // one view
    CHECK(count(x, "polyline", "path") == 1);
    CHECK(plot_svg(*g.derivation, g.slp("idm"), options) == svg);
    if (view != PlotView::top) {  // z up: each base (z = 0) above its tip (z = -0.45)
      for (const auto& leg : of_class(x, "polyline", "leg")) {
        const auto pts = points_of(leg);
        CHECK(pts.front()[1] < pts.back()[1] - 50);
      }
      CHECK(gravity_points_down(x));
    }
  }
  // a planar robot in another view than its plane; and in its plane's own one
  options.view = PlotView::front;
  const Plotted side_on = plot_of(robot_text("five_bar"), options);
  CHECK(side_on.x.ok);
  CHECK(side_on.svg.find(">front view (x-z)</text>") != std::string::npos);
  options.view = PlotView::front;
  const Plotted own = plot_of(biglide_text(), options);
  CHECK(own.svg.find(">front view (x-z), in the robot&apos;s plane</text>") != std::string::npos);
}

TEST_CASE("a nacelle is drawn with its two parts, its links and its tool; its arms point outward") {
  for (const char* robot : {"h4", "quattro"}) {
    INFO(robot);
    const Model m = read_robot_text(robot_text(robot), std::string(robot) + ".yaml");
    const Generated g = generate(m, {}, "x");
    const std::string svg = plot_svg(*g.derivation, g.slp("idm"));
    const XmlCheck x = check_xml(svg);
    INFO(x.why);
    REQUIRE(x.ok);
    const int links = static_cast<int>(m.platform.nacelle.links.size());
    CHECK(links == (std::string(robot) == "h4" ? 1 : 2));
    // two views (top, front); in each: two parts, the links, their joints, one tool; no rigid-platform polygon
    CHECK(count(x, "polygon", "nacelle-part") == 2 * 2);
    CHECK(count(x, "line", "nacelle-link") == links * 2);
    CHECK(count(x, "circle", "nacelle-joint") == 2 * links * 2);
    CHECK(count(x, "line", "tool") == 2);
    CHECK(count(x, "polygon", "platform") == 0);
    CHECK(count(x, "polyline", "leg") == 4 * 2);
    CHECK(svg.find(">tool</text>") != std::string::npos);
    CHECK(svg.find("about (0.000, 0.000, 1.000)") != std::string::npos);
    // the top view: the first link runs from J_left to J_right through p, along x_home (45 degrees)
    const auto link = of_class(x, "line", "nacelle-link")[0];
    const double x1 = num(link, "x1"), y1 = num(link, "y1"), x2 = num(link, "x2"), y2 = num(link, "y2");
    CHECK(x2 - x1 == Approx(-(y2 - y1)).margin(0.02));  // y up on the page: 45 degrees
    CHECK(x2 > x1);                                      // J_right to the right (x_home = (1, 1, 0)/sqrt 2)
    const auto tool = of_class(x, "line", "tool")[0];
    CHECK(num(tool, "x1") == Approx((x1 + x2) / 2).margin(0.02));  // from p
    CHECK(num(tool, "y1") == Approx((y1 + y2) / 2).margin(0.02));
    // perpendicular to the link at home
    const double tx = num(tool, "x2") - num(tool, "x1"), ty = num(tool, "y2") - num(tool, "y1");
    CHECK(std::fabs(tx * (x2 - x1) + ty * (y2 - y1)) < 1e-2 * std::hypot(tx, ty) * std::hypot(x2 - x1, y2 - y1));
    // each part's polygon holds its leg tips: left (legs 3, 4) left of and below right (legs 1, 2)
    const auto parts = of_class(x, "polygon", "nacelle-part");
    auto mean = [&](const XmlElement& e) {
      std::array<double, 2> c{0, 0};
      const auto pts = points_of(e);
      for (const auto& q : pts) c[0] += q[0] / pts.size(), c[1] += q[1] / pts.size();
      return c;
    };
    const auto left = mean(parts[0]), right = mean(parts[1]);
    CHECK(left[0] < right[0]);
    CHECK(left[1] > right[1]);
    // arms outward: every elbow farther from the centre than its base, in the top view
    const double cx = (x1 + x2) / 2, cy = (y1 + y2) / 2;
    const auto legs = of_class(x, "polyline", "leg");
    for (size_t l = 0; l < 4; ++l) {
      const auto pts = points_of(legs[l]);
      REQUIRE(pts.size() == 3);
      CHECK(std::hypot(pts[1][0] - cx, pts[1][1] - cy) > std::hypot(pts[0][0] - cx, pts[0][1] - cy) + 50);
      // the nacelle in the middle: the tip nearer the centre than the base
      CHECK(std::hypot(pts[2][0] - cx, pts[2][1] - cy) < std::hypot(pts[0][0] - cx, pts[0][1] - cy) - 20);
    }
    // the front view: the nacelle (z = -0.7) below the bases (z = 0)
    const auto front_link = of_class(x, "line", "nacelle-link")[links];
    CHECK(num(front_link, "y1") > points_of(legs[4]).front()[1] + 100);
  }
}

TEST_CASE("a nacelle's test trajectory turns x about the axis, unit and perpendicular to it, with consistent rates") {
  for (const char* robot : {"h4", "quattro"}) {
    INFO(robot);
    const Model m = read_robot_text(robot_text(robot), std::string(robot) + ".yaml");
    const Generated g = generate(m, {}, "x");
    const Derivation& d = *g.derivation;
    const TestTrajectory traj = sample_trajectory(d, g.slp("idm"));
    CHECK(traj.rotation_axis == Point3{0, 0, 1});
    // the turn moves the tips by about the radius: radius / farthest tip from p
    CHECK(traj.rotation_amplitude == Approx(nacelle_turn_amplitude(m, traj.radius)));
    CHECK(traj.rotation_amplitude > 0.05);
    CHECK(traj.rotation_amplitude <= 0.5);
    for (const auto& s : traj.samples) CHECK(s.status == 0);
    const int op = d.layout.state_offset("platform.p"), ox = d.layout.state_offset("platform.x");
    const int ov = d.layout.rate_offset("platform.v");
    const int oxd = d.layout.rate_offset("platform.x_dot");
    const double h = 1e-5;
    for (double t : {0.0, 0.1, 0.25, 0.6, 0.9}) {
      INFO(t);
      NumericInputs in, minus, plus;
      REQUIRE(trajectory_state(d, traj, t, in));
      REQUIRE(trajectory_state(d, traj, t - h, minus));
      REQUIRE(trajectory_state(d, traj, t + h, plus));
      const Point3 x{in.s[ox], in.s[ox + 1], in.s[ox + 2]};
      CHECK(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] == Approx(1).epsilon(1e-12));
      CHECK(std::fabs(x[2]) < 1e-12);
      // x at angle theta = A sin(2 pi t / T) from x_home about z
      const double theta = std::atan2(m.home.x[0] * x[1] - m.home.x[1] * x[0], m.home.x[0] * x[0] + m.home.x[1] * x[1]);
      CHECK(theta == Approx(traj.rotation_amplitude * std::sin(2 * 3.14159265358979323846 * t / traj.period)).margin(1e-12));
      // rates and accelerations: the derivatives of the positions
      for (int k = 0; k < 3; ++k) {
        CHECK(in.sd[oxd + k] == Approx((plus.s[ox + k] - minus.s[ox + k]) / (2 * h)).margin(1e-6));
        CHECK(in.sdd[oxd + k] == Approx((plus.sd[oxd + k] - minus.sd[oxd + k]) / (2 * h)).margin(1e-5));
        CHECK(in.sd[ov + k] == Approx((plus.s[op + k] - minus.s[op + k]) / (2 * h)).margin(1e-6));
      }
      // consistent: check_state's residuals (closures, x unit, x . axis, x . x_dot) vanish
      const Interpretation r = interpret(g.slp("check_state"), d.layout, in);
      for (double v : r.gamma) CHECK(std::abs(v) < 1e-6);
      // the tool turns with the links, k times as far (quattro: k = 4)
      const RobotGeometry geo = robot_geometry(d, in);
      const double k = AtDefaults(m)(m.platform.nacelle.tool_ratio);
      const Point3 dir{geo.tool_end[0] - geo.p[0], geo.tool_end[1] - geo.p[1], geo.tool_end[2] - geo.p[2]};
      const Point3 home_dir{-m.home.x[1], m.home.x[0], 0};  // z x x_home
      CHECK(std::atan2(home_dir[0] * dir[1] - home_dir[1] * dir[0], home_dir[0] * dir[0] + home_dir[1] * dir[1]) ==
            Approx(std::remainder(k * theta, 2 * 3.14159265358979323846)).margin(1e-9));
      REQUIRE(geo.links.size() == m.platform.nacelle.links.size());
      const double L = AtDefaults(m)(m.platform.nacelle.length);
      for (int c = 0; c < 3; ++c) {
        CHECK(geo.links[0][0][c] == Approx(geo.p[c] - L / 2 * x[c]).margin(1e-12));
        CHECK(geo.links[0][1][c] == Approx(geo.p[c] + L / 2 * x[c]).margin(1e-12));
      }
    }
  }
}

TEST_CASE("a 4-axis Delta is drawn with its shaft and its tool's direction, and its test path turns t") {
  const Model m = read_robot_text(robot_text("delta4"), "delta4.yaml");
  const Generated g = generate(m, {}, "x");
  const Derivation& d = *g.derivation;
  const std::string svg = plot_svg(d, g.slp("idm"));
  const XmlCheck x = check_xml(svg);
  INFO(x.why);
  REQUIRE(x.ok);
  // two views: four legs each (the shaft is leg4's one segment), one rigid platform, one tool arrow
  CHECK(count(x, "polyline", "leg") == 4 * 2);
  CHECK(count(x, "polygon", "platform") == 2);
  CHECK(count(x, "line", "tool") == 2);
  CHECK(count(x, "line", "nacelle-link") == 0);
  CHECK(svg.find(">tool</text>") != std::string::npos);
  const TestTrajectory traj = sample_trajectory(d, g.slp("idm"));
  CHECK(traj.rotation_axis == Point3{0, 0, 1});
  CHECK(traj.rotation_amplitude == 0.5);
  for (const auto& s : traj.samples) CHECK(s.status == 0);
  const int ot = d.layout.state_offset("platform.t"), otd = d.layout.rate_offset("platform.t_dot");
  const double h = 1e-5;
  for (double t : {0.1, 0.25, 0.6}) {
    INFO(t);
    NumericInputs in, minus, plus;
    REQUIRE(trajectory_state(d, traj, t, in));
    REQUIRE(trajectory_state(d, traj, t - h, minus));
    REQUIRE(trajectory_state(d, traj, t + h, plus));
    const Point3 tt{in.s[ot], in.s[ot + 1], in.s[ot + 2]};
    const double psi = std::atan2(tt[1], tt[0]);  // t_home = e_x
    CHECK(psi == Approx(0.5 * std::sin(2 * 3.14159265358979323846 * t / traj.period)).margin(1e-12));
    for (int k = 0; k < 3; ++k)
      CHECK(in.sd[otd + k] == Approx((plus.s[ot + k] - minus.s[ot + k]) / (2 * h)).margin(1e-6));
    const Interpretation r = interpret(g.slp("check_state"), d.layout, in);
    for (double v : r.gamma) CHECK(std::abs(v) < 1e-6);
    // the tool's marker points along t; the shaft runs from its base cardan to the tool cardan p + attach
    const RobotGeometry geo = robot_geometry(d, in);
    const Point3 dir{geo.tool_end[0] - geo.p[0], geo.tool_end[1] - geo.p[1], geo.tool_end[2] - geo.p[2]};
    CHECK(std::atan2(dir[1], dir[0]) == Approx(psi).margin(1e-12));
    CHECK(std::fabs(dir[2]) < 1e-12);
    const auto& shaft = geo.legs[3].points;
    REQUIRE(shaft.size() == 2);
    CHECK(shaft[1][2] == Approx(geo.p[2] + 0.03).margin(1e-12));
  }
}
