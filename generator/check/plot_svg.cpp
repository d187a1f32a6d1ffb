#include "check/plot_svg.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <iterator>

#include <fmt/format.h>

#include "check/home_check.hpp"
#include "model/error.hpp"

namespace kedyn {
namespace {

constexpr double width = 960, height = 930;
constexpr const char* palette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b",
                                   "#e377c2", "#17becf", "#bcbd22", "#7f7f7f", "#000080"};
constexpr const char* not_ok_colour = "#d62728";
constexpr const char* axis_names[] = {"x", "y", "z"};

const char* colour(int k) { return palette[k % (sizeof(palette) / sizeof(palette[0]))]; }

// Fixed-point numbers, never "-0.00", never nan or inf (those become 0).
std::string fixed(double v, int decimals = 2) {
  if (!std::isfinite(v)) v = 0;
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

// Three significant digits, for values in the legend.
std::string significant(double v) {
  if (!std::isfinite(v)) v = 0;
  std::string s = fmt::format("{:.3g}", v);
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

struct Ticks {
  double step = 1;
  int decimals = 0;
  std::vector<double> values;
};

// "Nice" ticks (1, 2, 5 x 10^k) covering [lo, hi], about `target` of them.
Ticks nice_ticks(double lo, double hi, int target) {
  Ticks t;
  const double range = std::max(hi - lo, 1e-12);
  const double raw = range / target, mag = std::pow(10.0, std::floor(std::log10(raw))), f = raw / mag;
  t.step = (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
  t.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(t.step) + 1e-9)));
  const long first = static_cast<long>(std::ceil(lo / t.step - 1e-9));
  const long last = static_cast<long>(std::floor(hi / t.step + 1e-9));
  for (long k = first; k <= last && t.values.size() < 50; ++k) t.values.push_back(k * t.step);
  return t;
}

class Svg {
 public:
  std::string out;
  void line(double x1, double y1, double x2, double y2, const std::string& attrs) {
    out += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {}/>\n", fixed(x1), fixed(y1), fixed(x2),
                       fixed(y2), attrs);
  }
  void text(double x, double y, std::string_view s, const std::string& attrs) {
    out += fmt::format("<text x=\"{}\" y=\"{}\" {}>{}</text>\n", fixed(x), fixed(y), attrs, xml_escape(s));
  }
  void rect(double x, double y, double w, double h, const std::string& attrs) {
    out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" {}/>\n", fixed(x), fixed(y), fixed(w),
                       fixed(h), attrs);
  }
  void circle(double x, double y, double r, const std::string& attrs) {
    out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {}/>\n", fixed(x), fixed(y), fixed(r), attrs);
  }
  static std::string points(const std::vector<std::array<double, 2>>& pts) {
    std::string s;
    for (const auto& p : pts) fmt::format_to(std::back_inserter(s), "{}{},{}", s.empty() ? "" : " ", fixed(p[0]), fixed(p[1]));
    return s;
  }
  void polyline(const std::vector<std::array<double, 2>>& pts, const std::string& attrs) {
    out += "<polyline " + attrs + " points=\"" + points(pts) + "\"/>\n";
  }
  void polygon(const std::vector<std::array<double, 2>>& pts, const std::string& attrs) {
    out += "<polygon " + attrs + " points=\"" + points(pts) + "\"/>\n";
  }
  void cross(double x, double y, double r, const std::string& attrs) {
    out += fmt::format("<path d=\"M {} {} L {} {} M {} {} L {} {}\" {}/>\n", fixed(x - r), fixed(y - r), fixed(x + r),
                       fixed(y + r), fixed(x - r), fixed(y + r), fixed(x + r), fixed(y - r), attrs);
  }
};

// One orthographic view of the robot: world axes h (to the right) and v (sv
// = 1: up, -1: down).
struct View {
  std::string title;
  int h = 0, v = 1;
  double sv = 1;
  double x0 = 0, y0 = 0, w = 0, ht = 0;  // box in px
  double ch = 0, cv = 0;                 // world coordinates of the box centre
  double scale = 1;                      // px per m
  std::array<double, 2> px(const Point3& p) const {
    return {x0 + w / 2 + (p[h] - ch) * scale, y0 + ht / 2 - sv * (p[v] - cv) * scale};
  }
};

View make_view(int h, int v, std::string title) {
  View view;
  view.h = h, view.v = v, view.title = std::move(title);
  return view;
}

// The views to draw, their axes and titles (PlotView in plot_svg.hpp).
std::vector<View> choose_views(const Model& m, const Point3& gravity, PlotView which) {
  const std::string plane_note = ", in the robot's plane";
  auto fixed_view = [&](int h, int v, const char* name) {
    std::string title = fmt::format("{} view ({}-{})", name, axis_names[h], axis_names[v]);
    if (m.planar() && m.plane_axis == 3 - h - v) title += plane_note;
    return std::vector<View>{make_view(h, v, title)};
  };
  switch (which) {
    case PlotView::top: return fixed_view(0, 1, "top");
    case PlotView::front: return fixed_view(0, 2, "front");
    case PlotView::side: return fixed_view(1, 2, "side");
    case PlotView::automatic: break;
  }
  if (!m.planar()) return {make_view(0, 1, "top view (x-y)"), make_view(0, 2, "front view (x-z)")};
  // the in-plane axes in increasing order: (x, y), (x, z) or (y, z)
  const int k = m.plane_axis, a = k == 0 ? 1 : 0, b = k == 2 ? 1 : 2;
  View view = make_view(a, b, "");
  const double gn = std::sqrt(gravity[0] * gravity[0] + gravity[1] * gravity[1] + gravity[2] * gravity[2]);
  if (gn > 0 && std::hypot(gravity[a], gravity[b]) > 1e-9 * gn) {
    // gravity (its part in the plane) points down: its larger in-plane
    // component is vertical, and that axis points up against it
    if (std::fabs(gravity[a]) > std::fabs(gravity[b])) std::swap(view.h, view.v);
    if (gravity[view.v] > 0) view.sv = -1;
  }
  view.title = fmt::format("{}-{} view{}{}", axis_names[view.h], axis_names[view.v],
                           view.sv < 0 ? fmt::format(" ({} down)", axis_names[view.v]) : "", plane_note);
  return {view};
}

bool sample_ok(const TrajectorySample& s) { return s.status == 0; }

const char* status_name(int status) {
  switch (status) {
    case 1: return "leg singular";
    case 2: return "platform singular";
    case 3: return "unreachable";
    default: return "non-finite";
  }
}

void draw_view(Svg& svg, const View& view, const Derivation& d, const RobotGeometry& g, const TestTrajectory& traj) {
  const std::string frame_attrs = "fill=\"none\" stroke=\"#888888\" stroke-width=\"1\"";
  // grid and ticks (metres)
  const double half_h = view.w / 2 / view.scale, half_v = view.ht / 2 / view.scale;
  const Ticks th = nice_ticks(view.ch - half_h, view.ch + half_h, 6);
  const Ticks tv = nice_ticks(view.cv - half_v, view.cv + half_v, 5);
  svg.out += "<g class=\"grid\" stroke=\"#eeeeee\" stroke-width=\"1\">\n";
  for (double a : th.values) {
    Point3 p{0, 0, 0};
    p[view.h] = a;
    const double x = view.px(p)[0];
    svg.line(x, view.y0, x, view.y0 + view.ht, "");
  }
  for (double a : tv.values) {
    Point3 p{0, 0, 0};
    p[view.v] = a;
    const double y = view.px(p)[1];
    svg.line(view.x0, y, view.x0 + view.w, y, "");
  }
  svg.out += "</g>\n<g class=\"ticks\" font-size=\"10\" fill=\"#444444\">\n";
  for (double a : th.values) {
    Point3 p{0, 0, 0};
    p[view.h] = a;
    svg.text(view.px(p)[0], view.y0 + view.ht + 13, fixed(a, th.decimals), "text-anchor=\"middle\"");
  }
  for (double a : tv.values) {
    Point3 p{0, 0, 0};
    p[view.v] = a;
    svg.text(view.x0 - 4, view.px(p)[1] + 3, fixed(a, tv.decimals), "text-anchor=\"end\"");
  }
  svg.out += "</g>\n";
  svg.rect(view.x0, view.y0, view.w, view.ht, frame_attrs);
  svg.text(view.x0 + view.w / 2, view.y0 - 6, view.title, "font-size=\"13\" text-anchor=\"middle\"");
  svg.text(view.x0 + view.w / 2, view.y0 + view.ht + 28, std::string(axis_names[view.h]) + " (m)",
           "font-size=\"11\" text-anchor=\"middle\"");
  svg.text(view.x0 - 38, view.y0 + view.ht / 2, std::string(axis_names[view.v]) + " (m)",
           fmt::format("font-size=\"11\" text-anchor=\"middle\" transform=\"rotate(-90 {} {})\"",
                       fixed(view.x0 - 38), fixed(view.y0 + view.ht / 2)));

  // the test path of the reference point
  std::vector<std::array<double, 2>> path;
  for (const auto& s : traj.samples) path.push_back(view.px(s.p));
  svg.polyline(path, "class=\"path\" fill=\"none\" stroke=\"#6a8caf\" stroke-width=\"1\" stroke-dasharray=\"3 2\"");

  // fixed-direction elements (rails) under the legs
  for (const auto& leg : g.legs)
    for (size_t j = 0; j < leg.segments.size(); ++j)
      if (leg.segments[j].fixed) {
        const auto a = view.px(leg.points[j]), b = view.px(leg.points[j + 1]);
        svg.line(a[0], a[1], b[0], b[1],
                 "class=\"fixed-element\" stroke=\"#bbbbbb\" stroke-width=\"7\" stroke-linecap=\"round\"");
      }
  // the platform: a polygon through its points in angular order about their
  // centroid in the robot's plane (top view otherwise)
  auto platform_polygon = [&](const std::vector<Point3>& points, const std::string& cls) {
    int a0 = 0, a1 = 1;
    if (d.model.planar()) a0 = (d.model.plane_axis + 1) % 3, a1 = (d.model.plane_axis + 2) % 3;
    double c0 = 0, c1 = 0;
    for (const auto& t : points) c0 += t[a0], c1 += t[a1];
    c0 /= points.size(), c1 /= points.size();
    std::vector<size_t> order(points.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) {
      return std::atan2(points[i][a1] - c1, points[i][a0] - c0) < std::atan2(points[j][a1] - c1, points[j][a0] - c0);
    });
    std::vector<std::array<double, 2>> poly;
    for (size_t i : order) poly.push_back(view.px(points[i]));
    svg.polygon(poly, "class=\"" + cls + "\" fill=\"#cfe0f3\" fill-opacity=\"0.7\" stroke=\"#1f4e79\" "
                      "stroke-width=\"1.5\" stroke-linejoin=\"round\"");
  };
  if (g.platform == PlatformKind::nacelle) {
    // its two parts (each through its link joints and its legs' tips), then its links
    for (const auto& part : g.parts)
      if (!part.empty()) platform_polygon(part, "nacelle-part");
    for (const auto& link : g.links) {
      const auto a = view.px(link[0]), b = view.px(link[1]);
      svg.line(a[0], a[1], b[0], b[1],
               "class=\"nacelle-link\" stroke=\"#1f4e79\" stroke-width=\"4\" stroke-linecap=\"round\"");
    }
  } else if (g.platform != PlatformKind::point && g.tips.size() >= 2) {
    platform_polygon(g.tips, "platform");
  }
  // legs
  for (size_t l = 0; l < g.legs.size(); ++l) {
    const auto& leg = g.legs[l];
    std::vector<std::array<double, 2>> pts;
    for (const auto& p : leg.points) pts.push_back(view.px(p));
    svg.polyline(pts, "class=\"leg\" fill=\"none\" stroke=\"#333333\" stroke-width=\"2.5\" stroke-linejoin=\"round\"");
    // prismatic actuators: their element in the actuator's colour
    for (size_t j = 0; j < leg.segments.size(); ++j)
      if (leg.segments[j].actuator >= 0 && leg.segments[j].force) {
        const auto a = view.px(leg.points[j]), b = view.px(leg.points[j + 1]);
        svg.line(a[0], a[1], b[0], b[1],
                 fmt::format("class=\"actuated-element\" stroke=\"{}\" stroke-width=\"4\" stroke-linecap=\"round\"",
                             colour(leg.segments[j].actuator)));
      }
  }
  // joints: white circles; actuated revolutes filled in the actuator's colour
  for (const auto& leg : g.legs)
    for (size_t j = 1; j < leg.points.size(); ++j) {
      const auto a = view.px(leg.points[j]);
      svg.circle(a[0], a[1], 3.2, "class=\"joint\" fill=\"#ffffff\" stroke=\"#333333\" stroke-width=\"1.2\"");
    }
  for (const auto& leg : g.legs)
    for (size_t j = 0; j < leg.segments.size(); ++j)
      if (leg.segments[j].actuator >= 0 && !leg.segments[j].force) {
        const auto a = view.px(leg.points[j]);
        svg.circle(a[0], a[1], 5.5,
                   fmt::format("class=\"actuated-joint\" fill=\"{}\" stroke=\"#333333\" stroke-width=\"1\"",
                               colour(leg.segments[j].actuator)));
      }
  // a nacelle's link joints and its tool, an arrow from p
  for (const auto& link : g.links)
    for (const auto& J : link) {
      const auto a = view.px(J);
      svg.circle(a[0], a[1], 3.2, "class=\"nacelle-joint\" fill=\"#ffffff\" stroke=\"#1f4e79\" stroke-width=\"1.2\"");
    }
  if (g.tool) {
    const auto a = view.px(g.p), b = view.px(g.tool_end);
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    svg.line(a[0], a[1], b[0], b[1], "class=\"tool\" stroke=\"#c05800\" stroke-width=\"2\" stroke-linecap=\"round\"");
    if (len > 6) {  // the arrowhead, unless the tool is seen end-on
      const double ux = (b[0] - a[0]) / len, uy = (b[1] - a[1]) / len;
      svg.polygon({b, {b[0] - 6 * ux - 3 * uy, b[1] - 6 * uy + 3 * ux}, {b[0] - 6 * ux + 3 * uy, b[1] - 6 * uy - 3 * ux}},
                  "class=\"tool-head\" fill=\"#c05800\"");
    }
  }
  // base points, and the leg names once per place (bases can coincide in a view)
  std::vector<std::pair<std::array<double, 2>, std::string>> labels;
  for (const auto& leg : g.legs) {
    const auto a = view.px(leg.points[0]);
    svg.rect(a[0] - 3.5, a[1] - 3.5, 7, 7, "class=\"base\" fill=\"#000000\"");
    auto same = std::find_if(labels.begin(), labels.end(), [&](const auto& l) {
      return std::fabs(l.first[0] - a[0]) < 4 && std::fabs(l.first[1] - a[1]) < 4;
    });
    if (same == labels.end())
      labels.push_back({a, leg.name});
    else
      same->second += ", " + leg.name;
  }
  for (const auto& [a, names] : labels) svg.text(a[0] + 6, a[1] + 12, names, "font-size=\"9\" fill=\"#555555\"");
  // the platform's reference point
  {
    const auto a = view.px(g.p);
    if (g.platform == PlatformKind::point) {
      svg.circle(a[0], a[1], 4.5, "class=\"platform\" fill=\"#1f4e79\" stroke=\"none\"");
      svg.text(a[0] + 7, a[1] - 6, "E", "font-size=\"11\" fill=\"#1f4e79\"");
    } else {
      svg.cross(a[0], a[1], 3.5, "class=\"platform-centre\" stroke=\"#1f4e79\" stroke-width=\"1.2\"");
      svg.text(a[0] + 6, a[1] - 5, "p", "font-size=\"11\" fill=\"#1f4e79\"");
    }
  }
  // samples of the path that are not ok
  for (const auto& s : traj.samples)
    if (!sample_ok(s)) {
      const auto a = view.px(s.p);
      svg.cross(a[0], a[1], 3, fmt::format("class=\"not-ok\" stroke=\"{}\" stroke-width=\"1.2\"", not_ok_colour));
    }
  // gravity, above the view's top right corner
  {
    const double gh = g.gravity[view.h], gv = g.gravity[view.v];
    const double gn = std::sqrt(g.gravity[0] * g.gravity[0] + g.gravity[1] * g.gravity[1] + g.gravity[2] * g.gravity[2]);
    const double cx = view.x0 + view.w - 12, cy = view.y0 - 12;
    const std::string attrs = "class=\"gravity\" stroke=\"#555555\" stroke-width=\"1.2\" fill=\"none\"";
    if (gn > 0 && std::hypot(gh, gv) > 1e-6 * gn) {
      const double ux = gh / std::hypot(gh, gv), uy = -view.sv * gv / std::hypot(gh, gv), len = 7;
      const double tx = cx + ux * len, ty = cy + uy * len;
      svg.line(cx - ux * len, cy - uy * len, tx, ty, attrs);
      svg.out += fmt::format("<path d=\"M {} {} L {} {} L {} {} Z\" fill=\"#555555\"/>\n", fixed(tx), fixed(ty),
                             fixed(tx - 6 * ux - 3 * uy), fixed(ty - 6 * uy + 3 * ux), fixed(tx - 6 * ux + 3 * uy),
                             fixed(ty - 6 * uy - 3 * ux));
      svg.text(cx - 19, cy + 4, "g", "font-size=\"11\" font-style=\"italic\" fill=\"#555555\"");
    } else if (gn > 0) {
      // along the view direction: the viewer looks along -(right x up)
      const int nrm = 3 - view.h - view.v;
      const double sign = ((view.v - view.h + 3) % 3 == 1 ? 1 : -1) * view.sv;  // right x up = sign e_nrm
      svg.circle(cx, cy, 6, attrs);
      if (g.gravity[nrm] * sign < 0) {
        svg.cross(cx, cy, 3.8, attrs);  // into the picture
      } else {
        svg.circle(cx, cy, 1.8, "fill=\"#555555\"");
      }
      svg.text(cx - 19, cy + 4, "g", "font-size=\"11\" font-style=\"italic\" fill=\"#555555\"");
    }
  }
}

}  // namespace

std::string xml_escape(std::string_view text) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += (c < 0x20 && c != '\t' && c != '\n') || c == 0x7f ? '?' : static_cast<char>(c);
      }
      ++i;
      continue;
    }
    // a well-formed UTF-8 sequence is copied, any other byte becomes '?'
    const int len = (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 0;
    bool ok = len > 0 && i + len <= text.size();
    unsigned cp = len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    for (int k = 1; ok && k < len; ++k) {
      const unsigned char cc = static_cast<unsigned char>(text[i + k]);
      ok = (cc & 0xC0) == 0x80;
      cp = (cp << 6) | (cc & 0x3F);
    }
    const unsigned min[] = {0, 0, 0x80, 0x800, 0x10000};
    ok = ok && cp >= min[len] && cp <= 0x10FFFF && !(cp >= 0xD800 && cp <= 0xDFFF) && cp != 0xFFFE && cp != 0xFFFF;
    if (ok) {
      out.append(text.substr(i, len));
      i += len;
    } else {
      out += '?';
      ++i;
    }
  }
  return out;
}

std::optional<PlotView> parse_plot_view(std::string_view text) {
  if (text == "auto") return PlotView::automatic;
  if (text == "top") return PlotView::top;
  if (text == "front") return PlotView::front;
  if (text == "side") return PlotView::side;
  return std::nullopt;
}

std::optional<double> parse_plot_radius(std::string_view text) {
  double r = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, r);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(r) || !(r > 0)) return std::nullopt;
  return r;
}

std::string plot_svg(const Derivation& d, const RobotGeometry& g, const TestTrajectory& traj, PlotView which) {
  const Model& m = d.model;
  const auto& actuators = d.layout.actuators();
  Svg svg;
  svg.out += "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
  svg.out += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\">\n",
      fixed(width, 0), fixed(height, 0));
  svg.out += "<title>" + xml_escape("kedyn check: " + m.robot) + "</title>\n";
  if (!m.description.empty()) svg.out += "<desc>" + xml_escape(m.description) + "</desc>\n";
  svg.rect(0, 0, width, height, "fill=\"#ffffff\"");
  svg.text(width / 2, 30, m.robot, "font-size=\"20\" font-weight=\"bold\" text-anchor=\"middle\"");
  if (!m.description.empty())
    svg.text(width / 2, 50, m.description, "font-size=\"12\" fill=\"#555555\" text-anchor=\"middle\"");

  // caption of the test trajectory
  const char* ref = m.platform.kind == PlatformKind::point ? "E" : "p";
  std::string caption = fmt::format("home pose; test trajectory: {} on a circle of radius {} mm about home in the {}-{} "
                                    "plane",
                                    ref, fixed(traj.radius * 1000, 1), axis_names[traj.axis_u], axis_names[traj.axis_v]);
  if (traj.rotation_amplitude != 0) {
    const Point3& k = traj.rotation_axis;
    caption += fmt::format(", turning \u00b1{}\u00b0 about ({}, {}, {})", fixed(traj.rotation_amplitude * 180 / 3.14159265358979323846, 1),
                           fixed(k[0], 3), fixed(k[1], 3), fixed(k[2], 3));
  }
  caption += fmt::format(", period {} s, {} samples", fixed(traj.period, 2), traj.samples.size());
  svg.text(width / 2, 68, caption, "font-size=\"11\" fill=\"#555555\" text-anchor=\"middle\"");

  // (1) the robot
  std::vector<View> views = choose_views(m, g.gravity, which);
  const double top = 95, box_h = 370;
  if (views.size() == 1) {
    views[0].x0 = 80, views[0].w = width - 140;
  } else {
    views[0].x0 = 80, views[1].x0 = width / 2 + 50;
    views[0].w = views[1].w = width / 2 - 110;
  }
  for (auto& v : views) v.y0 = top, v.ht = box_h;
  {
    std::vector<Point3> pts;
    for (const auto& leg : g.legs) pts.insert(pts.end(), leg.points.begin(), leg.points.end());
    pts.push_back(g.p);
    for (const auto& link : g.links) pts.insert(pts.end(), link.begin(), link.end());
    if (g.tool) pts.push_back(g.tool_end);
    for (const auto& s : traj.samples) pts.push_back(s.p);
    double scale = 1e300;
    for (auto& v : views) {
      double lo_h = 1e300, hi_h = -1e300, lo_v = 1e300, hi_v = -1e300;
      for (const auto& p : pts) {
        lo_h = std::min(lo_h, p[v.h]), hi_h = std::max(hi_h, p[v.h]);
        lo_v = std::min(lo_v, p[v.v]), hi_v = std::max(hi_v, p[v.v]);
      }
      v.ch = (lo_h + hi_h) / 2, v.cv = (lo_v + hi_v) / 2;
      scale = std::min({scale, (v.w - 60) / std::max(hi_h - lo_h, 1e-3), (v.ht - 60) / std::max(hi_v - lo_v, 1e-3)});
    }
    if (!std::isfinite(scale) || scale <= 0) scale = 1;
    for (auto& v : views) v.scale = scale;
  }
  for (const auto& v : views) {
    svg.out += fmt::format("<g class=\"view\">\n");
    draw_view(svg, v, d, g, traj);
    svg.out += "</g>\n";
  }
  // legend of the robot views
  {
    const double y = top + box_h + 48;
    double x = 80;
    svg.out += "<g class=\"robot-legend\" font-size=\"11\">\n";
    svg.rect(x - 3.5, y - 7.5, 7, 7, "fill=\"#000000\"");
    svg.text(x + 8, y - 0.5, "base", "");
    x += 60;
    svg.circle(x, y - 4, 3.2, "fill=\"#ffffff\" stroke=\"#333333\" stroke-width=\"1.2\"");
    svg.text(x + 8, y - 0.5, "joint", "");
    x += 62;
    svg.circle(x, y - 4, 5, "fill=\"#aaaaaa\" stroke=\"#333333\" stroke-width=\"1\"");
    svg.text(x + 9, y - 0.5, "actuated joint / element (colour of its effort)", "");
    x += 290;
    svg.line(x - 6, y - 4, x + 6, y - 4, "stroke=\"#bbbbbb\" stroke-width=\"7\" stroke-linecap=\"round\"");
    svg.text(x + 12, y - 0.5, "fixed direction", "");
    x += 110;
    svg.line(x - 8, y - 4, x + 8, y - 4, "stroke=\"#6a8caf\" stroke-width=\"1\" stroke-dasharray=\"3 2\"");
    svg.text(x + 12, y - 0.5, "test path", "");
    if (m.platform.kind == PlatformKind::nacelle) {
      x += 90;
      svg.line(x - 8, y - 4, x + 8, y - 4, "stroke=\"#1f4e79\" stroke-width=\"4\" stroke-linecap=\"round\"");
      svg.text(x + 12, y - 0.5, "nacelle link", "");
    }
    if (m.turns_about_axis()) {
      x += 100;
      svg.line(x - 8, y - 4, x + 8, y - 4, "stroke=\"#c05800\" stroke-width=\"2\"");
      svg.text(x + 12, y - 0.5, "tool", "");
    }
    svg.out += "</g>\n";
  }

  // (2) the efforts along the test trajectory
  const double px0 = 80, py0 = top + box_h + 95, pw = 620, ph = height - (top + box_h + 95) - 55;
  int n_bad = 0, n_by_status[5] = {0, 0, 0, 0, 0};
  double lo = 1e300, hi = -1e300;
  for (const auto& s : traj.samples) {
    if (!sample_ok(s)) {
      ++n_bad, ++n_by_status[std::clamp(s.status, 0, 4)];
      continue;
    }
    for (double v : s.gamma) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (lo > hi) lo = -1, hi = 1;
  if (hi - lo < 1e-9 * std::max(1.0, std::max(std::fabs(lo), std::fabs(hi)))) {
    const double pad = std::max(1e-3, 0.1 * std::fabs(hi));
    lo -= pad, hi += pad;
  }
  Ticks ty = nice_ticks(lo, hi, 6);
  const double ylo = std::floor(lo / ty.step + 1e-9) * ty.step, yhi = std::ceil(hi / ty.step - 1e-9) * ty.step;
  ty = nice_ticks(ylo, yhi, 6);
  const double T = traj.period > 0 ? traj.period : 1;
  auto X = [&](double t) { return px0 + t / T * pw; };
  auto Y = [&](double v) { return py0 + ph - (v - ylo) / (yhi - ylo) * ph; };
  svg.text(px0 + pw / 2, py0 - 10, "actuator efforts \u0393(t) along the test trajectory",
           "font-size=\"13\" text-anchor=\"middle\"");
  svg.out += "<g class=\"effort-axes\">\n<g stroke=\"#eeeeee\" stroke-width=\"1\">\n";
  const Ticks tx = nice_ticks(0, T, 5);
  for (double t : tx.values) svg.line(X(t), py0, X(t), py0 + ph, "");
  for (double v : ty.values) svg.line(px0, Y(v), px0 + pw, Y(v), "");
  svg.out += "</g>\n";
  if (ylo < 0 && yhi > 0) svg.line(px0, Y(0), px0 + pw, Y(0), "stroke=\"#999999\" stroke-width=\"1\"");
  svg.rect(px0, py0, pw, ph, "fill=\"none\" stroke=\"#888888\" stroke-width=\"1\"");
  svg.out += "<g font-size=\"10\" fill=\"#444444\">\n";
  for (double t : tx.values) {
    svg.line(X(t), py0 + ph, X(t), py0 + ph + 4, "stroke=\"#888888\"");
    svg.text(X(t), py0 + ph + 15, fixed(t, tx.decimals), "text-anchor=\"middle\"");
  }
  for (double v : ty.values) {
    svg.line(px0 - 4, Y(v), px0, Y(v), "stroke=\"#888888\"");
    svg.text(px0 - 6, Y(v) + 3, fixed(v, ty.decimals), "text-anchor=\"end\"");
  }
  svg.out += "</g>\n";
  bool torque = false, force = false;
  for (const auto& a : actuators) (a.mobility == "d" ? force : torque) = true;
  const std::string unit = torque && force ? "N m, N" : force ? "N" : "N m";
  svg.text(px0 + pw / 2, py0 + ph + 34, "t (s)", "font-size=\"11\" text-anchor=\"middle\"");
  svg.text(px0 - 52, py0 + ph / 2, "\u0393 (" + unit + ")",
           fmt::format("font-size=\"11\" text-anchor=\"middle\" transform=\"rotate(-90 {} {})\"", fixed(px0 - 52),
                       fixed(py0 + ph / 2)));
  svg.out += "</g>\n";
  // one polyline per actuator and run of ok samples
  for (size_t k = 0; k < actuators.size(); ++k) {
    svg.out += fmt::format("<g id=\"effort-{}\" class=\"effort-curve\">\n<title>{}</title>\n", k,
                           xml_escape(actuators[k].name));
    std::vector<std::array<double, 2>> run;
    auto flush = [&] {
      if (run.size() == 1) svg.circle(run[0][0], run[0][1], 1.5, fmt::format("fill=\"{}\"", colour(static_cast<int>(k))));
      if (run.size() >= 2)
        svg.polyline(run, fmt::format("class=\"effort\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\" "
                                      "stroke-linejoin=\"round\"",
                                      colour(static_cast<int>(k))));
      run.clear();
    };
    for (const auto& s : traj.samples) {
      if (!sample_ok(s) || k >= s.gamma.size()) {
        flush();
        continue;
      }
      run.push_back({X(s.t), Y(s.gamma[k])});
    }
    flush();
    svg.out += "</g>\n";
  }
  for (const auto& s : traj.samples)
    if (!sample_ok(s))
      svg.cross(X(s.t), py0 + ph - 6, 3.5,
                fmt::format("class=\"not-ok\" stroke=\"{}\" stroke-width=\"1.5\"", not_ok_colour));
  // legend
  {
    const double lx = px0 + pw + 25;
    double y = py0 + 8;
    svg.out += "<g class=\"effort-legend\" font-size=\"11\">\n";
    for (size_t k = 0; k < actuators.size(); ++k, y += 30) {
      double peak = 0;
      for (const auto& s : traj.samples)
        if (sample_ok(s) && k < s.gamma.size()) peak = std::max(peak, std::fabs(s.gamma[k]));
      const std::string u = actuators[k].mobility == "d" ? "N" : "N m";
      svg.line(lx, y, lx + 22, y, fmt::format("stroke=\"{}\" stroke-width=\"2.5\"", colour(static_cast<int>(k))));
      svg.text(lx + 28, y + 4, actuators[k].name + " (" + u + ")", "");
      svg.text(lx + 28, y + 17, "max |\u0393| " + significant(peak) + " " + u, "font-size=\"9\" fill=\"#555555\"");
    }
    y += 4;
    if (n_bad > 0) {
      svg.cross(lx + 11, y, 3.5, fmt::format("stroke=\"{}\" stroke-width=\"1.5\"", not_ok_colour));
      svg.text(lx + 28, y + 4, fmt::format("not ok: {} of {} samples", n_bad, traj.samples.size()), "");
      y += 14;
      for (int st = 1; st <= 4; ++st)
        if (n_by_status[st] > 0) {
          svg.text(lx + 28, y + 4, fmt::format("{}: {}", status_name(st), n_by_status[st]),
                   "font-size=\"9\" fill=\"#555555\"");
          y += 12;
        }
    } else {
      svg.text(lx, y + 4, fmt::format("all {} samples ok", traj.samples.size()), "font-size=\"10\" fill=\"#555555\"");
    }
    svg.out += "</g>\n";
  }
  svg.text(width - 10, height - 8, "kedyn check --plot", "font-size=\"9\" fill=\"#999999\" text-anchor=\"end\"");
  svg.out += "</svg>\n";
  return svg.out;
}

std::string plot_svg(const Derivation& d, const Slp& idm, const PlotOptions& options) {
  const Model& m = d.model;
  if (!m.home.given)
    throw RobotFileError(m.file, m.robot_pos, "--plot needs a home: pose (the configuration to draw and to move about)");
  NumericInputs home;
  std::string why;
  int leg = 0;
  if (!static_state_at(d, m.home.p, m.home.R, home, why, leg))
    throw RobotFileError(m.file, m.legs[leg].pos, "leg " + m.legs[leg].name + " does not close at the home pose: " + why);
  const RobotGeometry g = robot_geometry(d, home);
  const TestTrajectory traj = sample_trajectory(d, idm, 200, options.radius);
  return plot_svg(d, g, traj, options.view);
}

}  // namespace kedyn
