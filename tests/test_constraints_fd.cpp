// The derived motion constraints against finite differences of the leg
// closure, along a smooth five-bar trajectory: the projection rule
// u = x_n . v_tip / kappa and x_dot_n = (v_tip - g u) / d_n of every leg, and
// omega of the actuated bar equal to the actuated joint rate.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "derive/evaluate.hpp"
#include "five_bar_fk.hpp"
#include "model/read_robot.hpp"
#include "pipeline.hpp"
#include "slp/interpret.hpp"
#include "test_support.hpp"

using namespace kedyn;

TEST_CASE("five-bar motion constraints match finite differences of the closure") {
  const Model m = read_robot_text(robot_text("five_bar"), "five_bar.yaml");
  const Generated g = generate(m, {}, "five_bar.yaml");
  const Derivation& d = *g.derivation;
  std::vector<double> params;
  for (const auto& p : m.parameters) params.push_back(p.value);
  double worst = 0;
  for (double t = 0; t < 3.0; t += 0.1) {
    const auto pos = five_bar_fk::flat(t);
    const auto vel = five_bar_fk::derivative(t, 1);
    const auto acc = five_bar_fk::derivative(t, 2);
    NumericInputs in;
    in.s.assign(pos.begin(), pos.begin() + 12);
    in.sd.assign(vel.begin(), vel.begin() + 12);
    in.sdd.assign(acc.begin(), acc.begin() + 12);
    in.params = params;
    const GiNaC::exmap values = evaluate_definitions(d, in);
    const double Ed[3] = {vel[12], vel[13], vel[14]};
    const double qd[2] = {five_bar_fk::q1_dot(t), five_bar_fk::q2_dot(t)};
    for (int leg = 0; leg < 2; ++leg) {
      const LegState& ls = d.legs[leg];
      const int n = 6 * leg + 3;  // offset of a_i.x
      double xn_v = 0;
      for (int k = 0; k < 3; ++k) xn_v += pos[n + k] * Ed[k];
      const double kappa = evaluate(ls.kappa, values);
      const double u = xn_v / kappa;
      CHECK(u == Approx(qd[leg]).epsilon(1e-9));
      for (int k = 0; k < 3; ++k) {
        const double xdot_n = (Ed[k] - evaluate(ls.g[k], values) * u) / five_bar_fk::la;
        CHECK(xdot_n == Approx(vel[n + k]).margin(1e-9));
        worst = std::max(worst, std::abs(xdot_n - vel[n + k]));
      }
      // omega of the actuated bar is the joint rate about z
      const Interpretation r = interpret(g.slp("idm"), d.layout, in);
      CHECK(named_value(g.slp("idm"), r, leg == 0 ? "omega_p1_z" : "omega_p2_z") == Approx(qd[leg]).epsilon(1e-9));
    }
  }
  WARN("largest x_dot_n deviation from finite differences: " << worst);
}
