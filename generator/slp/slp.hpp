// kedyn's straight-line program (SLP): the one representation every pass
// after the derivation works on (CasADi's ScalarAtomic list). Nodes are in
// topological order; building a node folds constants, zeros, ones and
// negations, and hash-conses it (global common-subexpression elimination:
// an identical node is built once).
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "derive/stage_program.hpp"

namespace kedyn {

enum class Op : std::uint8_t {
  input,     // an entry of s, sd, sdd or a parameter
  constant,
  add, sub, mul, div,
  neg,       // free
  sqrt,
  sign,      // sign(a), sign(0) = 0
  safe_div,  // a / b, or 0 when b == 0
  cos, sin,  // of a joint angle: from_joints' joint points only
};

struct Node {
  Op op = Op::constant;
  int a = -1, b = -1;
  double value = 0;  // constant
  int input = -1;    // index into Layout::inputs()
  Stage stage = Stage::kinematics;
};

struct NamedValue {
  std::string name;
  int node;
};

struct GuardStmt {
  int status;
  int lhs, rhs;  // fails unless lhs >= rhs (so NaN fails)
  std::string description;
  int before_node;  // emitted before the first node with index >= before_node
};

// x = -A^-1 b by the kernel's fixed-size LU with partial pivoting (r = k > 3).
// b has m columns (m right-hand sides share one factorisation of A); x is
// n x m, row-major, and is what the function writes to its output array.
// With a fast path (opt/static_pivot_lu), the elimination in a row order
// fixed at generation time is part of the program and its solution is in
// `outputs`; only when one of its `multipliers` exceeds lu_multiplier_bound
// (or is NaN) does the kernel fall back to the pivoted LU of A and b.
struct LuSolve {
  int n = 0;
  int m = 1;
  std::vector<int> A;  // n x n, row-major
  std::vector<int> b;  // n x m, row-major: row i, column j at i * m + j
  std::vector<int> multipliers;  // fast path: the L entries, checked before `check_before`
  int check_before = -1;
  // The output map (the idm's leg forces, derive/derivation.hpp LegForce):
  // the function writes scale_i x_ij + offset_ij; both empty: x itself.
  std::vector<int> scale;   // n
  std::vector<int> offset;  // n x m
  bool fast() const { return !multipliers.empty(); }
  bool mapped() const { return !scale.empty(); }
  // Every node the solve reads: A, b, the multipliers, the output map.
  template <class F>
  void for_each_node(F&& f) const {
    for (const auto* v : {&A, &b, &multipliers, &scale, &offset})
      for (int o : *v) f(o);
  }
  template <class F>
  void renumber(F&& f) {
    for (auto* v : {&A, &b, &multipliers, &scale, &offset})
      for (int& o : *v) o = f(o);
  }
};
inline constexpr double lu_multiplier_bound = 2.0;

struct Slp {
  LuSolve lu;  // n = 0: gamma comes from outputs
  std::vector<Node> nodes;
  std::vector<NamedValue> names;  // definitions, in order
  std::vector<GuardStmt> guards;
  std::vector<int> outputs;       // gamma, in actuator order
  // The function returns invalid_input (and zeros) unless every input node's
  // value is finite: one test of their sum, before anything else.
  bool finite_inputs = false;
  // A prepared program (opt/hoist_parameters): an input node whose `input` is
  // prepared_base + k reads member k of the kernel's Prepared instead of an
  // entry of Layout::inputs(); its finite check reads the inputs below
  // prepared_base and member finite_member (prepare()'s sum of the
  // parameters the function reads), not the other members.
  int prepared_base = -1;
  int finite_member = -1;
  // Every parameter reaches a result (planned on the Params program): the
  // results' test leaves out finite_member, which only the failure path's
  // test of every input reads.
  bool parameters_carried = false;
  bool is_prepared_input(const Node& n) const {
    return n.op == Op::input && prepared_base >= 0 && n.input >= prepared_base;
  }
};

class SlpBuilder {
 public:
  explicit SlpBuilder(bool cse = true) : cse_(cse) {}
  // Continues an existing program: new nodes are folded and shared with its nodes.
  explicit SlpBuilder(Slp existing);
  void set_stage(Stage s) { stage_ = s; }
  int input(int index);
  int constant(double v);
  int add(int a, int b);
  int sub(int a, int b);
  int mul(int a, int b);
  int div(int a, int b);
  int neg(int a);
  int sqrt(int a);
  int sign(int a);
  int safe_div(int a, int b);
  int cos(int a);
  int sin(int a);

  bool is_constant(int n, double v) const { return slp.nodes[n].op == Op::constant && slp.nodes[n].value == v; }
  Slp slp;

 private:
  int make(Node n);
  bool cse_;
  Stage stage_ = Stage::kinematics;
  std::unordered_map<std::string, int> table_;
};

}  // namespace kedyn

namespace kedyn {
// One line per node ("n12 = mul n3 n7  [forces] F_q_p1"), for --dump and tests.
std::string dump(const Slp& p);
}  // namespace kedyn
