#include "check/home_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "model/error.hpp"
#include "model/exact.hpp"

namespace kedyn {
namespace {

using V = std::array<double, 3>;
V sub(V a, V b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V add(V a, V b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V scale(double s, V a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(V a, V b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V cross(V a, V b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
constexpr double degrees = 180 / 3.14159265358979323846;

// The leg whose singularity guard failed first (the one that set status 1),
// or -1; `what` gets the guard's test, e.g. "|x_a1 . y_p1| < 1e-9".
int singular_leg(const Model& m, const Slp& idm, const Interpretation& r, std::string& what) {
  for (const GuardStmt& g : idm.guards) {
    if (g.status != 1 || r.values[g.lhs] >= r.values[g.rhs]) continue;
    for (size_t l = 0; l < m.legs.size(); ++l) {
      const std::string prefix = "leg " + m.legs[l].name + ": ";
      if (g.description.rfind(prefix, 0) == 0) {
        what = g.description.substr(prefix.size());
        return static_cast<int>(l);
      }
    }
    return -1;
  }
  return -1;
}

}  // namespace

AtDefaults::AtDefaults(const Model& m) {
  for (const auto& prm : m.parameters) defaults[prm.symbol] = exact_from_double(prm.value);
}

double AtDefaults::operator()(const ex& e) const { return to_double(e.subs(defaults)); }

std::array<V, 3> rotated(const V& axis, double angle, const std::array<V, 3>& R) {
  const double c = std::cos(angle), s = std::sin(angle);
  const V& k = axis;
  const std::array<V, 3> K{{{0, -k[2], k[1]}, {k[2], 0, -k[0]}, {-k[1], k[0], 0}}};
  std::array<V, 3> Q, QR;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Q[i][j] = (i == j ? c : 0) + (1 - c) * k[i] * k[j] + s * K[i][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) QR[i][j] = Q[i][0] * R[0][j] + Q[i][1] * R[1][j] + Q[i][2] * R[2][j];
  return QR;
}

bool static_state_at(const Derivation& d, const V& p, const std::array<V, 3>& R, NumericInputs& in,
                     std::string& why, int& failed_leg) {
  const Model& m = d.model;
  const AtDefaults num(m);
  in.s.assign(d.layout.n_state(), 0.0);
  in.sd.assign(d.layout.n_rate(), 0.0);
  in.sdd.assign(d.layout.n_rate(), 0.0);
  in.params.clear();
  for (const auto& prm : m.parameters) in.params.push_back(prm.value);
  auto put_x = [&](const ElementState& es, const V& x) {
    if (es.fixed) return;
    const int o = d.layout.state_offset(es.element->name + ".x");
    for (int k = 0; k < 3; ++k) in.s[o + k] = x[k];
  };
  auto put_d = [&](const ElementState& es, double v) {
    if (es.varying_d) in.s[d.layout.state_offset(es.element->name + ".d")] = v;
  };
  if (m.platform.kind != PlatformKind::point) {
    const int o = d.layout.state_offset("platform.p");
    for (int k = 0; k < 3; ++k) in.s[o + k] = p[k];
  }
  if (m.platform.kind == PlatformKind::spatial) {
    const int o = d.layout.state_offset("platform.R");
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) in.s[o + 3 * i + j] = R[i][j];
  }
  // A nacelle's pose (p, x) is (p, R x_home), R a turn about its axis.
  const V x_nacelle{dot(R[0], m.home.x), dot(R[1], m.home.x), dot(R[2], m.home.x)};
  if (m.platform.kind == PlatformKind::nacelle) {
    const int o = d.layout.state_offset("platform.x");
    for (int k = 0; k < 3; ++k) in.s[o + k] = x_nacelle[k];
  }
  for (size_t l = 0; l < d.legs.size(); ++l) {
    failed_leg = static_cast<int>(l);
    const LegState& leg = d.legs[l];
    const Leg& ml = m.legs[l];
    V b = num(ml.attach);
    if (m.platform.kind == PlatformKind::spatial)
      b = {dot(R[0], b), dot(R[1], b), dot(R[2], b)};
    if (m.platform.kind == PlatformKind::nacelle)
      b = add(b, scale(ml.part * num(m.platform.nacelle.length) / 2, x_nacelle));
    const V tip = m.platform.kind == PlatformKind::point ? p : add(p, b);
    // Point before the moving part of the leg, and the constant offsets after u.
    V A = num(ml.base), offset{0, 0, 0};
    const ElementState& last = d.elements[leg.last];
    const ElementState& k = d.elements[leg.rate_element];
    for (int j = leg.first; j < leg.last; ++j) {
      const ElementState& es = d.elements[j];
      if (j == leg.rate_element) continue;
      const V step = scale(num(es.d), num(es.x));
      (j < leg.rate_element ? A : offset) = add(j < leg.rate_element ? A : offset, step);
    }
    const double dn = last.varying_d ? 0 : num(last.d);
    const double branch = m.home.branches.empty() ? 1.0 : m.home.branches[l];
    V w = sub(sub(tip, A), offset);
    switch (leg.rate) {
      case LegRate::strut: {
        const double len = std::sqrt(dot(w, w));
        if (len <= 0) { why = "its tip coincides with its base"; return false; }
        put_x(last, scale(1 / len, w));
        put_d(last, len);
        break;
      }
      case LegRate::slider: {
        const V xk = num(k.x);
        const double bq = dot(w, xk), disc = bq * bq - dot(w, w) + dn * dn;
        if (disc < 0) { why = "its last element is too short to reach the tip"; return false; }
        // branch +1: the shorter positive stroke, -1: the longer
        double dk = branch > 0 ? bq - std::sqrt(disc) : bq + std::sqrt(disc);
        if (dk <= 0 && branch > 0) dk = bq + std::sqrt(disc);
        if (dk <= 0) { why = "its slider would need a negative length"; return false; }
        put_d(k, dk);
        put_x(last, scale(1 / dn, sub(w, scale(dk, xk))));
        break;
      }
      case LegRate::revolute: {
        const V z = num(k.z);
        w = sub(tip, add(A, offset));
        const double dk = num(k.d);
        const V w_perp = sub(w, scale(dot(w, z), z));
        const double wp = std::sqrt(dot(w_perp, w_perp));
        const double c = (dot(w, w) + dk * dk - dn * dn) / (2 * dk);
        if (wp <= 0 || std::fabs(c) > wp) { why = "it cannot reach its tip (the tip is out of its workspace)"; return false; }
        const V u = scale(1 / wp, w_perp), v = cross(z, u);
        const double cq = c / wp, sq = std::sqrt(std::max(0.0, 1 - cq * cq));
        const V xk = add(scale(cq, u), scale(branch * sq, v));  // branch: left (+1) or right of w
        put_x(k, xk);
        put_x(last, scale(1 / dn, sub(w, scale(dk, xk))));
        break;
      }
    }
  }
  return true;
}

NearHome near_home(const Derivation& d, const NumericInputs& home) {
  const Model& m = d.model;
  const AtDefaults num(m);
  NearHome nh;
  nh.leg_length = std::numeric_limits<double>::infinity();
  for (const LegState& leg : d.legs) {
    double length = 0;
    for (int j = leg.first; j <= leg.last; ++j) {
      const ElementState& es = d.elements[j];
      length += std::fabs(es.varying_d ? home.s[d.layout.state_offset(es.element->name + ".d")] : num(es.d));
    }
    nh.leg_length = std::min(nh.leg_length, length);
  }
  nh.step = near_home_fraction * nh.leg_length;
  if (m.platform.kind == PlatformKind::spatial || m.platform.kind == PlatformKind::nacelle) {
    double radius = 0;
    for (const Leg& leg : m.legs) {
      V b = num(leg.attach);
      if (m.platform.kind == PlatformKind::nacelle)
        b = add(b, scale(leg.part * num(m.platform.nacelle.length) / 2, m.home.x));
      radius = std::max(radius, std::sqrt(dot(b, b)));
    }
    nh.turn = radius > 0 ? std::min(near_home_max_turn, nh.step / radius) : near_home_max_turn;
  }
  return nh;
}

HomeCheck check_home(const Derivation& d, const Slp& idm, const Slp* fdm) {
  HomeCheck result;
  const Model& m = d.model;
  if (!m.home.given) return result;
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> u(-1, 1);
  NearHome nh;
  for (int pose = 0; pose < 8; ++pose) {
    V p = m.home.p;
    std::array<V, 3> R = m.home.R;
    double turned = 0;
    if (pose > 0) {
      // a seeded pose near home: each in-plane coordinate of p within
      // nh.step, and a turn of up to nh.turn about n (plane) or a random axis
      for (int k = 0; k < 3; ++k)
        if (!m.planar() || k != m.plane_axis) p[k] += nh.step * u(rng);
      if (m.platform.kind == PlatformKind::spatial || m.platform.kind == PlatformKind::nacelle) {
        V axis{u(rng), u(rng), u(rng)};
        if (m.planar()) axis = {0, 0, 0}, axis[m.plane_axis] = 1;
        if (m.platform.kind == PlatformKind::nacelle) axis = AtDefaults(m)(m.platform.nacelle.axis);
        const double n = std::sqrt(dot(axis, axis));
        turned = nh.turn * u(rng);
        axis = scale(1 / n, axis);
        R = rotated(axis, turned, R);
      }
    }
    NumericInputs in;
    std::string why;
    int failed_leg = 0;
    std::string where = "at the home pose";
    if (pose > 0) {
      const V offset = sub(p, m.home.p);
      const bool spatial = m.platform.kind == PlatformKind::spatial;
      const bool nacelle = m.platform.kind == PlatformKind::nacelle;
      where = fmt::format("at a pose near home, {:.3g} m{} from it (the near-home poses are seeded: each {}coordinate "
                          "of p within {:.3g} m of home, {:g}% of the shortest leg ({:.3g} m at home){})",
                          std::sqrt(dot(offset, offset)),
                          spatial || nacelle ? fmt::format(" and {:.3g} degrees", std::fabs(turned) * degrees) : "",
                          m.planar() ? "in-plane " : "", nh.step,
                          100 * near_home_fraction, nh.leg_length,
                          spatial ? fmt::format(", R turned by up to {:.3g} degrees", nh.turn * degrees)
                          : nacelle ? fmt::format(", x turned about the axis by up to {:.3g} degrees", nh.turn * degrees)
                                    : "");
    }
    if (!static_state_at(d, p, R, in, why, failed_leg)) {
      throw RobotFileError(m.file, m.legs[failed_leg].pos,
                           "leg " + m.legs[failed_leg].name + " does not close " + where + ": " + why +
                               (pose > 0 ? "; move home: further inside the workspace" : ""));
    }
    if (pose == 0) nh = near_home(d, in);
    const Interpretation r = interpret(idm, d.layout, in);
    if (r.status == 1) {
      std::string what;
      const int l = singular_leg(m, idm, r, what);
      if (l >= 0)
        throw RobotFileError(m.file, m.legs[l].pos, "leg " + m.legs[l].name + " is singular " + where + " (" + what + ")");
      throw RobotFileError(m.file, m.home.pos, "a leg is singular " + where + " (|x_n . g| / |g| < 1e-9)");
    }
    if (r.status == 2)
      throw RobotFileError(m.file, m.home.pos,
                           "the actuators cannot determine the motion " + where + ": A is rank-deficient");
    if (fdm != nullptr) {
      in.gamma = r.gamma;
      const Interpretation f = interpret(*fdm, d.layout, in);
      if (f.status == 2)
        throw RobotFileError(m.file, m.home.pos,
                             "the forward dynamic model is singular " + where +
                                 ": some direction of the platform's motion carries no inertia (give the moving "
                                 "parts mass)");
      // Static efforts hold the robot still: the fdm must return xdd = 0
      // (to rounding: 1e-6 m/s^2 is 1e-7 g).
      double x2 = 0;
      for (double v : f.gamma) x2 += v * v;
      if (f.status != 0 || !(std::sqrt(x2) <= 1e-6))
        throw std::logic_error("the forward dynamic model disagrees with the inverse one " + where);
    }
    ++result.poses;
  }
  return result;
}

}  // namespace kedyn
