// The derived motion constraints of every bundled robot against finite
// differences of its leg closures along a smooth platform motion near home:
// u = x_n . v_tip / kappa and x_dot_n = (v_tip - g u) / d_n for each leg,
// with kappa and g evaluated from the derivation, and u, x_dot_n, v_tip
// differentiated numerically (8th order) from closed leg configurations.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <cmath>

#include "check/home_check.hpp"
#include "derive/evaluate.hpp"
#include "derive/vec3.hpp"
#include "model/exact.hpp"
#include "model/read_robot.hpp"
#include "pipeline.hpp"
#include "test_support.hpp"

using namespace kedyn;

namespace {

using V = std::array<double, 3>;
using M = std::array<V, 3>;

struct Pose {
  V p;
  M R;
};

// A smooth motion near home: 1-2 cm translation, a few degrees of rotation.
Pose pose_at(const Model& m, double t) {
  Pose q{m.home.p, m.home.R};
  const double s[3] = {0.012 * std::sin(1.3 * t), 0.009 * std::sin(0.7 * t + 0.4), 0.011 * std::cos(1.1 * t)};
  for (int k = 0; k < 3; ++k)
    if (!m.planar() || k != m.plane_axis) q.p[k] += s[k];
  if (m.platform.kind == PlatformKind::spatial || m.platform.kind == PlatformKind::nacelle) {
    V axis{0.3, -0.5, 0.8};
    if (m.planar()) axis = {0, 0, 0}, axis[m.plane_axis] = 1;
    // a nacelle turns about its axis: x = R x_home
    if (m.platform.kind == PlatformKind::nacelle)
      for (int k = 0; k < 3; ++k) axis[k] = kedyn::to_double(m.platform.nacelle.axis[k]);
    const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    for (double& a : axis) a /= n;
    const double angle = 0.06 * std::sin(0.9 * t), c = std::cos(angle), sn = std::sin(angle);
    M Q;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double cross = i == j ? 0 : ((j == (i + 1) % 3) ? -axis[3 - i - j] : axis[3 - i - j]);
        Q[i][j] = (i == j ? c : 0) + (1 - c) * axis[i] * axis[j] + sn * cross;
      }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) q.R[i][j] = Q[i][0] * m.home.R[0][j] + Q[i][1] * m.home.R[1][j] + Q[i][2] * m.home.R[2][j];
  }
  return q;
}

// d/dt of f at t, 8th-order central differences.
template <class F>
std::vector<double> ddt(const F& f, double t, double h = 1e-3) {
  static const double c[] = {4.0 / 5, -1.0 / 5, 4.0 / 105, -1.0 / 280};
  std::vector<double> out(f(t).size(), 0.0);
  for (int k = 1; k <= 4; ++k) {
    const auto plus = f(t + k * h), minus = f(t - k * h);
    for (size_t i = 0; i < out.size(); ++i) out[i] += c[k - 1] * (plus[i] - minus[i]) / h;
  }
  return out;
}

}  // namespace

TEST_CASE("motion constraints of every robot match finite differences of its closures") {
  for (const char* robot : {"five_bar", "rrr3", "delta", "orthoglide", "gough_stewart", "h4", "quattro", "delta4"}) {
    INFO(robot);
    const Model m = read_robot_text(robot_text(robot), std::string(robot) + ".yaml");
    const Generated g = generate(m, {}, "x");
    const Derivation& d = *g.derivation;
    auto state = [&](double t) {
      const Pose q = pose_at(m, t);
      NumericInputs in;
      std::string why;
      int leg = -1;
      if (!static_state_at(d, q.p, q.R, in, why, leg)) FAIL(why);
      return in.s;
    };
    auto tips = [&](double t) {  // tip position of every leg
      const Pose q = pose_at(m, t);
      std::vector<double> out;
      for (const auto& leg : m.legs) {
        V b{kedyn::to_double(leg.attach[0]), kedyn::to_double(leg.attach[1]), kedyn::to_double(leg.attach[2])};
        if (m.platform.kind == PlatformKind::spatial)
          b = {q.R[0][0] * b[0] + q.R[0][1] * b[1] + q.R[0][2] * b[2], q.R[1][0] * b[0] + q.R[1][1] * b[1] + q.R[1][2] * b[2],
               q.R[2][0] * b[0] + q.R[2][1] * b[1] + q.R[2][2] * b[2]};
        if (m.platform.kind == PlatformKind::point) b = {0, 0, 0};
        if (m.platform.kind == PlatformKind::nacelle) {  // from the part's joint J = p + part (L/2) R x_home
          const double half = leg.part * AtDefaults(m)(m.platform.nacelle.length) / 2;
          for (int k = 0; k < 3; ++k)
            b[k] += half * (q.R[k][0] * m.home.x[0] + q.R[k][1] * m.home.x[1] + q.R[k][2] * m.home.x[2]);
        }
        for (int k = 0; k < 3; ++k) out.push_back(q.p[k] + b[k]);
      }
      return out;
    };
    double worst = 0;
    for (double t = 0.1; t < 3.0; t += 0.35) {
      NumericInputs in;
      in.s = state(t);
      in.sd = ddt(state, t);  // rates of the closed configuration
      in.sdd.assign(d.layout.n_rate(), 0.0);
      for (const auto& prm : m.parameters) in.params.push_back(prm.value);
      const GiNaC::exmap values = evaluate_definitions(d, in);
      const std::vector<double> v_tips = ddt(tips, t);
      for (size_t l = 0; l < d.legs.size(); ++l) {
        const LegState& leg = d.legs[l];
        const ElementState& last = d.elements[leg.last];
        const ElementState& k = d.elements[leg.rate_element];
        const V v{v_tips[3 * l], v_tips[3 * l + 1], v_tips[3 * l + 2]};
        V xn, xdn, g_dir;
        for (int c = 0; c < 3; ++c) {
          xn[c] = evaluate(last.x[c], values);
          xdn[c] = evaluate(last.xd[c], values);
          g_dir[c] = evaluate(leg.g[c], values);
        }
        // u from the differentiated state itself
        double u = 0;
        if (leg.rate == LegRate::revolute) {
          for (int c = 0; c < 3; ++c) u += evaluate(k.z[c], values) * evaluate(cross(k.x, k.xd)[c], values);
        } else {
          u = evaluate(k.dd, values);
        }
        const double kappa = evaluate(leg.kappa, values);
        const double xn_v = xn[0] * v[0] + xn[1] * v[1] + xn[2] * v[2];
        CHECK(xn_v / kappa == Approx(u).margin(1e-8));
        const double dn = evaluate(last.d, values);
        for (int c = 0; c < 3; ++c) {
          const double predicted = (v[c] - g_dir[c] * u) / dn;
          CHECK(predicted == Approx(xdn[c]).margin(1e-8));
          worst = std::max(worst, std::abs(predicted - xdn[c]));
        }
      }
    }
    WARN(robot << ": largest x_dot_n deviation from finite differences " << worst);
  }
}
