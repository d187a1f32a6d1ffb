// derive/recollect: a value a chain of interned definitions computes is
// rewritten over main variables. Checked on small programs: the rewrite has
// the value of the chain (exactly, after substituting every definition),
// the algebra the chain hides appears (a common factor |x|^2, a cancelled
// d / d), floating-point constants survive as they are, and a value too
// large to search is refused.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "derive/recollect.hpp"

using namespace kedyn;
using namespace GiNaC;

namespace {

// The value with every definition of P substituted back (inverses as powers).
ex inlined(const StageProgram& P, ex e) {
  for (int pass = 0; pass < 20; ++pass) {
    exmap m;
    for (const auto& def : P.definitions()) m[def.symbol] = def.value;
    const ex next = e.subs(m);
    if (next.is_equal(e)) break;
    e = next;
  }
  return e;
}

bool same_value(const StageProgram& P, const ex& a, const ex& b) {
  return (inlined(P, a) - inlined(P, b)).normal().is_zero();
}

bool has_huge_integer(const ex& e) {
  for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (is_a<numeric>(*it) && abs(ex_to<numeric>(*it)) > 1000000) return true;
  return false;
}

struct Strut {
  symbol x{"x"}, y{"y"}, z{"z"}, d{"d"}, m{"m"}, c{"c"}, I{"I"};
  StageProgram P;
  ex inv_d = P.intern("inv_d", 1 / d);
  // The coefficients a chain of products would hold: x_ddot's by the tip
  // (x / d, y / d), then a mass and an inertia term of T_xy.
  ex ax = P.intern("ax", x * inv_d), ay = P.intern("ay", y * inv_d);
  ex lever = P.intern("lever", (d - c) * inv_d);
  ex s2 = P.intern("s2", x * x + y * y + z * z);
  ex Txy = P.intern("T_xy", m * lever * lever * ax * ay * s2 - I * ax * ay);
};

}  // namespace

TEST_CASE("recollect keeps the value and shows the common factors", "[recollect]") {
  Strut s;
  const auto r = recollect(s.P, s.Txy, {s.x, s.y, s.z});
  REQUIRE(r);
  CHECK(same_value(s.P, *r, s.Txy));
  // The monomials x^3 y, x y^3, x y z^2 share one coefficient: grouped and
  // factored, they read x y |x|^2, not three products of four factors.
  CHECK(r->has(s.x * s.x + s.y * s.y + s.z * s.z));
  CHECK(!r->has(pow(s.x, 3)));
}

TEST_CASE("recollect cancels d against 1/d and writes inverses as the defined symbol", "[recollect]") {
  symbol x("x"), d("d"), m("m");
  StageProgram P;
  const ex inv_d = P.intern("inv_d", 1 / d);
  const ex a = P.intern("a", d * x * inv_d);  // x, as d / d = 1
  const ex b = P.intern("b", m * a * inv_d * inv_d);
  const auto r = recollect(P, b, {x});
  REQUIRE(r);
  CHECK(same_value(P, *r, b));
  CHECK(r->has(inv_d));
  CHECK(!r->has(d));
  CHECK((*r - m * x * pow(inv_d, 2)).expand().is_zero());
}

TEST_CASE("recollect leaves floating-point constants as they are", "[recollect]") {
  symbol x("x"), y("y"), m("m");
  StageProgram P;
  const ex c = P.intern("c", numeric(0.8660254037844386) * x + numeric(0.5) * y);
  const ex e = P.intern("e", m * c * c);
  const auto r = recollect(P, e, {x, y});
  REQUIRE(r);
  CHECK(!has_huge_integer(*r));
  const exmap at{{x, 0.3}, {y, -1.1}, {m, 2.0}};
  const double chain = ex_to<numeric>(evalf(inlined(P, e).subs(at))).to_double();
  const double rewritten = ex_to<numeric>(evalf(r->subs(at))).to_double();
  CHECK(rewritten == Approx(chain).epsilon(1e-14));
}

TEST_CASE("recollect refuses a value with more terms than allowed", "[recollect]") {
  symbol x("x"), y("y"), z("z");
  StageProgram P;
  const ex s = P.intern("s", x + y + z + 1);
  const ex e = P.intern("e", pow(s, 6));
  CHECK(!recollect(P, e, {x, y, z}, 20));
  CHECK(recollect(P, e, {x, y, z}, 1000));
}

TEST_CASE("recollect groups coefficients that differ by a rational factor", "[recollect]") {
  // m x^4 + 2 m x^2 y^2 + m y^4: one group, m (x^2 + y^2)^2 once factored.
  symbol x("x"), y("y"), m("m");
  StageProgram P;
  const ex a = P.intern("a", x * x), b = P.intern("b", y * y);
  const ex e = P.intern("e", m * a * a + 2 * m * a * b + m * b * b);
  const auto r = recollect(P, e, {x, y});
  REQUIRE(r);
  CHECK(same_value(P, *r, e));
  CHECK((*r - m * pow(x * x + y * y, 2)).is_zero());
}

TEST_CASE("recollect keeps a file's decimals out of normal(): no 2^52 integers", "[recollect]") {
  // 0.866025403784439 as the exact rational of its double, as the reader keeps it.
  symbol x("x"), y("y"), m("m"), d("d");
  StageProgram P;
  const ex c = numeric(3900231685776983) / numeric(4503599627370496);
  const ex inv_d = P.intern("inv_d", 1 / d);
  const ex v = P.intern("v", (c * x - numeric(1, 2) * y) * inv_d);
  const ex e = P.intern("e", m * v * v);
  const auto r = recollect(P, e, {x, y});
  REQUIRE(r);
  CHECK(same_value(P, *r, e));
  CHECK(!has_huge_integer(r->evalf()));
}

TEST_CASE("recollect refuses before expanding what would explode", "[recollect]") {
  // (x + y)^20 (x - y)^20 is (x^2 - y^2)^20, 21 terms, but its expansion
  // passes through 2^40 products: the bound (no cancellation counted)
  // refuses it before expand(), as it would a long leg's real explosion.
  symbol x("x"), y("y");
  StageProgram P;
  const ex a = P.intern("a", x + y), b = P.intern("b", x - y);
  const ex e = P.intern("e", pow(a, 20) * pow(b, 20));
  CHECK(!recollect(P, e, {x, y}));
  CHECK((pow(x + y, 20) * pow(x - y, 20)).expand().nops() == 21);  // what it refused
}
