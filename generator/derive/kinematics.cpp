// Stage 1, element kinematics (paper eq. 11-15 and 27-33, docs/method.md):
// omega = x cross x_dot, omega_dot = x cross x_ddot, the acceleration of
// every element's input point from the leg sum, and of every part's centre
// of mass. Structural zeros of a plane are substituted here.
#include "derive/derivation.hpp"
#include "derive/vec3.hpp"

namespace kedyn {
namespace {

Vec3 input_vec(const Derivation& d, const std::string& entry, bool rate, int order) {
  const int o = rate ? d.layout.rate_offset(entry) : d.layout.state_offset(entry);
  Vec3 v;
  for (int k = 0; k < 3; ++k) {
    if (d.model.planar() && k == d.model.plane_axis) {
      v[k] = 0;
      continue;
    }
    v[k] = order == 0 ? ex(d.layout.s(o + k)) : order == 1 ? ex(d.layout.sd(o + k)) : ex(d.layout.sdd(o + k));
  }
  return v;
}

ex input_scalar(const Derivation& d, const std::string& entry, int order) {
  const int o = order == 0 ? d.layout.state_offset(entry) : d.layout.rate_offset(entry);
  return order == 0 ? ex(d.layout.s(o)) : order == 1 ? ex(d.layout.sd(o)) : ex(d.layout.sdd(o));
}

void element_inputs(Derivation& d, ElementState& es) {
  const Element& e = *es.element;
  es.fixed = e.joint.kind == JointKind::fixed;
  es.varying_d = e.type == ElementType::telescopic;
  // Accelerations are inputs of the idm only; the other directions derive
  // them from xdd (accelerations.cpp).
  const bool sdd_input = d.direction == Direction::inverse;
  if (es.fixed) {
    es.x = e.joint.direction;
    es.xd = es.xdd = zero3();
  } else {
    es.x = input_vec(d, e.name + ".x", false, 0);
    es.xd = input_vec(d, e.name + ".x_dot", true, 1);
    es.xdd = sdd_input ? input_vec(d, e.name + ".x_dot", true, 2) : zero3();
  }
  if (es.varying_d) {
    es.d = input_scalar(d, e.name + ".d", 0);
    es.dd = input_scalar(d, e.name + ".d_dot", 1);
    es.ddd = sdd_input ? input_scalar(d, e.name + ".d_dot", 2) : ex(0);
  } else {
    es.d = e.length;
    es.dd = es.ddd = 0;
  }
  es.z = e.joint.axis;
}

// Platform acceleration of the forward directions: the retained
// components of xdd, zero across a plane.
void platform_acceleration_from_xdd(Derivation& d) {
  PlatformState& pf = d.platform;
  pf.a = zero3();
  pf.alpha = zero3();
  for (size_t i = 0; i < d.rows.size(); ++i) {
    const int r = d.rows[i];
    if (r == axis_row) {
      // fdm: theta_ddot is the unknown; accelerations(): theta_ddot = t . x_ddot (a tool's psi likewise)
      pf.theta_dd = d.direction == Direction::forward
                        ? ex(d.program.efforts()[i])
                        : d.program.intern(d.model.has_tool() ? "psi_ddot" : "theta_ddot",
                                           dot(pf.t, Vec3{d.layout.xdd(3), d.layout.xdd(4), d.layout.xdd(5)}));
      pf.alpha = pf.theta_dd * pf.z;
      continue;
    }
    (r < 3 ? pf.a[r] : pf.alpha[r - 3]) = d.layout.xdd(r);
  }
}

// The nacelle's links (docs/method.md, "The articulated nacelle"): the
// rotation about z is theta_dot = t . x_dot with t = z x x, and a leg on part
// sigma has its tip offset r = sigma (L/2) x_h from p, so that the tip moves
// at v + omega x r with omega = theta_dot z, as on a spatial platform. x_h =
// t x z: no component of x, x_dot or x_ddot along z enters the kernel.
void nacelle_kinematics(Derivation& d, bool inverse) {
  const Model& m = d.model;
  StageProgram& P = d.program;
  PlatformState& pf = d.platform;
  const Nacelle& nc = m.platform.nacelle;
  pf.z = nc.axis;
  pf.x = input_vec(d, "platform.x", false, 0);
  pf.xd = input_vec(d, "platform.x_dot", true, 1);
  pf.t = P.intern("t_nacelle", cross(pf.z, pf.x));
  pf.xh = P.intern("x_h_nacelle", cross(pf.t, pf.z));
  pf.theta_d = P.intern("theta_dot", dot(pf.t, pf.xd));
  pf.omega = pf.theta_d * pf.z;
  if (inverse) {
    pf.xdd = input_vec(d, "platform.x_dot", true, 2);
    pf.theta_dd = P.intern("theta_ddot", dot(pf.t, pf.xdd));
    pf.alpha = pf.theta_dd * pf.z;
  }
  const ex half_length = nc.length / 2;
  for (size_t l = 0; l < d.legs.size(); ++l)
    d.legs[l].r = P.intern("r_" + m.legs[l].name, (m.legs[l].part * half_length) * pf.xh);
}

// A tool turning about z (docs/method.md, "The cardan-driven shaft"): its
// direction t, psi_dot = z . (t x t_dot) = (z x t) . t_dot, psi_ddot =
// (z x t) . t_ddot; kept in the nacelle's fields (x = t, t = z x t).
void tool_kinematics(Derivation& d, bool inverse) {
  StageProgram& P = d.program;
  PlatformState& pf = d.platform;
  // t and t_dot without their z components (none in a consistent state): for
  // a coordinate axis z that is free, and nothing of them along z enters.
  pf.z = d.model.platform.tool.axis;
  auto across = [&](const Vec3& v) { return v - dot(v, pf.z) * pf.z; };
  pf.x = across(input_vec(d, "platform.t", false, 0));
  pf.xd = across(input_vec(d, "platform.t_dot", true, 1));
  pf.t = P.intern("z_x_t_tool", cross(pf.z, pf.x));
  pf.xh = P.intern("t_h_tool", cross(pf.t, pf.z));
  pf.theta_d = P.intern("psi_dot", dot(pf.t, pf.xd));
  if (inverse) {
    pf.xdd = input_vec(d, "platform.t_dot", true, 2);
    pf.theta_dd = P.intern("psi_ddot", dot(pf.t, pf.xdd));
  }
}

// omega_dot = x cross x_ddot (eq. 13).
void angular_acceleration(StageProgram& P, ElementState& es) {
  es.omegad = es.fixed ? zero3() : P.intern("omegad_" + es.element->name, cross(es.x, es.xdd));
}

// Input-point accelerations along each leg (eq. 33) and the centres of mass
// of the parts (eq. 27, 33; eccentric terms of eq. 15).
void point_accelerations(Derivation& d) {
  const Model& m = d.model;
  StageProgram& P = d.program;
  // A_ddot_{j+1} = A_ddot_j + d_ddot x + 2 d_dot x_dot + d x_ddot.
  for (size_t l = 0; l < d.legs.size(); ++l) {
    Vec3 acc = zero3();
    for (int j = d.legs[l].first; j <= d.legs[l].last; ++j) {
      ElementState& es = d.elements[j];
      es.acc_input = acc;
      const Vec3 step = es.ddd * es.x + 2 * es.dd * es.xd + es.d * es.xdd;
      const std::string next = j < d.legs[l].last ? d.elements[j + 1].element->name : m.legs[l].name + "_tip";
      acc = P.intern("acc_A_" + next, acc + step);
    }
    // The idm reads E's acceleration from leg 1; the forward directions have it as xdd.
    if (l == 0 && m.platform.kind == PlatformKind::point && d.direction == Direction::inverse) d.platform.a = acc;
  }

  for (auto& es : d.elements) {
    const std::string& name = es.element->name;
    for (const Part& part : es.element->parts) {
      PartState ps;
      ps.part = &part;
      Vec3 acc;
      if (part.at_output) {
        ps.lever = es.d - part.com;
        acc = es.acc_input + es.ddd * es.x + 2 * es.dd * es.xd + ps.lever * es.xdd;
      } else {
        ps.lever = part.com;
        acc = es.acc_input + part.com * es.xdd;
      }
      if (!part.ecc1.is_zero() || !part.ecc2.is_zero()) {
        ps.ecc = P.intern("e_" + name, part.ecc1 * es.y + part.ecc2 * es.z);
        acc += cross(es.omegad, ps.ecc) + cross(es.omega, cross(es.omega, ps.ecc));
      }
      ps.acc = P.intern(std::string("acc_S_") + name + (part.at_output ? "_out" : ""), acc);
      es.parts.push_back(ps);
    }
  }
}

}  // namespace

void derive_kinematics(Derivation& d) {
  const Model& m = d.model;
  StageProgram& P = d.program;
  P.set_stage(Stage::kinematics);
  if (m.planar()) d.n[m.plane_axis] = 1;
  const bool inverse = d.direction == Direction::inverse;

  for (const auto& ref : elements_in_order(m)) {
    ElementState es;
    es.element = ref.element;
    es.leg = ref.leg;
    es.index = ref.index;
    element_inputs(d, es);
    d.elements.push_back(std::move(es));
  }
  add_leg_records(d);

  for (auto& es : d.elements) {
    const std::string& name = es.element->name;
    const bool turns_about_axis = es.element->joint.kind == JointKind::revolute || (m.planar() && !es.fixed);
    if (turns_about_axis) es.y = P.intern("y_" + name, cross(es.z, es.x));
    es.omega = es.fixed ? zero3() : P.intern("omega_" + name, cross(es.x, es.xd));
    if (inverse) angular_acceleration(P, es);
  }
  if (inverse) point_accelerations(d);

  // Platform motion.
  PlatformState& pf = d.platform;
  if (m.platform.kind == PlatformKind::nacelle) nacelle_kinematics(d, inverse);
  if (m.has_tool()) tool_kinematics(d, inverse);
  if (!inverse) platform_acceleration_from_xdd(d);
  // A tool's platform does not turn: keep its alpha (the tip accelerations') zero.
  if (m.has_tool()) pf.alpha = zero3();
  for (auto& es : d.elements)
    if (es.element->cardan) {
      cardan_spin(d, es, 1);
      if (inverse) cardan_spin(d, es, 2);
    }
  if (m.platform.kind != PlatformKind::point) {
    pf.v = input_vec(d, "platform.v", true, 1);
    if (inverse) pf.a = input_vec(d, "platform.v", true, 2);
  }
  if (m.platform.kind == PlatformKind::spatial) {
    const int o = d.layout.state_offset("platform.R");
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if (m.planar() && (i == m.plane_axis || j == m.plane_axis)) pf.R[i][j] = i == j ? 1 : 0;
        else pf.R[i][j] = d.layout.s(o + 3 * i + j);
      }
    const int ow = d.layout.rate_offset("platform.omega");
    for (int k = 0; k < 3; ++k) {
      const bool kept = !m.planar() || k == m.plane_axis;
      pf.omega[k] = kept ? ex(d.layout.sd(ow + k)) : ex(0);
      if (inverse) pf.alpha[k] = kept ? ex(d.layout.sdd(ow + k)) : ex(0);
    }
    for (size_t l = 0; l < d.legs.size(); ++l)
      d.legs[l].r = P.intern("r_" + m.legs[l].name, mul(pf.R, m.legs[l].attach));
  }
}

void derive_acceleration_kinematics(Derivation& d) {
  d.program.set_stage(Stage::kinematics);
  for (auto& es : d.elements) {
    angular_acceleration(d.program, es);
    if (es.element->cardan) cardan_spin(d, es, 2);
  }
  point_accelerations(d);
}

}  // namespace kedyn
