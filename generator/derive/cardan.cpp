// A shaft driven through two in-phase cardans (docs/method.md, "The
// cardan-driven shaft"): a base motor about z turns the element, whose far
// cardan turns the tool about the same z. Its spin theta_dot = omega . x is
// not a state (its integral is not a function of the configuration); the
// cardans fix it from x, x_dot, the tool's direction t and psi_dot:
//   (omega - psi_dot z) . n = 0,  n = x - (x . t) t,  omega = x cross x_dot + theta_dot x,
// so theta_dot (1 - (x . t)^2) = psi_dot (x . z) + (x . t) t . (x cross x_dot),
// that is theta_dot = rho psi_dot + k . x_dot with rho = (x . z) / s2 and
// k = (x . t) (t cross x) / s2, s2 = 1 - (x . t)^2. Differentiating the
// constraint gives theta_ddot with the same s2. No angle, no trigonometry.
// The generalised force of the spin, F_theta = -I_a theta_ddot, goes onto
// x_dot (k F_theta) and onto the tool's row (rho F_theta), dynamic_coordinates.cpp.
#include "derive/derivation.hpp"
#include "derive/vec3.hpp"

namespace kedyn {

void cardan_spin(Derivation& d, ElementState& es, int order) {
  StageProgram& P = d.program;
  const PlatformState& pf = d.platform;
  const std::string& name = es.element->name;
  const Vec3& t = pf.x;  // the tool's direction (the tool cardan's pin)
  const Vec3& z = pf.z;
  // es.omega = x cross x_dot and es.omega_dot = x cross x_ddot stay the parts
  // perpendicular to x: the spin enters the inertia torques alone (forces.cpp).
  if (order == 1) {
    es.xt = P.intern("xt_" + name, dot(es.x, t));
    es.inv_s2 = P.intern("inv_s2_" + name, 1 / (1 - es.xt * es.xt));
    es.rho = P.intern("rho_" + name, dot(es.x, z) * es.inv_s2);
    es.t_cross_x = P.intern("t_x_" + name, cross(t, es.x));
    // (x . t) t . (x cross x_dot) = (x . t) x_dot . (t cross x)
    es.spin_d = P.intern("spin_d_" + name, es.rho * pf.theta_d + (es.xt * es.inv_s2) * dot(es.omega, t));
    return;
  }
  // The constraint differentiated, with x and t unit, x . x_dot = 0, t and t_dot perpendicular to z:
  //   s2 theta_ddot = psi_ddot (x . z) + psi_dot (x_dot . z) + (x . t) (x_ddot . (t cross x) + omega . t_dot)
  //                   + (d/dt x . t) (omega . t + 2 theta_dot (x . t)),  d/dt x . t = x_dot . t + x . t_dot.
  const Vec3& td = pf.xd;
  const ex xt_dot = P.intern("xt_dot_" + name, dot(es.xd, t) + dot(es.x, td));
  const ex s2_spin_dd = pf.theta_dd * dot(es.x, z) + pf.theta_d * dot(es.xd, z) +
                        es.xt * (dot(es.xdd, es.t_cross_x) + dot(es.omega, td)) +
                        xt_dot * (dot(es.omega, t) + 2 * es.spin_d * es.xt);
  es.spin_dd = P.intern("spin_dd_" + name, s2_spin_dd * es.inv_s2);
}

void cardan_guards(Derivation& d, const ElementState& es) {
  StageProgram& P = d.program;
  const std::string& name = es.element->name;
  const double thr2 = leg_singular_threshold * leg_singular_threshold;
  // A horizontal shaft locks the base cardan (x . z -> 0); x along t would
  // leave the spin undetermined (s2 -> 0, never on a Delta).
  const ex xz = P.intern("xz_" + name, dot(es.x, d.platform.z));
  // "leg NAME: " first, as every leg guard (the home check names the leg from it)
  const std::string leg = "leg " + d.model.legs[es.leg].name + ": ";
  P.add_guard(1, xz * xz, thr2, leg + "shaft " + name + " perpendicular to the motor axis (|x . z| < 1e-9)");
  // (from_pose has no spin: it computes x . t here)
  const ex xt = es.xt.is_zero() ? P.intern("xt_" + name, dot(es.x, d.platform.x)) : es.xt;
  P.add_guard(1, 1 - xt * xt, thr2, leg + "shaft " + name + " along the tool direction (1 - (x . t)^2 < 1e-18)");
}

}  // namespace kedyn
