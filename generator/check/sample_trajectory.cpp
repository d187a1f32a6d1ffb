#include "check/sample_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "check/home_check.hpp"
#include "model/exact.hpp"

namespace kedyn {
namespace {

constexpr double pi = 3.14159265358979323846;

Point3 add(Point3 a, Point3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Point3 scale(double s, Point3 a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(Point3 a, Point3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Point3 cross(Point3 a, Point3 b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Point3 unit(Point3 a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? scale(1 / n, a) : a;
}
Point3 times(const Rot3& R, Point3 a) { return {dot(R[0], a), dot(R[1], a), dot(R[2], a)}; }

Point3 read3(const std::vector<double>& a, int o) { return {a[o], a[o + 1], a[o + 2]}; }

const LayoutEntry* find_entry(const std::vector<LayoutEntry>& table, const std::string& name) {
  for (const auto& e : table)
    if (e.name == name) return &e;
  return nullptr;
}

}  // namespace

RobotGeometry robot_geometry(const Derivation& d, const NumericInputs& in) {
  const Model& m = d.model;
  const AtDefaults num(m);
  RobotGeometry g;
  g.platform = m.platform.kind;
  g.gravity = num(m.gravity);
  const auto& actuators = d.layout.actuators();
  for (size_t l = 0; l < d.legs.size(); ++l) {
    const LegState& leg = d.legs[l];
    RobotGeometry::LegPolyline pl;
    pl.name = m.legs[l].name;
    Point3 P = num(m.legs[l].base);
    pl.points.push_back(P);
    for (int j = leg.first; j <= leg.last; ++j) {
      const ElementState& es = d.elements[j];
      const std::string& name = es.element->name;
      const Point3 x = es.fixed ? num(es.x) : read3(in.s, d.layout.state_offset(name + ".x"));
      const double len = es.varying_d ? in.s[d.layout.state_offset(name + ".d")] : num(es.d);
      P = add(P, scale(len, x));
      pl.points.push_back(P);
      RobotGeometry::Segment seg;
      seg.element = name;
      seg.fixed = es.fixed;
      for (size_t k = 0; k < actuators.size(); ++k)
        if (actuators[k].element == name) {
          seg.actuator = static_cast<int>(k);
          seg.force = actuators[k].mobility == "d";
        }
      pl.segments.push_back(seg);
    }
    g.tips.push_back(P);
    g.legs.push_back(std::move(pl));
  }
  if (m.platform.kind == PlatformKind::point) {
    if (!g.tips.empty()) g.p = g.tips[0];
  } else {
    g.p = read3(in.s, d.layout.state_offset("platform.p"));
  }
  if (m.platform.kind == PlatformKind::nacelle) {
    const Nacelle& nc = m.platform.nacelle;
    const Point3 z = unit(num(nc.axis)), x = read3(in.s, d.layout.state_offset("platform.x"));
    const double half = num(nc.length) / 2;
    const Point3 J[2] = {add(g.p, scale(-half, x)), add(g.p, scale(half, x))};
    for (const NacelleLink& link : nc.links) {
      const Point3 o = num(link.offset);
      g.links.push_back({add(J[0], o), add(J[1], o)});
      g.parts[0].push_back(g.links.back()[0]);
      g.parts[1].push_back(g.links.back()[1]);
    }
    for (size_t l = 0; l < m.legs.size(); ++l) g.parts[m.legs[l].part > 0 ? 1 : 0].push_back(g.tips[l]);
    // the tool: z x x_home turned by k theta, theta the links' turn from home
    const Point3 xh = m.home.x, th = cross(z, xh);
    const double theta = std::atan2(dot(z, cross(xh, x)), dot(xh, x)), k = num(nc.tool_ratio);
    const Point3 dir = add(scale(std::cos(k * theta), th), scale(-std::sin(k * theta), xh));
    g.tool_end = add(g.p, scale(0.75 * 2 * half, dir));
    g.tool = true;
  }
  if (m.has_tool()) {
    // the tool's direction t, drawn from p at three times its legs' tip offsets
    const Point3 t = read3(in.s, d.layout.state_offset("platform.t"));
    double reach = 0;
    for (const auto& tip : g.tips) {
      const Point3 r = add(tip, scale(-1, g.p));
      reach = std::max(reach, std::sqrt(dot(r, r)));
    }
    g.tool_end = add(g.p, scale(reach > 0 ? 3 * reach : 0.05, t));
    g.tool = true;
  }
  return g;
}

double nacelle_turn_amplitude(const Model& m, double radius) {
  const AtDefaults num(m);
  const double half = num(m.platform.nacelle.length) / 2;
  double rho = 0;
  for (const Leg& leg : m.legs) {
    const Point3 b = add(num(leg.attach), scale(leg.part * half, m.home.x));
    rho = std::max(rho, std::sqrt(dot(b, b)));
  }
  return rho > 0 ? std::min(0.5, radius / rho) : 0.5;
}

PlatformMotion trajectory_motion(const Model& m, const TestTrajectory& traj, double t) {
  const double w = 2 * pi / traj.period, th = w * t, c = std::cos(th), s = std::sin(th);
  Point3 eu{0, 0, 0}, ev{0, 0, 0};
  eu[traj.axis_u] = 1;
  ev[traj.axis_v] = 1;
  const double r = traj.radius;
  PlatformMotion mo;
  mo.p = add(m.home.p, add(scale(r * c, eu), scale(r * s, ev)));
  mo.v = add(scale(-r * w * s, eu), scale(r * w * c, ev));
  mo.a = add(scale(-r * w * w * c, eu), scale(-r * w * w * s, ev));
  const double A = traj.rotation_amplitude;
  mo.R = rotated(traj.rotation_axis, A * s, m.home.R);
  mo.omega = scale(A * w * c, traj.rotation_axis);
  mo.alpha = scale(-A * w * w * s, traj.rotation_axis);
  // a nacelle: x = R x_home turns at theta_dot = A w cos about z
  const double theta_dot = A * w * c, theta_ddot = -A * w * w * s;
  mo.x = times(mo.R, m.turning_home());
  const Point3 t_dir = cross(traj.rotation_axis, mo.x);
  mo.x_dot = scale(theta_dot, t_dir);
  mo.x_ddot = add(scale(theta_ddot, t_dir), scale(-theta_dot * theta_dot, mo.x));
  return mo;
}

bool trajectory_state(const Derivation& d, const TestTrajectory& traj, double t, NumericInputs& in) {
  const Model& m = d.model;
  const Layout& layout = d.layout;
  const double h = 1e-4 * traj.period;
  NumericInputs minus, plus;
  std::string why;
  int leg = 0;
  const PlatformMotion mo = trajectory_motion(m, traj, t);
  const PlatformMotion mo_minus = trajectory_motion(m, traj, t - h);
  const PlatformMotion mo_plus = trajectory_motion(m, traj, t + h);
  if (!static_state_at(d, mo.p, mo.R, in, why, leg) || !static_state_at(d, mo_minus.p, mo_minus.R, minus, why, leg) ||
      !static_state_at(d, mo_plus.p, mo_plus.R, plus, why, leg))
    return false;
  for (const auto& e : layout.state()) {
    if (e.name == "platform.p") {
      const int o = layout.rate_offset("platform.v");
      for (int k = 0; k < 3; ++k) in.sd[o + k] = mo.v[k], in.sdd[o + k] = mo.a[k];
    } else if (e.name == "platform.R") {
      const int o = layout.rate_offset("platform.omega");
      for (int k = 0; k < 3; ++k) in.sd[o + k] = mo.omega[k], in.sdd[o + k] = mo.alpha[k];
    } else if (e.name == "platform.x" || e.name == "platform.t") {
      // a nacelle (a tool): static_state_at put x = R x_home (t = R t_home); its rates are analytic too
      const int o = layout.rate_offset(e.name + "_dot");
      for (int k = 0; k < 3; ++k) in.sd[o + k] = mo.x_dot[k], in.sdd[o + k] = mo.x_ddot[k];
    } else if (const LayoutEntry* r = find_entry(layout.rates(), e.name + "_dot")) {
      // central differences of the inverse kinematics (O(h^2))
      for (int k = 0; k < e.size && k < r->size; ++k) {
        const double sm = minus.s[e.offset + k], s0 = in.s[e.offset + k], sp = plus.s[e.offset + k];
        in.sd[r->offset + k] = (sp - sm) / (2 * h);
        in.sdd[r->offset + k] = (sp - 2 * s0 + sm) / (h * h);
      }
    }
  }
  return true;
}

// 5 % of the shortest distal length (the rule and its reason: sample_trajectory.hpp).
double default_test_radius(const Derivation& d) {
  const Model& m = d.model;
  const AtDefaults num(m);
  NumericInputs home;
  std::string why;
  int leg = 0;
  double shortest = 0;
  if (m.home.given && static_state_at(d, m.home.p, m.home.R, home, why, leg)) {
    bool first = true;
    for (const LegState& l : d.legs) {
      // the last element's length: a bar's own, a telescopic one's at home
      const ElementState& es = d.elements[l.last];
      const double len = std::fabs(es.varying_d ? home.s[d.layout.state_offset(es.element->name + ".d")] : num(es.d));
      if (!std::isfinite(len)) continue;
      shortest = first ? len : std::min(shortest, len);
      first = false;
    }
  }
  return shortest > 0 ? 0.05 * shortest : 0.01;
}

TestTrajectory sample_trajectory(const Derivation& d, const Slp& idm, int n, double radius) {
  const Model& m = d.model;
  if (!m.home.given) throw std::logic_error("sample_trajectory needs home:");
  if (n < 1) n = 1;
  TestTrajectory traj;
  traj.period = 1.0;
  if (m.planar()) {
    const int k = m.plane_axis;  // in-plane axes in increasing order: (x, y), (x, z) or (y, z)
    traj.axis_u = k == 0 ? 1 : 0;
    traj.axis_v = k == 2 ? 1 : 2;
    traj.rotation_axis = {0, 0, 0};
    traj.rotation_axis[k] = 1;
  } else {
    traj.axis_u = 0;
    traj.axis_v = 1;
    traj.rotation_axis = scale(1 / std::sqrt(3.0), {1, 1, 1});
  }
  if (m.platform.kind == PlatformKind::spatial) traj.rotation_amplitude = 0.05;
  traj.radius = radius > 0 && std::isfinite(radius) ? radius : default_test_radius(d);
  if (m.turns_about_axis()) {
    traj.rotation_axis = unit(AtDefaults(m)(m.turning_axis()));
    // a tool turns without moving the legs' tips: half a radian
    traj.rotation_amplitude = m.has_tool() ? 0.5 : nacelle_turn_amplitude(m, traj.radius);
  }
  const size_t n_act = d.layout.actuators().size();
  const FiniteCheck plan = plan_finite_check(idm);
  for (int i = 0; i <= n; ++i) {
    TrajectorySample smp;
    smp.t = traj.period * i / n;
    smp.p = trajectory_motion(m, traj, smp.t).p;
    smp.gamma.assign(n_act, 0.0);
    NumericInputs in;
    if (!trajectory_state(d, traj, smp.t, in)) {
      smp.status = 3;
    } else {
      const Interpretation r = interpret(idm, d.layout, in, plan);
      smp.status = r.status;
      if (r.status == 0) {
        bool finite = r.gamma.size() == n_act;
        for (double v : r.gamma) finite = finite && std::isfinite(v);
        if (finite)
          smp.gamma = r.gamma;
        else
          smp.status = 4;
      }
    }
    traj.samples.push_back(std::move(smp));
  }
  return traj;
}

}  // namespace kedyn
