// Stage 4, dynamic coordinates and constraints (paper eq. 52-57,
// docs/method.md). Partial velocities of the redundant basis {x_dot_l, d_dot_l}
// project the resultants: F_x_l = d_l (forces beyond l) + sum lever f +
// tau x x_l, F_d_l = x_l . (forces beyond l + output part). Substituting the
// leg's motion constraint gives the generalised force on the tip velocity,
//   w = x_n (F_u - g . F_x_n / d_n) / kappa + F_x_n / d_n,
// and the robot's constraint sum_legs C_i^T w_i + W_platform = 0 is the
// linear implicit model A Gamma + b = 0 (eq. 58).
#include <algorithm>
#include <array>
#include <functional>
#include <optional>
#include <stdexcept>

#include "derive/derivation.hpp"
#include "derive/recollect.hpp"
#include "derive/vec3.hpp"

namespace kedyn {
namespace {

// The leg's generalised inertia in its unknowns q by virtual power (see
// tip_inertia): W_kl for k <= l, or empty for a rotor on a joint that is
// neither revolute nor planar.
std::optional<std::vector<std::vector<ex>>> leg_inertia(Derivation& d, const LegState& leg,
                                                        const std::vector<GiNaC::symbol>& q,
                                                        const std::vector<std::string>& q_names) {
  StageProgram& P = d.program;
  const size_t n = q.size();
  auto coefficients = [&](const Vec3& v) {
    std::vector<Vec3> c(n);
    for (size_t k = 0; k < n; ++k)
      for (int i = 0; i < 3; ++i) c[k][i] = v[i].diff(q[k]);
    return c;
  };
  std::vector<std::vector<ex>> W(n, std::vector<ex>(n, 0));  // upper triangle
  for (int j = leg.first; j <= leg.last; ++j) {
    const ElementState& es = d.elements[j];
    const Element& e = *es.element;
    const std::vector<Vec3> wd = coefficients(es.omegad);
    const Mat3 F_rows{es.x, es.y, es.z};
    for (const auto& ps : es.parts) {
      const Part& part = *ps.part;
      const std::vector<Vec3> acc = coefficients(ps.acc);
      for (size_t k = 0; k < n; ++k)
        for (size_t l = k; l < n; ++l) {
          W[k][l] -= part.mass * dot(acc[k], acc[l]);
          if (e.cardan) continue;  // the shaft's inertia, below
          W[k][l] -= part.full_inertia ? dot(mul(F_rows, wd[k]), mul(part.tensor, mul(F_rows, wd[l])))
                                       : part.perp * dot(wd[k], wd[l]);
        }
    }
    if (e.cardan) {
      // The spinning shaft as dynamic_coordinates.cpp writes it: -I_p (x_ddot
      // - (x . x_ddot) x) on x_dot, F_theta = -I_a theta_ddot on its spin,
      // theta_ddot's coefficients those of the spin (the tool's row among them).
      // Its motor turns with the tool: its rotor is the platform's.
      ex perp = 0, axial = 0;
      for (const auto& ps : es.parts) perp += ps.part->perp, axial += ps.part->axial;
      const std::vector<Vec3> xdd = coefficients(es.xdd);
      for (size_t k = 0; k < n; ++k)
        for (size_t l = k; l < n; ++l)
          W[k][l] -= perp * (dot(xdd[k], xdd[l]) - dot(es.x, xdd[k]) * dot(es.x, xdd[l])) +
                     axial * es.spin_dd.diff(q[k]) * es.spin_dd.diff(q[l]);
      continue;
    }
    if (!e.actuator || e.actuator->rotor_inertia.is_zero()) continue;
    std::vector<ex> rate(n);  // the rotor's rate: d_dot, or the joint's z . omega_rel
    if (e.actuator->mobility == Mobility::d) {
      for (size_t k = 0; k < n; ++k) rate[k] = es.ddd.diff(q[k]);
    } else if (e.joint.kind == JointKind::revolute || d.model.planar()) {
      const std::vector<Vec3> wd_parent =
          es.index > 0 ? coefficients(d.elements[j - 1].omegad) : std::vector<Vec3>(n, zero3());
      // interned: a square of the sum itself would have GiNaC pull the
      // content 2^-52 of a direction's exact rationals out of it
      for (size_t k = 0; k < n; ++k)
        rate[k] = P.intern("qdd_" + e.name + "_by_" + q_names[k], dot(es.z, wd[k] - wd_parent[k]));
    } else {
      return std::nullopt;
    }
    for (size_t k = 0; k < n; ++k)
      for (size_t l = k; l < n; ++l) W[k][l] -= e.actuator->rotor_inertia * rate[k] * rate[l];
  }

  return W;
}

// A leg's W entries, each as products of the kinematics' coefficients or
// recollected over the leg's directions, whichever makes the values they
// feed (T and w_u) cheaper.
std::vector<ex> cheaper_forms(Derivation& d, const LegState& leg, const std::vector<ex>& entries,
                              const std::function<std::vector<ex>(const std::vector<ex>&)>& fed) {
  StageProgram& P = d.program;
  // What CSE leaves of a form: its operations, shared subexpressions and the
  // coefficients it reads (the split kinematics' parts) counted once.
  std::vector<GiNaC::symbol> parameters;
  for (const auto& prm : d.model.parameters) parameters.push_back(prm.symbol);
  ParameterOnly parameter_only(P, parameters);
  auto cost = [&](const std::vector<ex>& values) {
    return dag_ops(values, parameter_only) + coefficient_chain_ops(P, values, parameter_only);
  };

  std::vector<GiNaC::symbol> directions;
  for (int j = leg.first; j <= leg.last; ++j)
    for (int c = 0; c < 3; ++c)
      if (GiNaC::is_a<GiNaC::symbol>(d.elements[j].x[c]))
        directions.push_back(GiNaC::ex_to<GiNaC::symbol>(d.elements[j].x[c]));
  // Each W entry's two forms, as products of the kinematics' coefficients or
  // recollected over the leg's directions. From the cheaper of all-products
  // and all-recollected, flip one entry at a time while the whole gets
  // cheaper (the entries share the coefficients: one alone rarely pays).
  std::vector<std::array<ex, 2>> forms;
  for (const auto& v : entries) {
    const auto r = recollect(P, v, directions);
    forms.push_back({v, r ? *r : v});
  }
  auto pick = [&](const std::vector<int>& which) {
    std::vector<ex> e;
    for (size_t k = 0; k < forms.size(); ++k) e.push_back(forms[k][which[k]]);
    return e;
  };
  std::vector<int> which(forms.size(), 0), all(forms.size(), 1);
  size_t best = cost(fed(pick(which)));
  if (const size_t c = cost(fed(pick(all))); c < best) best = c, which = all;
  for (bool better = true; better;) {
    better = false;
    for (size_t k = 0; k < forms.size(); ++k) {
      std::vector<int> trial = which;
      trial[k] = 1 - trial[k];
      if (const size_t c = cost(fed(pick(trial))); c < best) best = c, which = trial, better = true;
    }
  }
  return pick(which);
}

// fdm: the leg's force on its tip is affine in the leg's own unknowns
// q = (a_tip, u) (accelerations.cpp), and u = j . a_tip + u0. In q every
// body's velocity is linear, so the generalised inertia forces are
// F = F0 + W q, by virtual power
//   W_kl = -sum_parts (m a_k . a_l + omega_dot_k . I omega_dot_l)
//          - sum_rotors I_rot qdd_k qdd_l,
// with a_k, omega_dot_k, qdd_k the coefficients of q_k in the parts'
// accelerations (the velocity Jacobian's columns): W is symmetric by
// construction, and nothing of the forces' chain is split. As w = F_tip +
// j F_u, its u coefficient is w_u = W_tu + j W_uu and
//   w = w0 + w_u u0 + T a_tip,   T = W_tt + j W_ut + w_u j^T,
// T the tip's inertia, symmetric. Each entry of W is taken in the cheaper
// of two forms: products of the kinematics' coefficients, or recollected
// over the leg's directions (derive/recollect.hpp), where a strut's W_tt
// reads c1 delta_ij + c2 (delta_ij |x|^2 - x_i x_j).
// A cardan shaft's leg has the tool's row among its unknowns, and its
// moment on that row comes out beside w. Empty for a rotor this does not
// model: w then stays as the chain gives it.
std::optional<std::pair<Vec3, ex>> tip_inertia(Derivation& d, const LegState& leg, const std::string& leg_name,
                                               const Vec3& w_local, const ex& moment) {
  StageProgram& P = d.program;
  static const char* axis[] = {"x", "y", "z"};
  GiNaC::exmap zero;
  std::vector<int> axes;
  std::vector<GiNaC::symbol> q;
  std::vector<std::string> q_names;
  for (int c = 0; c < 3; ++c)
    for (const auto& g : P.efforts())
      if (leg.tip_unknowns[c].is_equal(g)) axes.push_back(c), q.push_back(g), q_names.push_back(axis[c]), zero[g] = 0;
  q.push_back(leg.u), q_names.push_back("u"), zero[leg.u] = 0;
  // A cardan shaft's spin brings the tool's row in (theta_ddot = rho
  // psi_ddot + ...): that unknown joins q, and the leg's moment on the row,
  // rho F_theta, is formed from W too.
  for (size_t k = 0; k < P.efforts().size(); ++k) {
    const GiNaC::symbol& g = P.efforts()[k];
    if (zero.count(g) || !(moment.has(g) || w_local[0].has(g) || w_local[1].has(g) || w_local[2].has(g))) continue;
    if (moment.is_zero() || q.size() > axes.size() + 1) return std::nullopt;
    q.push_back(g), q_names.push_back(P.effort_names()[k]), zero[g] = 0;
  }
  std::array<bool, 3> on_tip{false, false, false};
  for (int c : axes) on_tip[c] = true;
  Vec3 w0;
  for (int i = 0; i < 3; ++i) {
    w0[i] = w_local[i].subs(zero);
    if (!on_tip[i] && !(w_local[i] - w0[i]).expand().is_zero()) return std::nullopt;
  }
  const ex m0 = moment.subs(zero);
  for (const auto& g : P.efforts())
    if (m0.has(g) || w0[0].has(g) || w0[1].has(g) || w0[2].has(g)) return std::nullopt;

  const size_t n = q.size(), u = axes.size(), row = u + 1;  // row < n: the tool's
  auto W_opt = leg_inertia(d, leg, q, q_names);
  if (!W_opt) return std::nullopt;
  const std::vector<std::vector<ex>>& W = *W_opt;

  // W's entries (listed row by row, upper triangle), and what they feed:
  // w_u, T (upper triangle), then with a tool's row the coupling c_a =
  // W_a,row + j_a W_u,row of w and the row's moment, W_row,u and W_row,row.
  std::vector<ex> j_tip(axes.size());
  for (size_t a = 0; a < axes.size(); ++a) j_tip[a] = leg.u_of_tip.diff(q[a]);
  std::vector<std::vector<size_t>> entry(n, std::vector<size_t>(n));
  std::vector<ex> entries;
  std::vector<std::string> entry_names;
  for (size_t k = 0; k < n; ++k)
    for (size_t l = k; l < n; ++l) {
      entry[k][l] = entry[l][k] = entries.size();
      entries.push_back(W[k][l]);
      entry_names.push_back("W_" + leg_name + "_" + q_names[k] + "_" + q_names[l]);
    }
  std::vector<std::vector<size_t>> slot(axes.size(), std::vector<size_t>(axes.size()));
  std::vector<std::string> names;
  for (size_t a = 0; a < axes.size(); ++a) names.push_back("w_u_" + leg_name + "_" + axis[axes[a]]);
  for (size_t a = 0; a < axes.size(); ++a)
    for (size_t b = a; b < axes.size(); ++b) {
      slot[a][b] = slot[b][a] = names.size();
      names.push_back("T_" + leg_name + "_" + axis[axes[a]] + axis[axes[b]]);
    }
  const size_t coupling = names.size();
  if (row < n) {
    for (size_t a = 0; a < axes.size(); ++a) names.push_back("T_" + leg_name + "_" + axis[axes[a]] + "_" + q_names[row]);
    names.push_back("W_" + leg_name + "_" + q_names[row] + "_u");
    names.push_back("W_" + leg_name + "_" + q_names[row] + "_" + q_names[row]);
  }
  auto products_of = [&](const std::vector<ex>& e) {
    std::vector<ex> p;
    for (size_t a = 0; a < axes.size(); ++a) p.push_back(e[entry[a][u]] + j_tip[a] * e[entry[u][u]]);
    for (size_t a = 0; a < axes.size(); ++a)
      for (size_t b = a; b < axes.size(); ++b)
        p.push_back(e[entry[a][b]] + j_tip[a] * e[entry[b][u]] + p[a] * j_tip[b]);
    if (row < n) {
      for (size_t a = 0; a < axes.size(); ++a) p.push_back(e[entry[a][row]] + j_tip[a] * e[entry[u][row]]);
      p.push_back(e[entry[row][u]]);
      p.push_back(e[entry[row][row]]);
    }
    return p;
  };
  std::vector<ex> chosen = cheaper_forms(d, leg, entries, products_of);
  for (size_t e = 0; e < entries.size(); ++e) chosen[e] = P.intern(entry_names[e], chosen[e]);
  const std::vector<ex> products = products_of(chosen);
  std::vector<ex> values;
  for (size_t k = 0; k < names.size(); ++k) values.push_back(P.intern(names[k], products[k]));

  const ex u0 = leg.u_of_tip.subs(zero);
  Vec3 w = w0;
  ex m = m0;
  for (size_t a = 0; a < axes.size(); ++a) {
    w[axes[a]] += values[a] * u0;
    for (size_t b = 0; b < axes.size(); ++b) w[axes[a]] += values[slot[a][b]] * q[b];
  }
  if (row < n) {
    for (size_t a = 0; a < axes.size(); ++a) {
      w[axes[a]] += values[coupling + a] * q[row];
      m += values[coupling + a] * q[a];
    }
    m += values[coupling + axes.size()] * u0 + values[coupling + axes.size() + 1] * q[row];
  }
  return std::make_pair(w, m);
}

}  // namespace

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
    std::optional<std::pair<Vec3, ex>> vp;  // fdm: w and a cardan leg's moment by virtual power
    if (leg.leg_unknowns.empty()) {
      leg.w = P.intern("w_" + leg_name, mu * last.x + inv_d * F_xn);
    } else {
      // fdm: w = w0 + W a_tip + w_u u in the leg's own unknowns, then
      // those in terms of xdd: W's columns combine into w's xdd parts.
      const Vec3 w_local = P.intern("w_local_" + leg_name, mu * last.x + inv_d * F_xn);
      vp = tip_inertia(d, leg, leg_name, w_local, last.element->cardan ? last.rho * F_theta : ex(0));
      leg.w = P.intern("w_" + leg_name, subs(vp ? vp->first : w_local, leg.leg_unknowns));
    }
    leg_force[l] = leg.w;
    if (m.platform.kind == PlatformKind::spatial) leg_torque[l] = cross(leg.r, leg.w);
    if (m.platform.kind == PlatformKind::nacelle)
      leg_moment[l] = (m.legs[l].part * m.platform.nacelle.length / 2) * dot(d.platform.t, leg.w);
    if (last.element->cardan) leg_moment[l] = (vp ? vp->second : last.rho * F_theta).subs(leg.leg_unknowns);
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
