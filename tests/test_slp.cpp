// The SLP builder's folding and hash-consing, and dead-code elimination:
// exact expected programs, order independence, value preservation.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "opt/dead_code.hpp"
#include "report/op_count.hpp"
#include "slp/slp.hpp"

using namespace kedyn;

TEST_CASE("building a node folds zeros, ones, constants and negations") {
  SlpBuilder b;
  const int x = b.input(0), y = b.input(1);
  const int zero = b.constant(0), one = b.constant(1), minus_one = b.constant(-1);
  CHECK(b.add(x, zero) == x);
  CHECK(b.add(zero, x) == x);
  CHECK(b.mul(x, one) == x);
  CHECK(b.mul(x, zero) == zero);
  CHECK(b.sub(x, x) == zero);
  CHECK(b.div(x, one) == x);
  CHECK(b.mul(minus_one, x) == b.neg(x));
  CHECK(b.neg(b.neg(x)) == x);
  CHECK(b.add(x, b.neg(y)) == b.sub(x, y));
  CHECK(b.mul(b.neg(x), b.neg(y)) == b.mul(x, y));
  CHECK(b.slp.nodes[b.add(b.constant(2), b.constant(3))].value == 5.0);
  CHECK(b.sign(b.constant(-2)) == minus_one);
  CHECK(b.constant(-0.0) == zero);
}

TEST_CASE("hash-consing shares identical nodes, commutative operands in any order") {
  SlpBuilder b;
  const int x = b.input(0), y = b.input(1);
  CHECK(b.add(x, y) == b.add(y, x));
  CHECK(b.mul(x, y) == b.mul(y, x));
  CHECK(b.sub(x, y) != b.sub(y, x));
  const size_t before = b.slp.nodes.size();
  b.mul(b.add(x, y), b.add(y, x));
  CHECK(b.slp.nodes.size() == before + 1);  // the sum exists already: only the product is new
}

TEST_CASE("without CSE, identical operations stay separate") {
  SlpBuilder b(false);
  const int x = b.input(0), y = b.input(1);
  CHECK(b.add(x, y) != b.add(x, y));
  CHECK(b.input(0) == x);  // inputs and constants are always shared
}

TEST_CASE("dead code is removed, guards keep their place, counts follow the rules") {
  SlpBuilder b;
  const int x = b.input(0), y = b.input(1);
  b.set_stage(Stage::kinematics);
  const int unused = b.mul(x, x);
  b.set_stage(Stage::forces);
  const int s = b.sub(x, y);
  const int q = b.mul(s, s);
  b.slp.guards.push_back({1, q, b.constant(1e-18), "test", static_cast<int>(b.slp.nodes.size())});
  b.set_stage(Stage::solve);
  const int out = b.neg(b.div(y, q));
  b.slp.outputs.push_back(out);
  (void)unused;
  const Slp p = eliminate_dead_code(b.slp);
  for (const Node& n : p.nodes) CHECK(!(n.op == Op::mul && p.nodes[n.a].op == Op::input && n.a == n.b));
  REQUIRE(p.guards.size() == 1);
  CHECK(p.nodes[p.guards[0].before_node].op == Op::div);
  const OpReport r = count_ops(p);
  CHECK(r.total.add == 1);  // the subtraction
  CHECK(r.total.mul == 1);  // s*s, once
  CHECK(r.total.div == 1);
  CHECK(r.total.cmp == 1);
  CHECK(r.stages[static_cast<int>(Stage::kinematics)].mul == 0);
  CHECK(r.stages[static_cast<int>(Stage::solve)].div == 1);
}
