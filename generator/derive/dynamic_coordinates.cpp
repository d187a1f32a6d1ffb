// Stage 4, dynamic coordinates and constraints (paper eq. 52-57,
// docs/method.md). Partial velocities of the redundant basis {x_dot_l, d_dot_l}
// project the resultants: F_x_l = d_l (forces beyond l) + sum lever f +
// tau x x_l, F_d_l = x_l . (forces beyond l + output part). Substituting the
// leg's motion constraint gives the generalised force on the tip velocity,
//   w = x_n (F_u - g . F_x_n / d_n) / kappa + F_x_n / d_n,
// and the robot's constraint sum_legs C_i^T w_i + W_platform = 0 is the
// linear implicit model A Gamma + b = 0 (eq. 58).
#include <stdexcept>

#include "derive/derivation.hpp"
#include "derive/vec3.hpp"

namespace kedyn {

void derive_dynamic_coordinates(Derivation& d) {
  const Model& m = d.model;
  StageProgram& P = d.program;
  P.set_stage(Stage::dynamic_coordinates);

  // The idm's leg forces (LegForce): a symbol mu per leg, an unknown while
  // the legs are derived; the efforts whose leg claims them leave the unknowns.
  // (square A only: redundant actuation's minimum norm is Gamma's)
  const bool inverse = d.direction == Direction::inverse && d.gamma.size() == d.rows.size();
  std::vector<GiNaC::symbol> mus;
  std::vector<GiNaC::symbol> entry_unknowns = P.efforts();
  const std::vector<std::string> entry_names = P.effort_names();
  if (inverse)
    for (const auto& leg : m.legs) {
      mus.emplace_back("mu_" + leg.name);
      P.add_effort(mus.back(), "mu_" + leg.name);
    }
  const PlatformState& pf = d.platform;
  auto claimable = [&](const GiNaC::symbol& g) {
    for (const auto& lf : d.leg_forces)
      if (d.gamma[lf.actuator] == g) return false;
    if (pf.moment.has(g)) return false;
    for (int c = 0; c < 3; ++c)
      if (pf.force[c].has(g) || pf.torque[c].has(g)) return false;
    return true;
  };

  std::vector<Vec3> leg_force(d.legs.size());  // C_i^T w_i, force part
  std::vector<Vec3> leg_torque(d.legs.size());
  std::vector<ex> leg_moment(d.legs.size());   // nacelle: C_i^T w_i's theta_dot row, sigma (L/2) t . w
  for (size_t l = 0; l < d.legs.size(); ++l) {
    LegState& leg = d.legs[l];
    const std::string& leg_name = m.legs[l].name;

    // Forces transmitted beyond each element: beyond[j] = sum of part forces of elements > j.
    std::vector<Vec3> beyond(leg.last - leg.first + 1, zero3());
    Vec3 acc = zero3();
    for (int j = leg.last; j >= leg.first; --j) {
      beyond[j - leg.first] = acc;
      if (j == leg.first) break;
      for (const auto& ps : d.elements[j].parts) acc += ps.force;
      acc = P.intern("f_beyond_" + d.elements[j - 1].element->name, acc);
    }
    auto translational = [&](int j) {  // d_j beyond + sum lever f
      const ElementState& es = d.elements[j];
      Vec3 t = es.d * beyond[j - leg.first];
      for (const auto& ps : es.parts) t += ps.lever * ps.force;
      return t;
    };
    auto torque_total = [&](int j) {
      const ElementState& es = d.elements[j];
      Vec3 t = es.joint_torque;
      for (const auto& ps : es.parts) t += ps.torque;
      return t;
    };
    auto F_d = [&](int j) {
      const ElementState& es = d.elements[j];
      Vec3 f = beyond[j - leg.first];
      for (const auto& ps : es.parts)
        if (ps.part->at_output) f += ps.force;
      return P.intern("F_d_" + es.element->name, dot(es.x, f) + es.d_force);
    };

    // Generalised force of the scalar rate u.
    const ElementState& k = d.elements[leg.rate_element];
    ex F_u;
    if (leg.rate == LegRate::revolute) {
      // F_u = y_k . F_x_k, and y_k . (tau x x_k) = z_k . tau for unit x_k perpendicular to z_k.
      F_u = P.intern("F_q_" + k.element->name,
                     dot(k.y, translational(leg.rate_element)) + dot(k.z, torque_total(leg.rate_element)));
    } else {
      F_u = F_d(leg.rate_element);
    }

    // Dynamic coordinate of the last element's direction, F_x_n.
    const ElementState& last = d.elements[leg.last];
    const Vec3 trans = P.intern("F_xf_" + last.element->name, translational(leg.last));
    const Vec3 tau = P.intern("tau_total_" + last.element->name, torque_total(leg.last));
    Vec3 F_xn = trans + cross(tau, last.x);
    ex F_theta = 0;
    if (last.element->cardan) {
      // A spinning shaft, I_w = I_p (1 - x x^T) + I_a x x^T, summed over its
      // parts: tau = -(I_w omega_dot + omega x I_w omega) = -I_p x cross
      // x_ddot - I_a (theta_ddot x + theta_dot x_dot) for a unit x (the
      // gyroscopic terms of I_p cancel those of omega_dot). So tau x x =
      // -I_p x_ddot_perp + I_a theta_dot (x cross x_dot), and its spin's
      // generalised force F_theta = x . tau = -I_a theta_ddot goes onto x_dot
      // as k F_theta, onto the tool's row as rho F_theta.
      ex perp = 0, axial = 0;
      for (const auto& ps : last.parts) perp += ps.part->perp, axial += ps.part->axial;
      const std::string& name = last.element->name;
      const ex x_xdd = P.intern("x_xdd_" + name, dot(last.x, last.xdd));
      F_theta = P.intern("F_theta_" + name, -axial * last.spin_dd);
      const ex k_F_theta = P.intern("kF_theta_" + name, (last.xt * last.inv_s2) * F_theta);
      F_xn += -perp * (last.xdd - x_xdd * last.x) + (axial * last.spin_d) * last.omega + k_F_theta * last.t_cross_x;
    }
    F_xn = P.intern("F_x_" + last.element->name, F_xn);
    // g . F_x_n; for a strut g = x_n and x_n . (tau x x_n) = 0.
    const ex gF = leg.rate == LegRate::strut ? dot(last.x, trans) : dot(leg.g, F_xn);
    const ex inv_d = P.intern("inv_d_" + last.element->name, 1 / last.d);
    const ex numer = F_u - gF * inv_d;  // kappa mu
    int claimed = -1;
    for (size_t k = 0; inverse && k < d.gamma.size(); ++k) {
      if (!numer.has(d.gamma[k])) continue;
      const ex c = numer.diff(d.gamma[k]);
      bool constant = true;
      for (const auto& u : entry_unknowns) constant = constant && !c.has(u);
      const GiNaC::symbol& g = d.gamma[k];
      const bool only_here = !gF.has(g) && !F_xn[0].has(g) && !F_xn[1].has(g) && !F_xn[2].has(g) && claimable(g);
      claimed = claimed == -1 && constant && only_here ? static_cast<int>(k) : -2;
    }
    ex mu;
    if (claimed >= 0) {
      const GiNaC::symbol& g = d.gamma[claimed];
      mu = mus[l];
      d.leg_forces.push_back({static_cast<size_t>(claimed), mus[l], leg.kappa,
                              P.intern("kappa_mu0_" + leg_name, numer.subs(g == 0)), numer.diff(g)});
    } else {
      // The fdm's mu splits into several parts: one division, then products.
      const ex inv_kappa = d.direction == Direction::forward && leg.rate != LegRate::strut
                               ? P.intern("inv_kappa_" + leg_name, 1 / leg.kappa)
                               : 1 / leg.kappa;
      mu = P.intern("mu_" + leg_name, numer * inv_kappa);
    }
    if (leg.leg_unknowns.empty()) {
      leg.w = P.intern("w_" + leg_name, mu * last.x + inv_d * F_xn);
    } else {
      // fdm: w = w0 + W a_tip + w_u u in the leg's own unknowns, then
      // those in terms of xdd: W's columns combine into w's xdd parts.
      const Vec3 w_local = P.intern("w_local_" + leg_name, mu * last.x + inv_d * F_xn);
      leg.w = P.intern("w_" + leg_name, subs(w_local, leg.leg_unknowns));
    }
    leg_force[l] = leg.w;
    if (m.platform.kind == PlatformKind::spatial) leg_torque[l] = cross(leg.r, leg.w);
    if (m.platform.kind == PlatformKind::nacelle)
      leg_moment[l] = (m.legs[l].part * m.platform.nacelle.length / 2) * dot(d.platform.t, leg.w);
    if (last.element->cardan) leg_moment[l] = (last.rho * F_theta).subs(leg.leg_unknowns);
  }
  if (d.direction == Direction::forward) {
    // the rows' unknowns: xdd alone again, without the legs' own
    P.set_efforts({P.efforts().begin(), P.efforts().begin() + d.rows.size()},
                  {P.effort_names().begin(), P.effort_names().begin() + d.rows.size()});
  }

  if (inverse) {
    // the unknowns: each claimed effort's leg force in its place
    std::vector<GiNaC::symbol> unknowns = entry_unknowns;
    for (const auto& lf : d.leg_forces) unknowns[lf.actuator] = lf.mu;
    P.set_efforts(unknowns, entry_names);
  }
  // Rows of the retained twist components: A Gamma + b = 0 (idm), or
  // M xdd + b = 0 with Gamma an input (fdm).
  const auto& unknowns = P.efforts();
  // M is the mass matrix seen by the twist's rows (the virtual power of
  // rigid bodies' inertia forces: M = -sum J_b^T M_b J_b), symmetric: its
  // entries below the diagonal are those above, not derived again.
  const bool mirrored = d.direction == Direction::forward;
  const std::string matrix = d.direction == Direction::forward ? "M_" : "A_";
  d.A.assign(d.rows.size(), std::vector<ex>(unknowns.size()));
  d.b.assign(d.rows.size(), 0);
  static const char* axis[] = {"x", "y", "z"};
  for (size_t i = 0; i < d.rows.size(); ++i) {
    const int r = d.rows[i];
    ex eq = r < 3 ? d.platform.force[r] : r == axis_row ? d.platform.moment : d.platform.torque[r - 3];
    for (size_t l = 0; l < d.legs.size(); ++l)
      eq += r < 3 ? leg_force[l][r] : r == axis_row ? leg_moment[l] : leg_torque[l][r - 3];
    const std::string row = r == axis_row ? std::string(m.has_tool() ? "psi" : "theta")
                                          : std::string(r < 3 ? "f" : "t") + axis[r % 3];
    for (const auto& lf : d.leg_forces)
      if (eq.has(d.gamma[lf.actuator]))
        throw std::logic_error("dynamic coordinates: a claimed effort reaches row " + row);
    GiNaC::exmap zero;
    for (const auto& g : unknowns) zero[g] = 0;
    d.b[i] = P.intern("b_" + row, eq.subs(zero));
    // The regressor's further unknowns are the dynamic parameters: their
    // coefficients are B of A Gamma + B pi = 0 (solve.cpp splits them off).
    const size_t efforts = d.pi ? d.gamma.size() : unknowns.size();
    for (size_t k = 0; k < unknowns.size(); ++k) {
      if (mirrored && k < i) {
        d.A[i][k] = d.A[k][i];
        continue;
      }
      d.A[i][k] = P.intern((k < efforts ? matrix : std::string("B_")) + row + "_" + P.effort_names()[k],
                           eq.diff(unknowns[k]));
    }
  }
}

}  // namespace kedyn
