#include "check/home_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "model/error.hpp"
#include "model/exact.hpp"
#include "numeric/vec.hpp"

namespace kedyn {
namespace {

using namespace numeric_vec;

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
  if (m.platform.kind == PlatformKind::spatial || m.turns_about_axis()) {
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
      if (m.platform.kind == PlatformKind::spatial || m.turns_about_axis()) {
        V axis{u(rng), u(rng), u(rng)};
        if (m.planar()) axis = {0, 0, 0}, axis[m.plane_axis] = 1;
        if (m.turns_about_axis()) axis = AtDefaults(m)(m.turning_axis());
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
      const bool nacelle = m.turns_about_axis();
      where = fmt::format("at a pose near home, {:.3g} m{} from it (the near-home poses are seeded: each {}coordinate "
                          "of p within {:.3g} m of home, {:g}% of the shortest leg ({:.3g} m at home){})",
                          std::sqrt(dot(offset, offset)),
                          spatial || nacelle ? fmt::format(" and {:.3g} degrees", std::fabs(turned) * degrees) : "",
                          m.planar() ? "in-plane " : "", nh.step,
                          100 * near_home_fraction, nh.leg_length,
                          spatial ? fmt::format(", R turned by up to {:.3g} degrees", nh.turn * degrees)
                          : nacelle ? fmt::format(", {} turned about the axis by up to {:.3g} degrees",
                                                  m.has_tool() ? "t" : "x", nh.turn * degrees)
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
