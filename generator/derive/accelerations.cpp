// Second-order kinematics (docs/method.md and 3, eq. 33 projected like
// eq. 37-46): the element accelerations that a platform acceleration xdd
// imposes, for the fdm and for accelerations(). Each leg's closure
//   a_tip = c + u g + d_n x_ddot_n  (+ d_ddot_n x_n for a strut),
// with c the velocity terms (-d_k |x_dot_k|^2 x_k of a revolute rate,
// 2 d_dot_n x_dot_n of a strut), is projected on x_n. As x_n . x_ddot_n =
// -|x_dot_n|^2 (the derivative of x_n . x_dot_n = 0),
//   u = (x_n . (a_tip - c) + d_n |x_dot_n|^2) / kappa,
//   x_ddot_n = (a_tip - c - u g) / d_n,
// and the rate element follows: x_ddot_k = u y_k - |x_dot_k|^2 x_k
// (revolute) or d_ddot_k = u (slider). Same kappa, same leg singularity as
// the idm; no inverse, no trigonometry.
#include "derive/derivation.hpp"
#include "derive/vec3.hpp"

namespace kedyn {
namespace {

// The tip's acceleration: a (+ alpha x r + omega x (omega x r) for a
// spatial platform, and for a nacelle's part, whose offset r turns with the links).
// The fdm derives the leg from symbols a_tip_LEG_x.. instead (LegState::leg_unknowns):
// the tip acceleration has 3 components where xdd has up to 6.
Vec3 tip_acceleration(Derivation& d, LegState& leg, const std::string& leg_name) {
  const PlatformState& pf = d.platform;
  const PlatformKind kind = d.model.platform.kind;
  if (kind != PlatformKind::spatial && kind != PlatformKind::nacelle) {
    if (d.direction == Direction::forward)
      for (int c = 0; c < 3; ++c)
        if (GiNaC::is_a<GiNaC::symbol>(pf.a[c])) leg.tip_unknowns[c] = pf.a[c];
    return pf.a;
  }
  StageProgram& P = d.program;
  const Vec3 a_tip = P.intern("acc_tip_" + leg_name,
                              pf.a + cross(pf.alpha, leg.r) + cross(pf.omega, cross(pf.omega, leg.r)));
  if (d.direction != Direction::forward) return a_tip;
  static const char* axis[] = {"x", "y", "z"};
  Vec3 tip = zero3();
  for (int c = 0; c < 3; ++c) {
    if (a_tip[c].is_zero()) continue;  // across the plane
    const std::string name = "tip_" + leg_name + "_" + axis[c];
    const GiNaC::symbol s("a_" + name);
    leg.leg_unknowns[s] = a_tip[c];
    leg.tip_unknowns[c] = s;
    P.add_effort(s, name);
    tip[c] = s;
  }
  return tip;
}

}  // namespace

void derive_element_accelerations(Derivation& d) {
  StageProgram& P = d.program;
  P.set_stage(Stage::kinematics);
  for (size_t l = 0; l < d.legs.size(); ++l) {
    LegState& leg = d.legs[l];
    const std::string& leg_name = d.model.legs[l].name;
    ElementState& last = d.elements[leg.last];
    ElementState& k = d.elements[leg.rate_element];
    const Vec3 a_tip = tip_acceleration(d, leg, leg_name);

    Vec3 c = zero3();
    ex xk_dot2 = 0;
    if (leg.rate == LegRate::revolute) {
      xk_dot2 = P.intern("xd2_" + k.element->name, dot(k.xd, k.xd));
      c = -(k.d * xk_dot2) * k.x;
    } else if (leg.rate == LegRate::strut) {
      c = 2 * last.dd * last.xd;
    }
    const Vec3 rhs = P.intern("a_rel_" + leg_name, a_tip - c);
    const ex xn_dot2 = P.intern("xd2_" + last.element->name, dot(last.xd, last.xd));
    const ex inv_kappa = leg.rate == LegRate::strut ? ex(1) : P.intern("inv_kappa_" + leg_name, 1 / leg.kappa);
    ex u = P.intern("udd_" + leg_name, (dot(last.x, rhs) + last.d * xn_dot2) * inv_kappa);
    if (d.direction == Direction::forward) {
      // The rate's acceleration u as an unknown of its own: the rate
      // element's results then split into 2 parts (not 4), the last
      // element's into 5; u = j . a_tip + u0 goes into w at the leg's end.
      const GiNaC::symbol s("u_" + leg_name);
      leg.u = s;
      leg.u_of_tip = u;
      leg.leg_unknowns[s] = u.subs(leg.leg_unknowns);
      P.add_effort(s, "u_" + leg_name);
      u = s;
    }
    const ex inv_d = P.intern("inv_d_" + last.element->name, 1 / last.d);
    last.xdd = P.intern("xdd_" + last.element->name, inv_d * (rhs - u * leg.g));
    switch (leg.rate) {
      case LegRate::revolute: k.xdd = P.intern("xdd_" + k.element->name, u * k.y - xk_dot2 * k.x); break;
      case LegRate::slider: k.ddd = u; break;
      case LegRate::strut: last.ddd = u; break;
    }
  }
  if (d.direction != Direction::accelerations) return;

  // accelerations(): sdd in the rates layout, the platform's copied from xdd.
  const Model& m = d.model;
  auto push = [&](const Vec3& v) {
    for (int c = 0; c < 3; ++c) d.solution.push_back(m.planar() && c == m.plane_axis ? ex(0) : v[c]);
  };
  for (const auto& es : d.elements) {
    if (!es.fixed) push(es.xdd);
    if (es.varying_d) d.solution.push_back(es.ddd);
  }
  if (m.platform.kind != PlatformKind::point) push(d.platform.a);
  if (m.platform.kind == PlatformKind::spatial)
    for (int c = 0; c < 3; ++c) d.solution.push_back(d.platform.alpha[c]);
  if (m.turns_about_axis())
    for (int c = 0; c < 3; ++c) d.solution.push_back(d.layout.xdd(3 + c));
}

}  // namespace kedyn
