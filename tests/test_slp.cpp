// The SLP builder's folding and hash-consing, and dead-code elimination:
// exact expected programs, order independence, value preservation. And the
// LU solve with several right-hand sides: interpreter, fast path, fallback,
// its emitted text compiled and run, its operation count.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <numeric>
#include <random>
#include <sstream>

#include "emit/lu_source.hpp"
#include "model/read_robot.hpp"
#include "opt/dead_code.hpp"
#include "opt/static_pivot_lu.hpp"
#include "report/op_count.hpp"
#include "slp/interpret.hpp"
#include "slp/lu_solve.hpp"
#include "slp/slp.hpp"
#include "test_support.hpp"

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

namespace {

constexpr int lu_n = 6, lu_m = 3;

// A random well-conditioned A (diagonally dominant in the row order
// `order`: row order[r] has its large entry in column r) and a random b.
Eigen::MatrixXd dominant(const std::vector<int>& order, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd A(lu_n, lu_n);
  for (int r = 0; r < lu_n; ++r)
    for (int c = 0; c < lu_n; ++c) A(r, c) = u(rng);
  for (int r = 0; r < lu_n; ++r) A(order[r], r) += 8;
  return A;
}

// x = -A^-1 b from an SLP whose A and b are inputs: a robot's s, sd and
// sdd entries stand for them (the program does not care what they mean).
struct LuProgram {
  Model model = read_robot_text(robot_text("gough_stewart"), "gough_stewart.yaml");
  Layout layout{model};
  std::vector<int> a_inputs, b_inputs;  // Layout::inputs() indices
  Slp slp;

  LuProgram() {
    std::vector<int> free;
    for (size_t i = 0; i < layout.inputs().size(); ++i) {
      const InputArray a = layout.inputs()[i].array;
      if (a == InputArray::s || a == InputArray::sd || a == InputArray::sdd) free.push_back(static_cast<int>(i));
    }
    REQUIRE(free.size() >= static_cast<size_t>(lu_n * lu_n + lu_n * lu_m));
    SlpBuilder b;
    b.set_stage(Stage::solve);
    for (int k = 0; k < lu_n * lu_n; ++k) a_inputs.push_back(free[k]);
    for (int k = 0; k < lu_n * lu_m; ++k) b_inputs.push_back(free[lu_n * lu_n + k]);
    for (int i : a_inputs) b.slp.lu.A.push_back(b.input(i));
    for (int i : b_inputs) b.slp.lu.b.push_back(b.input(i));
    b.slp.lu.n = lu_n;
    b.slp.lu.m = lu_m;
    slp = b.slp;
  }

  NumericInputs inputs(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) const {
    NumericInputs in;
    in.s.assign(layout.n_state(), 0.0);
    in.sd.assign(layout.n_rate(), 0.0);
    in.sdd.assign(layout.n_rate(), 0.0);
    auto set = [&](int input, double v) {
      const Input& x = layout.inputs()[input];
      auto& array = x.array == InputArray::s ? in.s : x.array == InputArray::sd ? in.sd : in.sdd;
      array.at(x.index) = v;
    };
    for (int r = 0; r < lu_n; ++r) {
      for (int c = 0; c < lu_n; ++c) set(a_inputs[r * lu_n + c], A(r, c));
      for (int j = 0; j < lu_m; ++j) set(b_inputs[r * lu_m + j], B(r, j));  // row-major
    }
    return in;
  }
};

// Interpreter's x (n x m, row-major) against Eigen's -A^-1 B.
void check_solution(const Interpretation& r, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  REQUIRE(r.status == 0);
  REQUIRE(r.gamma.size() == static_cast<size_t>(lu_n * lu_m));
  const Eigen::MatrixXd X = -A.partialPivLu().solve(B);
  for (int i = 0; i < lu_n; ++i)
    for (int j = 0; j < lu_m; ++j) CHECK(std::fabs(r.gamma[i * lu_m + j] - X(i, j)) <= 1e-12);
}

}  // namespace

TEST_CASE("an LU solve with three right-hand sides: the interpreter's pivoted LU equals Eigen's solve") {
  const LuProgram lp;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<int> order(lu_n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    const Eigen::MatrixXd A = dominant(order, rng);
    Eigen::MatrixXd B(lu_n, lu_m);
    for (int i = 0; i < lu_n; ++i)
      for (int j = 0; j < lu_m; ++j) B(i, j) = u(rng);
    check_solution(interpret(lp.slp, lp.layout, lp.inputs(A, B)), A, B);
  }
  // dead-code elimination keeps the columns
  const Slp live = eliminate_dead_code(lp.slp);
  CHECK(live.lu.m == lu_m);
  CHECK(live.lu.b.size() == static_cast<size_t>(lu_n * lu_m));
  // the op count of the pivoted solve: factor once, substitute per column
  CHECK(count_ops(lp.slp).stages[static_cast<int>(Stage::solve)].mul == lu_solve_ops(lu_n, lu_m).mul);
  CHECK(lu_solve_ops(lu_n, 1).mul == lu_solve_ops(lu_n).mul);
  CHECK(lu_solve_ops(lu_n, 1).add == lu_solve_ops(lu_n).add);
}

TEST_CASE("an LU solve with three right-hand sides: the fast path and its fallback equal Eigen's solve") {
  const LuProgram lp;
  const std::vector<int> fixed = {2, 0, 1, 5, 3, 4};
  const Slp fast = eliminate_dead_code(add_static_pivot_lu(lp.slp, fixed, platform_singular_threshold));
  REQUIRE(fast.lu.fast());
  CHECK(fast.lu.m == lu_m);
  CHECK(fast.outputs.size() == static_cast<size_t>(lu_n * lu_m));
  CHECK(fast.lu.multipliers.size() == static_cast<size_t>(lu_n * (lu_n - 1) / 2));  // shared by the columns
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int fast_runs = 0, fallbacks = 0;
  for (int trial = 0; trial < 20; ++trial) {
    // even trials: dominant in the fixed order (the fast path holds);
    // odd ones: in the identity order, so a multiplier of the fixed order trips
    std::vector<int> identity(lu_n);
    std::iota(identity.begin(), identity.end(), 0);
    const Eigen::MatrixXd A = dominant(trial % 2 ? identity : fixed, rng);
    Eigen::MatrixXd B(lu_n, lu_m);
    for (int i = 0; i < lu_n; ++i)
      for (int j = 0; j < lu_m; ++j) B(i, j) = u(rng);
    const Interpretation r = interpret(fast, lp.layout, lp.inputs(A, B));
    check_solution(r, A, B);
    bool bounded = true;
    for (int l : fast.lu.multipliers) bounded = bounded && std::fabs(r.values[l]) <= lu_multiplier_bound;
    CHECK(bounded == (trial % 2 == 0));
    if (bounded) {
      ++fast_runs;  // the solution is the program's outputs
      for (size_t k = 0; k < fast.outputs.size(); ++k) CHECK(r.values[fast.outputs[k]] == r.gamma[k]);
    } else {
      ++fallbacks;
    }
  }
  CHECK(fast_runs == 10);
  CHECK(fallbacks == 10);
}

#ifdef KEDYN_CXX
TEST_CASE("the emitted kd_lu_solve<n, m> compiles, runs as its numeric twin and counts lu_solve_ops(n, m)") {
  // The emitted text twice: as it is, and with its doubles replaced by a
  // type that counts the operations the loops execute (negation and fabs
  // are free, as in lu_solve_ops).
  const std::string text = lu_solve_source(platform_singular_threshold) + lu_solve_columns_source(platform_singular_threshold);
  std::string counted = text;
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"std::fabs", "kd_abs"}, {"double", "Num"}})
    for (size_t at = counted.find(from); at != std::string::npos; at = counted.find(from, at + to.size()))
      counted.replace(at, from.size(), to);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<int> order = {3, 1, 4, 0, 5, 2};
  const Eigen::MatrixXd A = dominant(order, rng);
  std::vector<double> a(lu_n * lu_n), bm(lu_n * lu_m);
  std::string a_text, b_text, b1_text;
  for (int r = 0; r < lu_n; ++r) {
    a_text += "{";
    b_text += "{";
    for (int c = 0; c < lu_n; ++c) a_text += fmt::format("{:.17g}, ", a[r * lu_n + c] = A(r, c));
    for (int j = 0; j < lu_m; ++j) b_text += fmt::format("{:.17g}, ", bm[r * lu_m + j] = u(rng));
    b1_text += fmt::format("{:.17g}, ", bm[r * lu_m]);
    a_text += "}, ";
    b_text += "}, ";
  }
  const std::string program = "#include <cmath>\n#include <cstdio>\n"
      "namespace plain {\n" + text + "}\n"
      "struct Num {\n"
      "  double v = 0;\n"
      "  Num() = default;\n"
      "  Num(double x) : v(x) {}\n"
      "  static inline long add = 0, mul = 0, div = 0, cmp = 0;\n"
      "  Num& operator+=(Num o) { ++add; v += o.v; return *this; }\n"
      "  Num& operator-=(Num o) { ++add; v -= o.v; return *this; }\n"
      "  Num& operator*=(Num o) { ++mul; v *= o.v; return *this; }\n"
      "};\n"
      "inline Num operator+(Num a, Num b) { ++Num::add; return a.v + b.v; }\n"
      "inline Num operator-(Num a, Num b) { ++Num::add; return a.v - b.v; }\n"
      "inline Num operator*(Num a, Num b) { ++Num::mul; return a.v * b.v; }\n"
      "inline Num operator/(Num a, Num b) { ++Num::div; return a.v / b.v; }\n"
      "inline Num operator-(Num a) { return -a.v; }\n"
      "inline bool operator>(Num a, Num b) { ++Num::cmp; return a.v > b.v; }\n"
      "inline bool operator>=(Num a, Num b) { ++Num::cmp; return a.v >= b.v; }\n"
      "inline bool operator==(Num a, Num b) { ++Num::cmp; return a.v == b.v; }\n"
      "inline Num kd_abs(Num a) { return std::fabs(a.v); }\n"
      "namespace counted {\n" + counted + "}\n"
      "int main() {\n"
      "  double A[6][6] = {" + a_text + "};\n"
      "  double b[6][3] = {" + b_text + "};\n"
      "  double x[18];\n"
      "  if (!plain::kd_lu_solve(A, b, x)) return 1;\n"
      "  for (double v : x) std::printf(\"%.17g\\n\", v);\n"
      "  double A1[6][6] = {" + a_text + "};\n"
      "  double b1[6] = {" + b1_text + "};\n"
      "  double x1[6];\n"
      "  if (!plain::kd_lu_solve(A1, b1, x1)) return 1;\n"
      "  for (double v : x1) std::printf(\"%.17g\\n\", v);\n"
      "  Num NA[6][6] = {" + a_text + "};\n"
      "  Num Nb[6][3] = {" + b_text + "};\n"
      "  Num Nx[18];\n"
      "  if (!counted::kd_lu_solve(NA, Nb, Nx)) return 1;\n"
      "  std::printf(\"%ld %ld %ld %ld\\n\", Num::add, Num::mul, Num::div, Num::cmp);\n"
      "  Num::add = Num::mul = Num::div = Num::cmp = 0;\n"
      "  Num NA1[6][6] = {" + a_text + "};\n"
      "  Num Nb1[6] = {" + b1_text + "};\n"
      "  Num Nx1[6];\n"
      "  if (!counted::kd_lu_solve(NA1, Nb1, Nx1)) return 1;\n"
      "  std::printf(\"%ld %ld %ld %ld\\n\", Num::add, Num::mul, Num::div, Num::cmp);\n"
      "  return 0;\n"
      "}\n";
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("kedyn_lu_{}", static_cast<long>(std::random_device{}()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "lu.cpp") << program;
  }
  const std::string compile = fmt::format("\"{}\" -std=c++17 -O1 -ffp-contract=off -o \"{}\" \"{}\"", KEDYN_CXX,
                                          (dir / "lu").string(), (dir / "lu.cpp").string());
  REQUIRE(std::system(compile.c_str()) == 0);
  REQUIRE(std::system(fmt::format("\"{}\" > \"{}\"", (dir / "lu").string(), (dir / "out.txt").string()).c_str()) == 0);
  std::istringstream out(read_text((dir / "out.txt").string()));
  std::filesystem::remove_all(dir);
  // the numeric twin, step for step: the same doubles
  std::vector<double> x, x1;
  REQUIRE(lu_solve(lu_n, lu_m, a, bm, platform_singular_threshold, x));
  std::vector<double> b1;
  for (int r = 0; r < lu_n; ++r) b1.push_back(bm[r * lu_m]);
  REQUIRE(lu_solve(lu_n, a, b1, platform_singular_threshold, x1));
  for (double v : x) {
    double emitted = 0;
    out >> emitted;
    CHECK(emitted == v);
  }
  for (double v : x1) {
    double emitted = 0;
    out >> emitted;
    CHECK(emitted == v);
  }
  for (int m : {lu_m, 1}) {
    long add = 0, mul = 0, div = 0, cmp = 0;
    out >> add >> mul >> div >> cmp;
    const OpCount expected = lu_solve_ops(lu_n, m);
    CHECK(add == expected.add);
    CHECK(mul == expected.mul);
    CHECK(div == expected.div);
    CHECK(cmp == expected.cmp);
  }
  // and the twin's first column is the one-column solve's
  for (int i = 0; i < lu_n; ++i) CHECK(x[i * lu_m] == x1[i]);
}
#endif
