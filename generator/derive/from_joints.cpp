// from_joints' internal steps (docs/kernel-api.md, "Front ends";
// docs/method.md, "From the joints"). The kernel's from_joints runs them in
// a bounded Newton loop (emit/from_joints_source.cpp):
//   fj_joint_points  q, q_dot, q_ddot -> each leg's joint point P (the start
//                    of its last element) and its rates; the only place a
//                    kernel takes cos and sin (of the joint angles)
//   fj_guess         the state passed in -> the pose Newton starts from
//   fj_closure       pose -> rho_i = (|w_i|^2 - l_i^2) / (2 l_i^2), w_i = B_i - P_i,
//                    and its Jacobian K, row i = d(w_i . B_i) / dX / l_i^2
//   fj_update        pose, delta -> p + delta_v, Cayley(delta_omega) R, or the
//                    nacelle's x turned by delta_theta
//   fj_velocity      K X_dot + b_v = 0, the closures differentiated once
//   fj_acceleration  K X_ddot + b_a = 0, twice (b_a reads X_dot)
// B_i is leg i's tip, l_i its last element's length (a strut's: q_i).
#include <fmt/format.h>

#include <cmath>

#include "derive/derivation.hpp"
#include "derive/vec3.hpp"
#include "model/error.hpp"
#include "numeric/static_state.hpp"

namespace kedyn {
namespace {

constexpr int unreachable_status = 4;
constexpr double tiny_length = 1e-12;  // m: a strut reading no longer than this is unreachable

// The platform's linear and angular velocity as linear forms in the entries
// of `rates` (X_dot or X_ddot, one per retained row).
void platform_rates(const Derivation& d, const std::vector<ex>& rates, Vec3& v, Vec3& omega) {
  v = omega = zero3();
  for (size_t c = 0; c < d.rows.size(); ++c) {
    const int r = d.rows[c];
    // the nacelle's links turn the tips about z; a tool turns alone
    if (r == axis_row) omega = d.model.has_tool() ? zero3() : rates[c] * d.model.platform.nacelle.axis;
    else (r < 3 ? v[r] : omega[r - 3]) = rates[c];
  }
}

std::vector<ex> dof_symbols(const Derivation& d, InputArray a) {
  std::vector<ex> out;
  for (size_t c = 0; c < d.rows.size(); ++c) {
    const int i = static_cast<int>(c);
    out.push_back(a == InputArray::xdot ? ex(d.layout.xdot(i)) : a == InputArray::xddot ? ex(d.layout.xddot(i))
                                                                                       : ex(d.layout.delta(i)));
  }
  return out;
}

// The direction an actuated revolute element's angle is measured from:
// zero: in the file, else the element's x at home (default parameters), else
// (no home: in the file) the world axis e_x, or e_y if z is along e_x, made
// perpendicular to z.
Vec3 zero_direction(const Derivation& d, const ElementState& k, const NumericInputs& home) {
  if (k.element->actuator->zero) return *k.element->actuator->zero;
  if (d.model.home.given) {
    const int o = d.layout.state_offset(k.element->name + ".x");
    return {home.s[o], home.s[o + 1], home.s[o + 2]};
  }
  const AtDefaults num(d.model);
  const std::array<double, 3> z = num(k.z);
  std::array<double, 3> e{1, 0, 0};
  if (std::fabs(z[0]) > 0.9) e = {0, 1, 0};
  const double along = e[0] * z[0] + e[1] * z[1] + e[2] * z[2];
  double norm = 0;
  for (int c = 0; c < 3; ++c) e[c] -= along * z[c], norm += e[c] * e[c];
  norm = std::sqrt(norm);
  return {e[0] / norm, e[1] / norm, e[2] / norm};
}

NumericInputs home_state(const Derivation& d) {
  const Model& m = d.model;
  const auto reference = derive(m, Direction::jacobian);
  NumericInputs in;
  std::string why;
  int leg = 0;
  std::array<double, 3> p = m.home.p;
  // (the home check reports an unreachable home at the leg; without a home, no default zero)
  if (!static_state_at(*reference, p, m.home.R, in, why, leg))
    throw FrontEndUnavailable("it measures joint angles from each actuated element's x at home, but leg " +
                              m.legs[leg].name + " cannot reach home (give the actuators a zero:)");
  return in;
}

// q, q_dot, q_ddot -> P, P_dot, P_ddot of every leg.
void derive_joint_points(Derivation& d) {
  StageProgram& P = d.program;
  bool needs_home = false;
  for (size_t l = 0; l < d.legs.size(); ++l) {
    const LegChain c = leg_chain(d, static_cast<int>(l));
    needs_home = needs_home || (c.kind == LegRate::revolute && !d.elements[c.rate].element->actuator->zero &&
                                d.model.home.given);
  }
  const NumericInputs home = needs_home ? home_state(d) : NumericInputs{};
  for (size_t li = 0; li < d.legs.size(); ++li) {
    const int l = static_cast<int>(li);
    const std::string& name = d.model.legs[l].name;
    const LegChain c = leg_chain(d, l);
    const int a = leg_actuator(d, l);
    const ex q = d.layout.q(a), qd = d.layout.qd(a), qdd = d.layout.qdd(a);
    const ElementState& k = d.elements[c.rate];
    Vec3 point = c.offset, rate = zero3(), acc = zero3();
    if (k.element->cardan) {
      // The motor's angle is the tool's: t_q = cos q t_home + sin q (z x t_home), in the
      // joint point's slots with its rates (t_q turns at q_dot about z).
      const Vec3& z = d.model.platform.tool.axis;
      const auto& th = d.model.home.t;
      const Vec3 t0{th[0], th[1], th[2]};
      const ex cq = P.intern("cos_q_" + k.element->name, GiNaC::cos(q));
      const ex sq = P.intern("sin_q_" + k.element->name, GiNaC::sin(q));
      point = P.intern("t_q_" + k.element->name, cq * t0 + sq * cross(z, t0));
      const Vec3 turn = P.intern("z_x_t_q_" + k.element->name, cross(z, point));
      rate = qd * turn;
      acc = qdd * turn - (qd * qd) * point;
    } else switch (c.kind) {
      case LegRate::strut:
        P.add_guard(unreachable_status, q, tiny_length, "leg " + name + ": its strut length is not positive");
        break;
      case LegRate::slider:
        point = point + q * k.x;
        rate = qd * k.x;
        acc = qdd * k.x;
        break;
      case LegRate::revolute: {
        // x_k = cos q zero + sin q (z x zero); y_k = z x x_k
        const Vec3 zero = zero_direction(d, k, home);
        const ex cq = P.intern("cos_q_" + k.element->name, GiNaC::cos(q));
        const ex sq = P.intern("sin_q_" + k.element->name, GiNaC::sin(q));
        const Vec3 xk = P.intern("x_" + k.element->name, cq * zero + sq * cross(k.z, zero));
        const Vec3 yk = P.intern("y_" + k.element->name, cross(k.z, xk));
        point = point + k.d * xk;
        rate = (k.d * qd) * yk;
        acc = (k.d * qdd) * yk - (k.d * qd * qd) * xk;
        break;
      }
    }
    const char* what[] = {"P_", "Pd_", "Pdd_"};
    const Vec3 parts[] = {point, rate, acc};
    for (int o = 0; o < 3; ++o) {
      const Vec3 v = P.intern(what[o] + name, parts[o]);
      for (int i = 0; i < 3; ++i) d.solution.push_back(v[i]);
    }
  }
}

// The pose held in s: the platform's entries, or for a point platform E from leg 1.
void derive_guess(Derivation& d) {
  const Model& m = d.model;
  const Layout& L = d.layout;
  if (m.platform.kind == PlatformKind::point) {
    Vec3 e = m.legs[0].base;
    for (int j = d.legs[0].first; j <= d.legs[0].last; ++j) {
      const ElementState& es = d.elements[j];
      const std::string& name = es.element->name;
      Vec3 x = es.x;
      if (!es.fixed)
        for (int c = 0; c < 3; ++c) x[c] = L.s(L.state_offset(name + ".x") + c);
      const ex len = es.varying_d ? ex(L.s(L.state_offset(name + ".d"))) : es.d;
      e = e + len * x;
    }
    for (int c = 0; c < 3; ++c) d.solution.push_back(e[c]);
    return;
  }
  const int p = L.state_offset("platform.p");
  for (int c = 0; c < L.n_pose(); ++c) d.solution.push_back(L.s(p + c));  // p, then R or x: contiguous in s
}

// Every leg's w = B - P, l and l_dot, l_ddot over the pose and the joint points.
struct Closure {
  Vec3 w, r;  // r: the tip's offset from p that turns with the platform
  ex len, len_d, len_dd;
};

std::vector<Closure> closures(Derivation& d) {
  StageProgram& P = d.program;
  std::vector<Vec3> tips, tip_velocities;
  platform_from_pose(d, tips, tip_velocities);
  std::vector<Closure> out;
  for (size_t li = 0; li < d.legs.size(); ++li) {
    const int l = static_cast<int>(li);
    const LegChain c = leg_chain(d, l);
    const int a = leg_actuator(d, l);
    Closure cl;
    if (d.elements[c.rate].element->cardan) {  // not a distance: derive_closure() gives its rho = z . (t_q x t)
      out.push_back(cl);
      continue;
    }
    cl.w = P.intern("w_" + d.model.legs[l].name, tips[l] - joint_point(d, l, 0));
    cl.r = d.legs[l].r;
    const bool strut = c.kind == LegRate::strut;
    cl.len = strut ? ex(d.layout.q(a)) : d.elements[d.legs[l].last].d;
    cl.len_d = strut ? ex(d.layout.qd(a)) : ex(0);
    cl.len_dd = strut ? ex(d.layout.qdd(a)) : ex(0);
    out.push_back(cl);
  }
  return out;
}

// Coefficients of the linear form f in `rates`.
std::vector<ex> coefficients(const ex& f, const std::vector<ex>& rates) {
  const ex e = f.expand();
  std::vector<ex> c;
  for (const auto& r : rates) c.push_back(e.coeff(r, 1));
  return c;
}

bool cardan_leg(const Derivation& d, size_t l) { return d.elements[d.legs[l].last].element->cardan; }

void derive_closure(Derivation& d) {
  StageProgram& P = d.program;
  const std::vector<Closure> cls = closures(d);
  const std::vector<ex> xdot = dof_symbols(d, InputArray::xdot);
  Vec3 v, omega;
  platform_rates(d, xdot, v, omega);
  std::vector<ex> rho;
  for (size_t l = 0; l < cls.size(); ++l) {
    const Closure& c = cls[l];
    const std::string& name = d.model.legs[l].name;
    if (cardan_leg(d, l)) {
      // The tool at the motor's angle: rho = z . (t_q x t) = sin(psi - q), d rho / d psi = 1 there.
      const Vec3 t_q = joint_point(d, static_cast<int>(l), 0);
      rho.push_back(P.intern("rho_" + name, dot(d.platform.z, cross(t_q, d.platform.x))));
      for (size_t j = 0; j < d.rows.size(); ++j)
        d.solution.push_back(P.intern(fmt::format("K_{}_{}", name, twist_name(d.model, d.rows[j])),
                                      d.rows[j] == axis_row ? 1 : 0));
      continue;
    }
    const ex inv_len2 = P.intern("inv_l2_" + name, 1 / (c.len * c.len));
    rho.push_back(P.intern("rho_" + name, (dot(c.w, c.w) * inv_len2 - 1) / 2));
    const std::vector<ex> row = coefficients(dot(c.w, v + cross(omega, c.r)), xdot);
    for (size_t j = 0; j < row.size(); ++j)
      d.solution.push_back(P.intern(fmt::format("K_{}_{}", name, twist_name(d.model, d.rows[j])), row[j] * inv_len2));
  }
  d.solution.insert(d.solution.end(), rho.begin(), rho.end());
}

void derive_update(Derivation& d) {
  const Model& m = d.model;
  StageProgram& P = d.program;
  const Layout& L = d.layout;
  const std::vector<ex> delta = dof_symbols(d, InputArray::delta);
  Vec3 dv, domega;
  platform_rates(d, delta, dv, domega);
  for (int c = 0; c < 3; ++c) d.solution.push_back(L.pose(c) + dv[c]);
  if (m.platform.kind == PlatformKind::spatial) {
    // R <- C R, C = I + 2 / (1 + h.h) ([h]x + [h]x^2), h = delta_omega / 2: a rotation, so R stays orthonormal
    const Vec3 h = P.intern("h", ex(1) / 2 * domega);
    const ex scale = P.intern("cayley_scale", 2 / (1 + dot(h, h)));
    Mat3 R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R[i][j] = L.pose(3 + 3 * i + j);
    for (int j = 0; j < 3; ++j) {
      const Vec3 col{R[0][j], R[1][j], R[2][j]};
      const Vec3 hc = cross(h, col);
      const Vec3 turned = P.intern(fmt::format("R_col{}", j), col + scale * (hc + cross(h, hc)));
      for (int i = 0; i < 3; ++i) R[i][j] = turned[i];
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) d.solution.push_back(R[i][j]);
  }
  if (m.turns_about_axis()) {
    // x <- ((1 - h^2) x + 2 h t) / (1 + h^2), h = delta_theta / 2, t = z x x: x turned about z
    // (a tool's t likewise, by delta_psi)
    Vec3 x;
    for (int c = 0; c < 3; ++c) x[c] = L.pose(3 + c);
    const ex h = P.intern("h", delta.back() / 2);
    const ex inv = P.intern("inv_1_h2", 1 / (1 + h * h));
    const Vec3 t = P.intern(m.has_tool() ? "z_x_t_tool" : "t_nacelle", cross(m.turning_axis(), x));
    const Vec3 turned = ((1 - h * h) * inv) * x + (2 * h * inv) * t;
    for (int c = 0; c < 3; ++c) d.solution.push_back(turned[c]);
  }
}

// fj_velocity: b_v = -(w . P_dot + l l_dot) / l^2. fj_acceleration: b_a =
// (w . (omega x (omega x r) - P_ddot) + |w_dot|^2 - l_dot^2 - l l_ddot) / l^2,
// w_dot = v + omega x r - P_dot.
void derive_rate_equations(Derivation& d, bool acceleration) {
  StageProgram& P = d.program;
  const std::vector<Closure> cls = closures(d);
  Vec3 v, omega;
  if (acceleration) platform_rates(d, dof_symbols(d, InputArray::xdot), v, omega);
  for (size_t li = 0; li < cls.size(); ++li) {
    const int l = static_cast<int>(li);
    const Closure& c = cls[li];
    const std::string& name = d.model.legs[l].name;
    if (cardan_leg(d, li)) {  // psi_dot = q_dot, psi_ddot = q_ddot
      const int a = leg_actuator(d, l);
      d.solution.push_back(acceleration ? -ex(d.layout.qdd(a)) : -ex(d.layout.qd(a)));
      continue;
    }
    const ex inv_len2 = P.intern("inv_l2_" + name, 1 / (c.len * c.len));
    const Vec3 pd = joint_point(d, l, 1), pdd = joint_point(d, l, 2);
    if (!acceleration) {
      d.solution.push_back(P.intern("b_v_" + name, -(dot(c.w, pd) + c.len * c.len_d) * inv_len2));
      continue;
    }
    const Vec3 spin = cross(omega, c.r);
    const Vec3 wd = P.intern("w_dot_" + name, v + spin - pd);
    const ex b = dot(c.w, cross(omega, spin) - pdd) + dot(wd, wd) - c.len_d * c.len_d - c.len * c.len_dd;
    d.solution.push_back(P.intern("b_a_" + name, b * inv_len2));
  }
}

}  // namespace

Vec3 joint_point(const Derivation& d, int l, int order) {
  Vec3 v;
  for (int c = 0; c < 3; ++c)
    v[c] = d.model.planar() && c == d.model.plane_axis ? ex(0) : ex(d.layout.joint_point(l, order, c));
  return v;
}

void derive_from_joints_step(Derivation& d) {
  const Model& m = d.model;
  d.program.set_stage(Stage::kinematics);
  if (m.planar()) d.n[m.plane_axis] = 1;
  add_element_records(d);
  for (size_t l = 0; l < d.legs.size(); ++l) leg_actuator(d, static_cast<int>(l));  // every leg driven at its rate
  if (d.layout.actuators().size() != d.legs.size())
    throw FrontEndUnavailable("the robot has more actuators than legs");
  switch (d.direction) {
    case Direction::fj_joint_points: derive_joint_points(d); break;
    case Direction::fj_guess: derive_guess(d); break;
    case Direction::fj_closure: derive_closure(d); break;
    case Direction::fj_update: derive_update(d); break;
    case Direction::fj_velocity: derive_rate_equations(d, false); break;
    case Direction::fj_acceleration: derive_rate_equations(d, true); break;
    default: throw std::logic_error("derive_from_joints_step: not a from_joints step");
  }
}

}  // namespace kedyn
