// opt/reassociate: each rule on a small program with a known cost, the
// values kept (to rounding) on random inputs, every input still reaching
// the results (the finite check's plan), and no shared value duplicated.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "model/read_robot.hpp"
#include "opt/dead_code.hpp"
#include "opt/reassociate.hpp"
#include "slp/finite_check.hpp"
#include "slp/interpret.hpp"
#include "test_support.hpp"

using namespace kedyn;

namespace {

// The five-bar's inputs: state entries x, y, z and parameters p, q stand
// for values and coefficients (the program does not care what they mean).
struct Fixture {
  Model model = read_robot_text(robot_text("five_bar"), "five_bar.yaml");
  Layout layout{model};
  int input(InputArray array, int index) const {
    for (size_t i = 0; i < layout.inputs().size(); ++i)
      if (layout.inputs()[i].array == array && layout.inputs()[i].index == index) return static_cast<int>(i);
    FAIL("no such input");
    return -1;
  }
  SlpBuilder b;
  int x = b.input(input(InputArray::s, 0)), y = b.input(input(InputArray::s, 1));
  int z = b.input(input(InputArray::s, 3));
  int p = b.input(input(InputArray::param, 1)), q = b.input(input(InputArray::param, 3));

  bool param_only(const Slp& s, int n) const {
    const Node& v = s.nodes[n];
    if (v.op == Op::input) return layout.inputs()[v.input].array == InputArray::param;
    if (v.op == Op::constant) return true;
    return param_only(s, v.a) && (v.b < 0 || param_only(s, v.b));
  }
  // What a prepared kernel pays: the arithmetic of nodes that are not parameter-only.
  int prepared_cost(const Slp& s) const {
    const Slp live = eliminate_dead_code(s);
    int n = 0;
    for (size_t i = 0; i < live.nodes.size(); ++i) {
      const Op op = live.nodes[i].op;
      if ((op == Op::add || op == Op::sub || op == Op::mul || op == Op::div) && !param_only(live, static_cast<int>(i))) ++n;
    }
    return n;
  }
  NumericInputs random_inputs(std::mt19937& rng) const {
    std::uniform_real_distribution<double> u(-2, 2);
    NumericInputs in;
    for (int i = 0; i < layout.n_state(); ++i) in.s.push_back(u(rng));
    for (int i = 0; i < layout.n_rate(); ++i) in.sd.push_back(u(rng)), in.sdd.push_back(u(rng));
    for (size_t i = 0; i < model.parameters.size(); ++i) in.params.push_back(u(rng));
    return in;
  }
  // Values to rounding, and the same inputs reaching the results.
  void check_equivalent(const Slp& before, const Slp& after) const {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 50; ++trial) {
      const NumericInputs in = random_inputs(rng);
      const Interpretation r0 = interpret(before, layout, in), r1 = interpret(after, layout, in);
      REQUIRE(r0.gamma.size() == r1.gamma.size());
      for (size_t k = 0; k < r0.gamma.size(); ++k) CHECK(r1.gamma[k] == Approx(r0.gamma[k]).epsilon(1e-13).margin(1e-13));
    }
    Slp b0 = before, b1 = after;
    b0.finite_inputs = b1.finite_inputs = true;
    auto reached_inputs = [&](const Slp& s) {
      std::vector<int> unreached;  // the inputs the results' test must add: none reach a result
      const FiniteCheck c = plan_finite_check(s);
      for (int t : c.terms)
        if (s.nodes[t].op == Op::input) unreached.push_back(s.nodes[t].input);
      std::sort(unreached.begin(), unreached.end());
      return unreached;
    };
    CHECK(reached_inputs(b0) == reached_inputs(b1));
  }
  Slp run(bool parameters_free) {
    return eliminate_dead_code(reassociate(eliminate_dead_code(b.slp), layout, parameters_free));
  }
};

}  // namespace

TEST_CASE("reassociation: a term's constants and parameters become one coefficient") {
  Fixture f;
  // ((x p) 0.5) (q / 12) y: three products by coefficients, one once they are gathered
  const int t = f.b.mul(f.b.mul(f.b.mul(f.b.mul(f.x, f.p), f.b.constant(0.5)), f.b.div(f.q, f.b.constant(12))), f.y);
  f.b.slp.outputs.push_back(t);
  const Slp before = eliminate_dead_code(f.b.slp);
  const Slp with = f.run(true), without = f.run(false);
  CHECK(f.prepared_cost(before) == 4);
  CHECK(f.prepared_cost(with) == 2);  // x y, and its product by the prepared p q / 24
  CHECK(f.prepared_cost(without) == 4);  // parameters are values there: only 0.5 and 1/12 could merge, and 1/12 divides q
  f.check_equivalent(before, with);
  f.check_equivalent(before, without);
}

TEST_CASE("reassociation: a coefficient common to a sum's terms leaves the sum, and joins the one outside") {
  Fixture f;
  // z q (x p + y p): p leaves the sum and joins q, one prepared coefficient p q
  const int s = f.b.add(f.b.mul(f.x, f.p), f.b.mul(f.y, f.p));
  f.b.slp.outputs.push_back(f.b.mul(f.b.mul(s, f.q), f.z));
  const Slp before = eliminate_dead_code(f.b.slp);
  const Slp with = f.run(true);
  CHECK(f.prepared_cost(before) == 5);
  CHECK(f.prepared_cost(with) == 3);  // x + y, times z, times the prepared p q
  f.check_equivalent(before, with);
}

TEST_CASE("reassociation: a coefficient goes into a sum whose terms all carry one") {
  Fixture f;
  // 0.5 (2 x + 3 y): the 0.5 folds into both terms' constants
  const int s = f.b.add(f.b.mul(f.b.constant(2), f.x), f.b.mul(f.b.constant(3), f.y));
  f.b.slp.outputs.push_back(f.b.mul(f.b.constant(0.5), s));
  const Slp before = eliminate_dead_code(f.b.slp);
  const Slp after = f.run(false);
  CHECK(f.prepared_cost(before) == 4);
  CHECK(f.prepared_cost(after) == 2);  // x + 1.5 y
  f.check_equivalent(before, after);
}

TEST_CASE("reassociation: like terms combine, unless their coefficients cancel") {
  Fixture f;
  // x p + x q = x (p + q), the sum prepared; x p - x p is left alone (x must reach the result)
  f.b.slp.outputs.push_back(f.b.add(f.b.mul(f.x, f.p), f.b.mul(f.x, f.q)));
  const int xp = f.b.mul(f.y, f.p);
  const int cancel = f.b.sub(f.b.add(xp, f.z), f.b.mul(f.p, f.y));  // y p + z - p y
  f.b.slp.outputs.push_back(cancel);
  const Slp before = eliminate_dead_code(f.b.slp);
  const Slp after = f.run(true);
  CHECK(f.prepared_cost(after) <= f.prepared_cost(before) - 2);
  f.check_equivalent(before, after);
}

TEST_CASE("reassociation: a shared value is computed once, and its coefficient moves to the terms that pay one") {
  Fixture f;
  // t = p (x + y) used twice, each time times a parameter: (p q) (x + y) and (p p) (x + y)
  const int t = f.b.mul(f.p, f.b.add(f.x, f.y));
  f.b.slp.outputs.push_back(f.b.mul(t, f.q));
  f.b.slp.outputs.push_back(f.b.mul(f.p, t));
  const Slp before = eliminate_dead_code(f.b.slp);
  const Slp after = f.run(true);
  CHECK(f.prepared_cost(before) == 4);
  CHECK(f.prepared_cost(after) == 3);  // x + y once, two products by prepared coefficients
  int sums = 0;
  for (const Node& n : after.nodes) sums += n.op == Op::add && !f.param_only(after, static_cast<int>(&n - &after.nodes[0]));
  CHECK(sums == 1);  // x + y is not duplicated
  f.check_equivalent(before, after);
}

TEST_CASE("reassociation: a coefficient multiplies first the factor other terms share, so the product is built once") {
  Fixture f;
  // 2 x z + y, 2 y z + x, 2 z z - x: (2 z) once, then three products, not six
  const int two = f.b.constant(2);
  f.b.slp.outputs.push_back(f.b.add(f.b.mul(two, f.b.mul(f.x, f.z)), f.y));
  f.b.slp.outputs.push_back(f.b.add(f.b.mul(f.b.mul(f.y, f.z), two), f.x));
  f.b.slp.outputs.push_back(f.b.sub(f.b.mul(two, f.b.mul(f.z, f.z)), f.x));
  const Slp before = eliminate_dead_code(f.b.slp);
  const Slp after = f.run(false);
  CHECK(f.prepared_cost(before) == 9);
  CHECK(f.prepared_cost(after) == 7);  // 2 z, three products, three sums
  f.check_equivalent(before, after);
}

TEST_CASE("reassociation: with products shared elsewhere, the shared-coefficient build never costs more") {
  Fixture f;
  // 2 x y + z next to x y z (x y built once) and 2 x z + y: (2 x) would pay
  // off for the last term only; the pass keeps the cheaper of its two builds
  f.b.slp.outputs.push_back(f.b.add(f.b.mul(f.b.mul(f.b.constant(2), f.x), f.y), f.z));
  f.b.slp.outputs.push_back(f.b.mul(f.b.mul(f.x, f.y), f.z));
  f.b.slp.outputs.push_back(f.b.add(f.b.mul(f.b.constant(2), f.b.mul(f.x, f.z)), f.y));
  const Slp before = eliminate_dead_code(f.b.slp);
  const Slp after = f.run(false);
  CHECK(f.prepared_cost(after) <= f.prepared_cost(before));
  f.check_equivalent(before, after);
}
