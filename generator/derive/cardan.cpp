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
#include "derive/derivation.hpp"
#include "derive/vec3.hpp"

namespace kedyn {

void cardan_spin(Derivation& d, ElementState& es, int order) {
  StageProgram& P = d.program;
  const PlatformState& pf = d.platform;
  const std::string& name = es.element->name;
  const Vec3& t = pf.x;  // the tool's direction (the tool cardan's pin)
  const Vec3& z = pf.z;
  if (order == 1) {
    const ex xt = es.xt = P.intern("xt_" + name, dot(es.x, t));
    const ex inv_s2 = es.inv_s2 = P.intern("inv_s2_" + name, 1 / (1 - xt * xt));
    es.rho = P.intern("rho_" + name, dot(es.x, z) * inv_s2);
    es.k = P.intern("k_" + name, (xt * inv_s2) * cross(t, es.x));
    es.spin_d = P.intern("spin_d_" + name, es.rho * pf.theta_d + dot(es.k, es.xd));
    es.omega = P.intern("omega_spin_" + name, es.omega + es.spin_d * es.x);
    return;
  }
  // theta_ddot s2 = psi_ddot (x . z) - (x cross x_ddot) . n - theta_dot (x_dot . n)
  //                 - (omega - psi_dot z) . n_dot,
  // with (x cross x_ddot) . n = -(x . t) t . (x cross x_ddot), x_dot . n = -(x . t)(x_dot . t)
  // (x unit, x . x_dot = 0) and n_dot = x_dot - (x_dot . t + x . t_dot) t - (x . t) t_dot.
  const Vec3& td = pf.xd;
  const ex& xt = es.xt;
  const Vec3 x_cross_xdd = cross(es.x, es.xdd);
  const Vec3 n_dot = es.xd - (dot(es.xd, t) + dot(es.x, td)) * t - xt * td;
  const ex s2_spin_dd = pf.theta_dd * dot(es.x, z) + xt * dot(t, x_cross_xdd) + (es.spin_d * xt) * dot(es.xd, t) -
                        dot(es.omega - pf.theta_d * z, n_dot);
  es.spin_dd = P.intern("spin_dd_" + name, s2_spin_dd * es.inv_s2);
  es.omegad = P.intern("omegad_spin_" + name, x_cross_xdd + es.spin_dd * es.x + es.spin_d * es.xd);
}

void cardan_guards(Derivation& d, const ElementState& es) {
  StageProgram& P = d.program;
  const std::string& name = es.element->name;
  const double thr2 = leg_singular_threshold * leg_singular_threshold;
  // A horizontal shaft locks the base cardan (x . z -> 0); x along t would
  // leave the spin undetermined (s2 -> 0, never on a Delta).
  const ex xz = P.intern("xz_" + name, dot(es.x, d.platform.z));
  P.add_guard(1, xz * xz, thr2, "cardan " + name + ": |x . z| < 1e-9 (shaft perpendicular to the motor axis)");
  P.add_guard(1, 1 - es.xt * es.xt, thr2, "cardan " + name + ": 1 - (x . t)^2 < 1e-18 (shaft along the tool direction)");
}

}  // namespace kedyn
