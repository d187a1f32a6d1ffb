// from_pose (docs/kernel-api.md, "Front ends"): the element states (s, sd,
// sdd) of a platform pose, twist and acceleration. Each leg's inverse
// kinematics is closed-form, one square root per leg, no trigonometry, in
// the working mode of home: branches (+1 where absent), exactly as the
// generator's own numeric inverse kinematics (numeric/static_state.cpp):
//   strut:    d_n = |w|, x_n = w / d_n
//   slider:   d_k = w . x_k - b sqrt((w . x_k)^2 - |w|^2 + d_n^2)
//   revolute: x_k = (c w_perp + b sqrt(|w_perp|^2 - c^2) z x w_perp) / |w_perp|^2,
//             c = (|w|^2 + d_k^2 - d_n^2) / (2 d_k), w_perp = w - (w . z) z
// with w the tip less the leg's constant points, then x_n = (w - d_k x_k) / d_n.
// A negative radicand is Status::unreachable. The rates follow by the
// projection rule of the motion constraints (u = x_n . v_tip / kappa, x_dot_n =
// (v_tip - g u) / d_n), the accelerations by the second-order kinematics of
// accelerations.cpp.
#include "derive/derivation.hpp"
#include "derive/vec3.hpp"
#include "model/error.hpp"

namespace kedyn {
namespace {

constexpr int unreachable_status = 4;
constexpr double tiny_length2 = 1e-30;  // m^2: a tip on its base or on the joint axis

Vec3 pose_vec(const Derivation& d, int array, int offset) {
  const Model& m = d.model;
  Vec3 v;
  for (int k = 0; k < 3; ++k) {
    if (m.planar() && k == m.plane_axis) {
      v[k] = 0;
      continue;
    }
    const Layout& L = d.layout;
    v[k] = array == 0 ? ex(L.pose(offset + k)) : array == 1 ? ex(L.twist(offset + k)) : ex(L.accel(offset + k));
  }
  return v;
}

}  // namespace

// The platform's motion from the pose, twist and accel arrays (from_joints'
// last step: the rates from X_dot and X_ddot), and every leg's tip offset r
// (rotating with the platform or the nacelle's links).
void platform_from_pose(Derivation& d, std::vector<Vec3>& tips, std::vector<Vec3>& tip_velocities) {
  const Model& m = d.model;
  StageProgram& P = d.program;
  PlatformState& pf = d.platform;
  const bool from_dof_rates = d.direction == Direction::fj_finish;
  Vec3 dof_v = zero3(), dof_a = zero3(), dof_omega = zero3(), dof_alpha = zero3();
  ex dof_theta_d = 0, dof_theta_dd = 0;
  for (size_t c = 0; c < d.rows.size() && from_dof_rates; ++c) {
    const int r = d.rows[c];
    const ex xd = d.layout.xdot(static_cast<int>(c)), xdd = d.layout.xddot(static_cast<int>(c));
    if (r == axis_row) dof_theta_d = xd, dof_theta_dd = xdd;
    else if (r < 3) dof_v[r] = xd, dof_a[r] = xdd;
    else dof_omega[r - 3] = xd, dof_alpha[r - 3] = xdd;
  }
  pf.p = pose_vec(d, 0, 0);
  pf.v = from_dof_rates ? dof_v : pose_vec(d, 1, 0);
  pf.a = from_dof_rates ? dof_a : pose_vec(d, 2, 0);
  // The direction x that turns about z (the nacelle's links, a tool's t):
  // x_dot = theta_dot t, x_ddot = theta_ddot t - theta_dot^2 x_h (from_joints'
  // X_dot), or theta_dot = t . x_dot and theta_ddot = t . x_ddot.
  auto turning_direction = [&](bool nacelle) {
    pf.z = nacelle ? m.platform.nacelle.axis : m.platform.tool.axis;
    pf.x = pose_vec(d, 0, 3);
    pf.t = P.intern(nacelle ? "t_nacelle" : "z_x_t_tool", cross(pf.z, pf.x));
    pf.xh = P.intern(nacelle ? "x_h_nacelle" : "t_h_tool", cross(pf.t, pf.z));
    if (from_dof_rates) {
      pf.theta_d = dof_theta_d;
      pf.theta_dd = dof_theta_dd;
      pf.xd = P.intern(nacelle ? "xd_nacelle" : "td_tool", pf.theta_d * pf.t);
      pf.xdd = P.intern(nacelle ? "xdd_nacelle" : "tdd_tool", pf.theta_dd * pf.t - (pf.theta_d * pf.theta_d) * pf.xh);
    } else {
      pf.xd = pose_vec(d, 1, 3);
      pf.xdd = pose_vec(d, 2, 3);
      pf.theta_d = P.intern(nacelle ? "theta_dot" : "psi_dot", dot(pf.t, pf.xd));
      pf.theta_dd = P.intern(nacelle ? "theta_ddot" : "psi_ddot", dot(pf.t, pf.xdd));
    }
  };
  switch (m.platform.kind) {
    case PlatformKind::point:
      break;
    case PlatformKind::translating:
      if (m.has_tool()) turning_direction(false);  // the tips translate with p
      break;
    case PlatformKind::spatial:
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          if (m.planar() && (i == m.plane_axis || j == m.plane_axis)) pf.R[i][j] = i == j ? 1 : 0;
          else pf.R[i][j] = d.layout.pose(3 + 3 * i + j);
        }
      for (int k = 0; k < 3; ++k) {
        const bool kept = !m.planar() || k == m.plane_axis;
        pf.omega[k] = from_dof_rates ? dof_omega[k] : kept ? ex(d.layout.twist(3 + k)) : ex(0);
        pf.alpha[k] = from_dof_rates ? dof_alpha[k] : kept ? ex(d.layout.accel(3 + k)) : ex(0);
      }
      for (size_t l = 0; l < d.legs.size(); ++l)
        d.legs[l].r = P.intern("r_" + m.legs[l].name, mul(pf.R, m.legs[l].attach));
      break;
    case PlatformKind::nacelle: {
      turning_direction(true);
      pf.omega = pf.theta_d * pf.z;
      pf.alpha = pf.theta_dd * pf.z;
      const ex half = m.platform.nacelle.length / 2;
      for (size_t l = 0; l < d.legs.size(); ++l)
        d.legs[l].r = P.intern("r_" + m.legs[l].name, (m.legs[l].part * half) * pf.xh);
      break;
    }
  }
  for (size_t l = 0; l < d.legs.size(); ++l) {
    const std::string& name = m.legs[l].name;
    if (m.platform.kind == PlatformKind::point) {
      tips.push_back(pf.p);
      tip_velocities.push_back(pf.v);
      continue;
    }
    // a spatial platform's attach point turns (it is in r); the others' is a world offset
    const Vec3 b = m.platform.kind == PlatformKind::spatial ? zero3() : m.legs[l].attach;
    tips.push_back(P.intern("tip_" + name, pf.p + d.legs[l].r + b));
    tip_velocities.push_back(P.intern("v_tip_" + name, pf.v + cross(pf.omega, d.legs[l].r)));
  }
}

LegChain leg_chain(const Derivation& d, int l) {
  const LegState& leg = d.legs[l];
  LegChain c;
  // The leg's structure (constraints.cpp checks it): fixed elements, one rate, the last.
  for (int j = leg.first; j < leg.last; ++j) {
    const ElementState& es = d.elements[j];
    if (!es.fixed || es.varying_d) c.rate = j;
  }
  if (c.rate < 0) c.rate = leg.last;  // a strut
  const ElementState& k = d.elements[c.rate];
  c.kind = c.rate == leg.last ? LegRate::strut : k.fixed ? LegRate::slider : LegRate::revolute;
  c.offset = d.model.legs[l].base;
  for (int j = leg.first; j < leg.last; ++j)
    if (j != c.rate) c.offset = c.offset + d.elements[j].d * d.elements[j].x;
  return c;
}

void add_element_records(Derivation& d) {
  for (const auto& ref : elements_in_order(d.model)) {
    ElementState es;
    es.element = ref.element;
    es.leg = ref.leg;
    es.index = ref.index;
    const Element& e = *ref.element;
    es.fixed = e.joint.kind == JointKind::fixed;
    es.varying_d = e.type == ElementType::telescopic;
    es.x = es.fixed ? e.joint.direction : zero3();
    es.xd = es.xdd = zero3();
    es.d = es.varying_d ? ex(0) : e.length;
    es.dd = es.ddd = 0;
    es.z = e.joint.axis;
    d.elements.push_back(std::move(es));
  }
  add_leg_records(d);
}

int leg_actuator(const Derivation& d, int l) {
  const LegChain c = leg_chain(d, l);
  const auto& acts = d.layout.actuators();
  for (size_t k = 0; k < acts.size(); ++k)
    if (acts[k].element == d.elements[c.rate].element->name) return static_cast<int>(k);
  throw FrontEndUnavailable("leg " + d.model.legs[l].name + " has no actuator on its rate element " +
                            d.elements[c.rate].element->name);
}

namespace {

// One leg's closed-form inverse kinematics: the directions (and a slider's or
// strut's length) of its elements.
void leg_inverse_kinematics(Derivation& d, int l, const Vec3& tip) {
  const Model& m = d.model;
  StageProgram& P = d.program;
  LegState& leg = d.legs[l];
  const std::string& name = m.legs[l].name;
  const LegChain chain = leg_chain(d, l);
  const int rate = chain.rate;
  ElementState& last = d.elements[leg.last];
  if (d.direction == Direction::fj_finish && !last.element->cardan) {
    // from_joints: the joint point P (start of the last element) is known, and q
    // (a cardan shaft's q is the tool's angle: its length and direction follow from the tip below)
    const Vec3 point = joint_point(d, l, 0);
    const ex q = d.layout.q(leg_actuator(d, l));
    const Vec3 along_last = tip - point;
    ElementState& k = d.elements[rate];
    switch (chain.kind) {
      case LegRate::strut:
        last.d = q;
        break;
      case LegRate::slider:
        k.d = q;
        break;
      case LegRate::revolute:
        // x_k = (P - A - o) / d_k: the difference first, so that its constant stays a plain offset
        k.x = P.intern("x_" + k.element->name, (1 / k.d) * P.intern("arm_" + name, point - chain.offset));
        break;
    }
    last.x = P.intern("x_" + last.element->name, (1 / last.d) * along_last);
    return;
  }
  // w: the tip less every constant step of the chain
  const Vec3 w = P.intern("w_ik_" + name, tip - chain.offset);
  const double branch = m.home.branches.empty() ? 1.0 : m.home.branches[l];
  const std::string& last_name = last.element->name;
  if (rate == leg.last) {
    const ex w2 = P.intern("w2_ik_" + name, dot(w, w));
    P.add_guard(unreachable_status, w2, tiny_length2, "leg " + name + ": its tip is on its base");
    last.d = P.intern("d_" + last_name, GiNaC::sqrt(w2));
    last.x = P.intern("x_" + last_name, (1 / last.d) * w);
    return;
  }
  ElementState& k = d.elements[rate];
  const std::string& k_name = k.element->name;
  if (k.fixed) {  // slider
    const ex bq = P.intern("wx_ik_" + name, dot(w, k.x));
    const ex disc = P.intern("disc_ik_" + name, bq * bq - dot(w, w) + last.d * last.d);
    P.add_guard(unreachable_status, disc, 0, "leg " + name + ": its last element " + last_name + " cannot reach the tip");
    k.d = P.intern("d_" + k_name, bq - branch * GiNaC::sqrt(disc));
  } else {  // revolute
    const Vec3 w_perp = P.intern("w_perp_ik_" + name, w - dot(w, k.z) * k.z);
    const ex wp2 = P.intern("wp2_ik_" + name, dot(w_perp, w_perp));
    P.add_guard(unreachable_status, wp2, tiny_length2, "leg " + name + ": its tip is on the axis of " + k_name);
    const ex c = P.intern("c_ik_" + name, (dot(w, w) + k.d * k.d - last.d * last.d) / (2 * k.d));
    const ex disc = P.intern("disc_ik_" + name, wp2 - c * c);
    P.add_guard(unreachable_status, disc, 0, "leg " + name + ": the tip is out of its workspace");
    const ex root = P.intern("root_ik_" + name, branch * GiNaC::sqrt(disc));
    const ex inv_wp2 = P.intern("inv_wp2_ik_" + name, 1 / wp2);
    k.x = P.intern("x_" + k_name, inv_wp2 * (c * w_perp + root * cross(k.z, w_perp)));
  }
  last.x = P.intern("x_" + last_name, (1 / last.d) * (w - k.d * k.x));
}

// The rates by the projection rule: u = x_n . v_tip / kappa, then x_dot_n and
// the rate element's x_dot_k = u y_k (revolute) or d_dot (slider, strut).
void leg_rates(Derivation& d, int l, const Vec3& v_tip) {
  StageProgram& P = d.program;
  LegState& leg = d.legs[l];
  const std::string& name = d.model.legs[l].name;
  ElementState& last = d.elements[leg.last];
  ElementState& k = d.elements[leg.rate_element];
  const ex u = P.intern("u_" + name, leg.rate == LegRate::strut ? dot(last.x, v_tip)
                                                                  : dot(last.x, v_tip) / leg.kappa);
  const ex inv_d = P.intern("inv_d_" + last.element->name, 1 / last.d);
  last.xd = P.intern("xd_" + last.element->name, inv_d * (v_tip - u * leg.g));
  switch (leg.rate) {
    case LegRate::revolute: k.xd = P.intern("xd_" + k.element->name, u * k.y); break;
    case LegRate::slider: k.dd = u; break;
    case LegRate::strut: last.dd = u; break;
  }
}

}  // namespace

void derive_from_pose(Derivation& d) {
  const Model& m = d.model;
  StageProgram& P = d.program;
  P.set_stage(Stage::kinematics);
  if (m.planar()) d.n[m.plane_axis] = 1;
  // Element and leg records: constant directions and lengths now, the rest below.
  add_element_records(d);
  std::vector<Vec3> tips, tip_velocities;
  platform_from_pose(d, tips, tip_velocities);
  for (size_t l = 0; l < d.legs.size(); ++l) leg_inverse_kinematics(d, static_cast<int>(l), tips[l]);
  for (auto& es : d.elements) {
    const bool turns_about_axis = es.element->joint.kind == JointKind::revolute || (m.planar() && !es.fixed);
    if (turns_about_axis) es.y = P.intern("y_" + es.element->name, cross(es.z, es.x));
  }
  derive_constraints(d);  // kappa, g and the leg singularity
  P.set_stage(Stage::kinematics);
  for (size_t l = 0; l < d.legs.size(); ++l) leg_rates(d, static_cast<int>(l), tip_velocities[l]);
  derive_element_accelerations(d);

  // s, sd, sdd in the layout's order; the platform's entries copy the pose.
  auto push = [&](const Vec3& v) {
    for (int c = 0; c < 3; ++c) d.solution.push_back(m.planar() && c == m.plane_axis ? ex(0) : v[c]);
  };
  const PlatformState& pf = d.platform;
  for (int order = 0; order < 3; ++order) {
    for (const auto& es : d.elements) {
      if (!es.fixed) push(order == 0 ? es.x : order == 1 ? es.xd : es.xdd);
      if (es.varying_d) d.solution.push_back(order == 0 ? es.d : order == 1 ? es.dd : es.ddd);
    }
    if (m.platform.kind != PlatformKind::point) push(order == 0 ? pf.p : order == 1 ? pf.v : pf.a);
    if (m.platform.kind == PlatformKind::spatial) {
      if (order == 0)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) d.solution.push_back(pf.R[i][j]);
      else
        for (int c = 0; c < 3; ++c) d.solution.push_back(order == 1 ? pf.omega[c] : pf.alpha[c]);
    }
    if (m.turns_about_axis()) push(order == 0 ? pf.x : order == 1 ? pf.xd : pf.xdd);
  }
}

}  // namespace kedyn
