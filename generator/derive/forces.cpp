// Stage 3, forces and torques (paper Table 2, eq. 16-21, docs/method.md):
// gravity and Newton-Euler inertia of every part, actuator efforts Gamma
// (kept symbolic: they enter linearly), rotor inertia, and viscous/Coulomb
// friction on the relative rate of the two bodies a joint joins.
#include "derive/derivation.hpp"
#include "derive/functions.hpp"
#include "derive/vec3.hpp"

namespace kedyn {
namespace {

// Inertia torque of a part, -(I_w omega_dot + omega x I_w omega).
Vec3 inertia_torque(const ElementState& es, const Part& part) {
  if (es.element->cardan) {
    // A spinning shaft: its parts' inertia torques, summed over the parts,
    // enter its dynamic coordinates directly (dynamic_coordinates.cpp).
    return zero3();
  }
  if (!part.full_inertia) {
    // Axisymmetric: omega and omega_dot are perpendicular to x for elements
    // without theta, so I_w omega = I_perp omega exactly and the gyroscopic
    // term omega x (I_perp omega) vanishes.
    return -part.perp * es.omegad;
  }
  // Element frame F = [x, z x x, z]: tau = -F (I_b w_dot_b + w_b x I_b w_b).
  const Mat3 F_rows{es.x, es.y, es.z};  // rows of F^T
  const Vec3 wb = mul(F_rows, es.omega);
  const Vec3 wdb = mul(F_rows, es.omegad);
  const Vec3 tb = -(mul(part.tensor, wdb) + cross(wb, mul(part.tensor, wb)));
  return tb[0] * es.x + tb[1] * es.y + tb[2] * es.z;
}

// Friction torque of a rate q about a fixed axis: -(f_v q + f_c sign q).
ex friction_about_axis(const Friction& f, const ex& rate) {
  return -(f.viscous * rate + f.coulomb * kd_sign(rate));
}

// Friction torque of a ball or universal joint on the relative angular velocity.
Vec3 friction_vector(const Friction& f, const Vec3& w_rel) {
  Vec3 t = -f.viscous * w_rel;
  if (!f.coulomb.is_zero()) {
    const ex norm = GiNaC::sqrt(dot(w_rel, w_rel));
    for (int k = 0; k < 3; ++k) t[k] -= f.coulomb * kd_safe_div(w_rel[k], norm);
  }
  return t;
}

// The nacelle's own generalised force on (v, theta_dot) (docs/method.md, "The
// articulated nacelle"): the parts, point masses at J_sigma + c moving at
// a_sigma = a + sigma (L/2) x_ddot with x_ddot = theta_ddot t - theta_dot^2
// x_h (c does not enter: a part translates); the links' masses at their
// midpoints, which move with p; the links' and the geared tool's inertia
// about z; friction in the 2 revolutes of every link.
void nacelle_forces(Derivation& d, const Vec3& external) {
  const Model& m = d.model;
  const Nacelle& nc = m.platform.nacelle;
  StageProgram& P = d.program;
  PlatformState& pf = d.platform;
  const ex half = nc.length / 2;
  const Vec3 xdd = P.intern("xdd_h_nacelle", pf.theta_dd * pf.t - (pf.theta_d * pf.theta_d) * pf.xh);
  const Vec3 a_left = P.intern("acc_part_left", pf.a - half * xdd);
  const Vec3 a_right = P.intern("acc_part_right", pf.a + half * xdd);
  const Vec3 f_left = P.intern("f_part_left", nc.left.mass * (m.gravity - a_left));
  const Vec3 f_right = P.intern("f_part_right", nc.right.mass * (m.gravity - a_right));
  ex link_mass = 0, inertia = nc.tool_ratio * nc.tool_ratio * nc.tool_inertia;
  for (const auto& link : nc.links) {
    link_mass += link.mass;
    inertia += link.inertia;
  }
  pf.force = P.intern("f_platform", f_left + f_right + link_mass * (m.gravity - pf.a) + external);
  const Friction& f = m.platform.joint;
  const int revolutes = 2 * static_cast<int>(nc.links.size());
  ex moment = half * (dot(pf.t, f_right) - dot(pf.t, f_left)) - inertia * pf.theta_dd;
  if (!f.viscous.is_zero() || !f.coulomb.is_zero())
    moment += revolutes * P.intern("T_nacelle_joint", -(f.viscous * pf.theta_d + f.coulomb * kd_sign(pf.theta_d)));
  if (d.options.wrench) moment += d.layout.wrench(3);
  pf.moment = P.intern("moment_platform", moment);
}

Friction sum(const Friction& a, const Friction& b) { return {a.viscous + b.viscous, a.coulomb + b.coulomb}; }

// The environment's force on the platform (at E, or at p), when the
// derivation takes a wrench; zero otherwise.
Vec3 external_force(const Derivation& d) {
  if (!d.options.wrench) return zero3();
  return {d.layout.wrench(0), d.layout.wrench(1), d.layout.wrench(2)};
}

}  // namespace

void derive_forces(Derivation& d) {
  const Model& m = d.model;
  StageProgram& P = d.program;
  P.set_stage(Stage::forces);

  // Efforts: one symbol per actuator, in file order; the idm's unknowns, the fdm's inputs.
  if (d.direction == Direction::inverse) {
    std::vector<std::string> names;
    for (const auto& a : d.layout.actuators()) {
      d.gamma.emplace_back("Gamma_" + a.ident);
      names.push_back(a.ident);
    }
    // The regressor: the dynamic parameters are unknowns too, and every
    // result splits into one coefficient per parameter (its column of Y).
    std::vector<GiNaC::symbol> unknowns = d.gamma;
    if (d.pi)
      for (const auto& prm : d.pi->list) {
        unknowns.push_back(prm.symbol);
        names.push_back(dynamic_ident(prm.name));
      }
    P.set_efforts(unknowns, names);
  } else {
    for (size_t k = 0; k < d.layout.actuators().size(); ++k) d.gamma.push_back(d.layout.gamma(k));
  }
  const auto& gamma = d.gamma;

  // Body forces of the parts: f = m (g - S_ddot), tau = inertia torque + e x f.
  for (auto& es : d.elements) {
    for (auto& ps : es.parts) {
      const Part& part = *ps.part;
      const std::string suffix = es.element->name + (part.at_output ? "_out" : "");
      Vec3 force = part.mass * (m.gravity - ps.acc);
      Vec3 tau = inertia_torque(es, part);
      if (d.pi) {
        // The regressor's part sits at its attachment point O with first
        // moments h: f gains -(omega_dot x h + omega x (omega x h)), the
        // moment about O gains h x (g - O_ddot).
        const Vec3 hb = d.pi->part_first_moment(part);
        const Vec3 h = hb[0] * es.x + hb[1] * es.y + hb[2] * es.z;
        force -= cross(es.omegad, h) + cross(es.omega, cross(es.omega, h));
        tau += cross(h, m.gravity - ps.acc);
      }
      ps.force = P.intern("f_" + suffix, force);
      tau += cross(ps.ecc, ps.force);
      ps.torque = P.intern("tau_" + suffix, tau);
    }
  }

  // Joints: actuator effort, rotor inertia and friction on relative rates.
  // A cardan motor turns with the tool (psi_dot): its torque enters the tool's row.
  ex cardan_motor = 0;
  size_t actuator = 0;
  for (size_t i = 0; i < d.elements.size(); ++i) {
    ElementState& es = d.elements[i];
    const Element& e = *es.element;
    const bool has_parent = es.index > 0;
    ElementState* parent = has_parent ? &d.elements[i - 1] : nullptr;
    const Vec3 w_rel = has_parent ? es.omega - parent->omega : es.omega;
    const Vec3 wd_rel = has_parent ? es.omegad - parent->omegad : es.omegad;
    Friction f = e.joint.friction;
    const bool joint_actuated = e.actuator && e.actuator->mobility == Mobility::joint;
    const bool d_actuated = e.actuator && e.actuator->mobility == Mobility::d;
    if (joint_actuated) f = sum(f, e.actuator->friction);

    if (es.fixed) {
      // no joint rate
    } else if (e.cardan) {
      const PlatformState& pf = d.platform;
      cardan_motor = P.intern("T_" + e.name, gamma[actuator] - e.actuator->rotor_inertia * pf.theta_dd +
                                                  friction_about_axis(f, pf.theta_d));
    } else if (e.joint.kind == JointKind::revolute || m.planar()) {
      const ex rate = P.intern("qd_" + e.name, dot(es.z, w_rel));
      ex torque = friction_about_axis(f, rate);
      if (joint_actuated) {
        const ex accel = e.actuator->rotor_inertia.is_zero() ? ex(0) : P.intern("qdd_" + e.name, dot(es.z, wd_rel));
        torque += gamma[actuator] - e.actuator->rotor_inertia * accel;
      }
      if (!torque.is_zero()) {
        const ex T = P.intern("T_" + e.name, torque);
        es.joint_torque += T * es.z;
        if (parent) parent->joint_torque -= T * es.z;
      }
    } else if (!f.viscous.is_zero() || !f.coulomb.is_zero()) {
      const Vec3 T = P.intern("T_" + e.name, friction_vector(f, w_rel));
      es.joint_torque += T;
      if (parent) parent->joint_torque -= T;
    }

    if (d_actuated) {
      const Actuator& a = *e.actuator;
      ex force = gamma[actuator] - a.rotor_inertia * es.ddd + friction_about_axis(sum(a.friction, e.slide), es.dd);
      es.d_force = P.intern("F_act_" + e.name, force);
    } else if (!e.slide.viscous.is_zero() || !e.slide.coulomb.is_zero()) {
      es.d_force = P.intern("F_slide_" + e.name, friction_about_axis(e.slide, es.dd));
    }
    if (e.actuator) ++actuator;
  }

  // The point platform's joint: a revolute about n joining leg 1's last
  // element to every other leg's last element.
  PlatformState& pf = d.platform;
  if (m.platform.kind == PlatformKind::point) {
    ElementState& first = d.elements[d.legs[0].last];
    const Friction& f = m.platform.joint;
    if (!f.viscous.is_zero() || !f.coulomb.is_zero()) {
      for (size_t l = 1; l < d.legs.size(); ++l) {
        ElementState& other = d.elements[d.legs[l].last];
        const std::string tag = other.element->name;
        const ex rate = P.intern("qd_E_" + tag, dot(d.n, other.omega - first.omega));
        const ex T = P.intern("T_E_" + tag, friction_about_axis(f, rate));
        other.joint_torque += T * d.n;
        first.joint_torque -= T * d.n;
      }
    }
    pf.force = P.intern("f_E", m.platform.mass * (m.gravity - pf.a) + external_force(d));
  } else {
    // Tip joints between each leg's last element and the platform.
    for (size_t l = 0; l < d.legs.size(); ++l) {
      const Tip& tip = m.legs[l].tip;
      if (tip.friction.viscous.is_zero() && tip.friction.coulomb.is_zero()) continue;
      ElementState& last = d.elements[d.legs[l].last];
      // A nacelle's part does not turn: the reaction on it does no work.
      const bool on_part = m.platform.kind == PlatformKind::nacelle;
      const Vec3 w_rel = on_part ? Vec3(-last.omega) : pf.omega - last.omega;
      const std::string tag = m.legs[l].name;
      Vec3 T;
      if (tip.kind == JointKind::revolute) {
        const ex rate = P.intern("qd_tip_" + tag, dot(tip.axis, w_rel));
        T = P.intern("T_tip_" + tag, friction_about_axis(tip.friction, rate)) * tip.axis;
      } else {
        T = P.intern("T_tip_" + tag, friction_vector(tip.friction, w_rel));
      }
      if (!on_part) pf.torque += T;
      last.joint_torque -= T;
    }
    if (m.platform.kind == PlatformKind::nacelle) {
      nacelle_forces(d, external_force(d));
    } else if (m.has_tool()) {
      // The tool turns on the platform about z: its inertia and bearing
      // friction, the motor that drives it, the environment's moment about z.
      const Tool& tool = m.platform.tool;
      pf.force = P.intern("f_platform", m.platform.mass * (m.gravity - pf.a) + external_force(d));
      ex moment = cardan_motor - tool.inertia * pf.theta_dd + friction_about_axis(tool.bearing, pf.theta_d);
      if (d.options.wrench) moment += d.layout.wrench(3);
      pf.moment = P.intern("moment_tool", moment);
    } else {
      pf.force = P.intern("f_platform", m.platform.mass * (m.gravity - pf.a) + external_force(d));
      if (m.platform.kind == PlatformKind::spatial) {
        // Euler in the platform frame: omega_b = R^T omega, tau = R tau_b.
        const Mat3& I = m.platform.inertia;
        const Vec3 wb = P.intern("omega_b", mul_transposed(pf.R, pf.omega));
        const Vec3 ab = P.intern("alpha_b", mul_transposed(pf.R, pf.alpha));
        const Vec3 tb = P.intern("tau_b", -(mul(I, ab) + cross(wb, mul(I, wb))));
        pf.torque += mul(pf.R, tb);
      }
      // The environment's moment about p (a translating platform's is carried
      // by the legs' structure: its row is not in the motion basis).
      if (d.options.wrench)
        for (int k = 0; k < 3; ++k) pf.torque[k] += d.layout.wrench(3 + k);
      pf.torque = P.intern("tau_platform", pf.torque);
    }
  }

  for (auto& es : d.elements)
    if (!es.fixed) es.joint_torque = P.intern("tau_joint_" + es.element->name, es.joint_torque);
}

}  // namespace kedyn
