// The Jacobian of the joint coordinates, q_dot = J X_dot (docs/method.md,
// "The Jacobian"). X_dot holds the retained components of the platform twist
// (point: E_dot; translating: v, and a tool's psi_dot; spatial: v, omega; nacelle: v, theta_dot). Each leg's motion
// constraint gives its scalar rate u = x_n . v_tip / kappa with
// v_tip = C X_dot (the motion constraints), and an actuator's
// joint rate is u itself, or for an actuated last element of a planar leg
// its relative turn rate n . (x_n x x_n_dot) minus the previous element's,
// with x_n_dot = (v_tip - g u) / d_n. No inverse: J's rows are divisions by
// kappa, which the constraints stage guards (leg_singular).
#include <fmt/format.h>

#include <stdexcept>

#include "derive/derivation.hpp"
#include "derive/vec3.hpp"

namespace kedyn {

void derive_jacobian(Derivation& d) {
  const Model& m = d.model;
  StageProgram& P = d.program;
  P.set_stage(Stage::solve);
  // X_dot as placeholder symbols: J's entries are the coefficients of q_dot.
  std::vector<GiNaC::symbol> twist;
  for (int r : d.rows) twist.emplace_back(fmt::format("X_dot_{}", r));
  Vec3 v = zero3(), omega = zero3();
  for (size_t c = 0; c < d.rows.size(); ++c) {
    const int r = d.rows[c];
    if (r == axis_row) omega = twist[c] * d.platform.z;  // the links turn at theta_dot about z
    else (r < 3 ? v[r] : omega[r - 3]) = twist[c];
  }

  // The coefficients of a linear form in X_dot.
  auto coefficients = [&](const ex& form) {
    const ex e = form.expand();
    std::vector<ex> c;
    for (const auto& t : twist) c.push_back(e.coeff(t, 1));
    return c;
  };
  const auto& acts = d.layout.actuators();
  d.solution.clear();
  for (const auto& act : acts) {
    int e = 0;
    while (d.elements[e].element->name != act.element) ++e;
    const ElementState& es = d.elements[e];
    const LegState& leg = d.legs[es.leg];
    const ElementState& last = d.elements[leg.last];
    // a tool turns, but the legs' tips translate with p
    const bool turning = m.platform.kind == PlatformKind::spatial || m.platform.kind == PlatformKind::nacelle;
    const Vec3 v_tip = turning ? v + cross(omega, leg.r) : v;
    // u = (C^T x_n / kappa) . X_dot
    const ex inv_kappa = P.intern("inv_kappa_" + m.legs[es.leg].name, 1 / leg.kappa);
    std::vector<ex> row = coefficients(dot(last.x, v_tip));
    for (auto& r : row) r *= inv_kappa;
    if (es.element->cardan) {
      // the motor turns with the tool: q_dot = psi_dot
      for (size_t c = 0; c < row.size(); ++c) row[c] = d.rows[c] == axis_row ? 1 : 0;
    } else if (e == leg.rate_element) {
      // base revolute (z . (x_k x u y_k) = u for a unit x_k perpendicular to z), slider or strut: q_dot = u
    } else if (e == leg.last && act.mobility == "joint") {
      // q_dot = z . (x_n x x_n_dot) - (u if the previous element turns), x_n_dot = (v_tip - g u) / d_n
      const ex inv_d = 1 / last.d;
      const std::vector<ex> turn = coefficients(dot(last.z, cross(last.x, v_tip)));
      ex along_g = dot(last.z, cross(last.x, leg.g)) * inv_d;
      if (leg.rate == LegRate::revolute && leg.rate_element == e - 1) along_g += 1;
      for (size_t c = 0; c < row.size(); ++c) row[c] = turn[c] * inv_d - along_g * row[c];
    } else {
      throw std::logic_error("jacobian: actuator " + act.name + " is not moved by its leg's rate");
    }
    for (size_t c = 0; c < twist.size(); ++c)
      d.solution.push_back(P.intern(fmt::format("J_{}_{}", act.ident, twist_name(m, d.rows[c])), row[c]));
  }
}

}  // namespace kedyn
