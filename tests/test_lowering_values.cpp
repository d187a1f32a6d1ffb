// The emitted program computes what was derived: the SLP (after CSE, zero
// folding, dead-code elimination, with and without --bake) against GiNaC's
// evaluation of the unoptimised definitions, on random inputs.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <random>

#include "derive/evaluate.hpp"
#include "model/read_robot.hpp"
#include "pipeline.hpp"
#include "test_support.hpp"

using namespace kedyn;

TEST_CASE("SLP values equal the unoptimised derivation") {
  const Model m = read_robot_text(robot_text("five_bar"), "five_bar.yaml");
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  for (bool cse : {true, false}) {
    for (bool bake : {false, true}) {
      GenerateOptions o;
      o.cse = cse;
      o.bake = bake;
      const Generated g = generate(m, o, "five_bar.yaml");
      const Derivation& d = *g.derivation;
      for (int trial = 0; trial < 20; ++trial) {
        NumericInputs in;
        for (int i = 0; i < d.layout.n_state(); ++i) in.s.push_back(u(rng));
        for (int i = 0; i < d.layout.n_rate(); ++i) in.sd.push_back(u(rng)), in.sdd.push_back(u(rng));
        for (const auto& p : m.parameters) in.params.push_back(bake ? p.value : p.value * (1 + 0.3 * u(rng)));
        const Interpretation r = interpret(g.slp("idm"), d.layout, in);
        const GiNaC::exmap values = evaluate_definitions(d, in);
        REQUIRE(r.status == 0);
        for (size_t k = 0; k < d.solution.size(); ++k) {
          const double expected = evaluate(d.solution[k], values);
          CHECK(r.gamma[k] == Approx(expected).epsilon(1e-11));
        }
      }
    }
  }
}

TEST_CASE("without CSE (--no-cse) the program costs more operations") {
  const Model m = read_robot_text(robot_text("five_bar"), "five_bar.yaml");
  GenerateOptions plain;
  plain.cse = false;
  const int with = generate(m, {}, "x").function("idm").ops.total.arithmetic();
  const int without = generate(m, plain, "x").function("idm").ops.total.arithmetic();
  CHECK(with < without);
}
