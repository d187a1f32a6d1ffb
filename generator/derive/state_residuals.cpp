// check_state (docs/kernel-api.md, reserved; issue "noisy measurements"): how
// far a measured state is from a consistent one. Residuals, all zero for a
// consistent state: per moving element |x|^2 - 1, x . x_dot, and for a
// revolute x . z, x_dot . z; per leg the closure in position and velocity
// (a point platform: every leg's tip against leg 1's); for a spatial
// platform R^T R - I. Components that vanish identically (a plane's) are
// left out, so every residual can be non-zero.
#include <algorithm>

#include "derive/derivation.hpp"
#include "derive/vec3.hpp"

namespace kedyn {
namespace {

void add(Derivation& d, const std::string& name, const ex& value) {
  if (value.expand().is_zero()) return;
  std::string ident = "res_" + name;
  std::replace(ident.begin(), ident.end(), '.', '_');
  d.residuals.push_back(d.residual_program.intern(ident, value));
  d.residual_names.push_back(name);
}

void add(Derivation& d, const std::string& name, const Vec3& v) {
  static const char* axis[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) add(d, name + "_" + axis[k], v[k]);
}

}  // namespace

void derive_state_residuals(Derivation& d) {
  const Model& m = d.model;
  for (const auto& es : d.elements) {
    if (es.fixed) continue;
    const std::string& e = es.element->name;
    add(d, e + ".unit", dot(es.x, es.x) - 1);
    add(d, e + ".x_dot", dot(es.x, es.xd));
    if (es.element->joint.kind == JointKind::revolute) {
      add(d, e + ".axis", dot(es.x, es.z));
      add(d, e + ".axis_dot", dot(es.xd, es.z));
    }
  }
  // Tip positions and velocities from each leg's chain.
  std::vector<Vec3> tip, tip_v;
  for (size_t l = 0; l < d.legs.size(); ++l) {
    Vec3 pos = m.legs[l].base, vel = zero3();
    for (int j = d.legs[l].first; j <= d.legs[l].last; ++j) {
      const ElementState& es = d.elements[j];
      pos += es.d * es.x;
      vel += es.dd * es.x + es.d * es.xd;
    }
    tip.push_back(pos);
    tip_v.push_back(vel);
  }
  auto in_plane = [&](Vec3 v) {
    if (m.planar()) v[m.plane_axis] = 0;
    return v;
  };
  const PlatformState& pf = d.platform;
  for (size_t l = 0; l < d.legs.size(); ++l) {
    const std::string& leg = m.legs[l].name;
    if (m.platform.kind == PlatformKind::point) {
      if (l == 0) continue;
      add(d, leg + ".closure", in_plane(tip[l] - tip[0]));
      add(d, leg + ".closure_dot", in_plane(tip_v[l] - tip_v[0]));
      continue;
    }
    Vec3 r = m.platform.kind == PlatformKind::spatial ? mul(pf.R, m.legs[l].attach) : m.legs[l].attach;
    Vec3 v_tip = pf.v + cross(pf.omega, r);
    if (m.platform.kind == PlatformKind::nacelle) {
      // the tip J_sigma + b, J_sigma = p + sigma (L/2) x, moving at v + sigma (L/2) x_dot
      const ex half = m.legs[l].part * m.platform.nacelle.length / 2;
      r = r + half * pf.x;
      v_tip = pf.v + half * pf.xd;
    }
    const int o = d.layout.state_offset("platform.p");
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = (m.planar() && k == m.plane_axis) ? ex(0) : ex(d.layout.s(o + k));
    add(d, leg + ".closure", in_plane(p + r - tip[l]));
    add(d, leg + ".closure_dot", in_plane(v_tip - tip_v[l]));
  }
  if (m.platform.kind == PlatformKind::nacelle) {
    add(d, "platform.x.unit", dot(pf.x, pf.x) - 1);
    add(d, "platform.x.axis", dot(pf.x, pf.z));
    add(d, "platform.x_dot", dot(pf.x, pf.xd));
  }
  if (m.has_tool()) {
    // the state's own t and t_dot (the kinematics uses them without their z components)
    const int o = d.layout.state_offset("platform.t"), r = d.layout.rate_offset("platform.t_dot");
    const Vec3 t{d.layout.s(o), d.layout.s(o + 1), d.layout.s(o + 2)};
    const Vec3 td{d.layout.sd(r), d.layout.sd(r + 1), d.layout.sd(r + 2)};
    add(d, "platform.t.unit", dot(t, t) - 1);
    add(d, "platform.t.axis", dot(t, pf.z));
    add(d, "platform.t_dot", dot(t, td));
    add(d, "platform.t_dot.axis", dot(td, pf.z));
  }
  if (m.platform.kind == PlatformKind::spatial) {
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) {
        ex rtr = 0;
        for (int k = 0; k < 3; ++k) rtr += pf.R[k][i] * pf.R[k][j];
        add(d, "platform.R_" + std::to_string(i) + std::to_string(j), rtr - (i == j ? 1 : 0));
      }
  }
}

}  // namespace kedyn
