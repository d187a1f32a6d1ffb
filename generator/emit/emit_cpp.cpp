#include "emit/emit_cpp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <map>
#include <stdexcept>

#include "emit/templates.inc"
#include "emit/from_joints_source.hpp"
#include "emit/lu_source.hpp"
#include "slp/finite_check.hpp"

#ifndef KEDYN_VERSION
#define KEDYN_VERSION "0.0.0"
#endif

namespace kedyn {
namespace {

std::string identifier_of(const std::string& layout_name) {
  std::string s = layout_name;
  std::replace(s.begin(), s.end(), '.', '_');
  return s;
}

// An output array of a kernel function: its name, its size as a C++
// expression of the header's constants, and how many outputs it takes.
struct OutputArray {
  std::string name, size;
  int count = 0;
};

class Printer {
 public:
  // `banner`: one heading for the whole program instead of the stages'.
  // `members`: the names of Prepared's members, for a prepared program's inputs.
  Printer(const Derivation& d, const Slp& p, const char* banner = nullptr,
          const std::vector<std::string>* members = nullptr)
      : d_(d), p_(p), banner_(banner), members_(members), check_(plan_finite_check(p)) {
    uses_.assign(p.nodes.size(), 0);
    for (const Node& n : p.nodes) {
      if (n.a >= 0) ++uses_[n.a];
      if (n.b >= 0) ++uses_[n.b];
    }
    for (int o : p.outputs) ++uses_[o];
    // the results' test reads every result by name
    if (results_check())
      for (int o : p.outputs) ++uses_[o];
    p.lu.for_each_node([&](int o) { ++uses_[o]; });
    for (const auto& g : p.guards) ++uses_[g.lhs], ++uses_[g.rhs];
    name_.assign(p.nodes.size(), "");
    for (const auto& nv : p.names)
      if (name_[nv.node].empty() && p.nodes[nv.node].op != Op::input && p.nodes[nv.node].op != Op::constant)
        name_[nv.node] = nv.name;
    int t = 0;
    for (size_t i = 0; i < p.nodes.size(); ++i) {
      const Node& n = p.nodes[i];
      if (p.is_prepared_input(n)) {
        name_[i] = "pr." + (*members_)[n.input - p.prepared_base];
      } else if (n.op == Op::input) {
        const Input& in = d.layout.inputs()[n.input];
        name_[i] = in.array == InputArray::param ? "p." + in.local : in.local;
      } else if (n.op != Op::constant && name_[i].empty() && uses_[i] > 1) {
        name_[i] = fmt::format("t{}", t++);
      }
    }
  }

  // The function body; `outs` receive the outputs in order (gamma,
  // residual, xdd, sdd, J; from_pose's s, sd, sdd), each with its size;
  // `params` are the function's array parameters, each cast to void when the
  // body does not read it.
  std::string body(const std::vector<OutputArray>& outs, const std::vector<std::string>& labels,
                   const std::vector<std::string>& params) {
    outs_ = outs;
    const std::string& out_array = outs.front().name;
    std::string out;
    std::map<std::string, bool> used;
    // Inputs as named locals, in layout order.
    for (size_t i = 0; i < p_.nodes.size(); ++i) {
      const Node& n = p_.nodes[i];
      if (n.op != Op::input) continue;
      if (p_.is_prepared_input(n)) { used["pr"] = true; continue; }
      const Input& in = d_.layout.inputs()[n.input];
      if (in.array == InputArray::param) { used["p"] = true; continue; }
      const char* arr = array_name(in.array);
      used[arr] = true;
      inputs_.emplace_back(static_cast<int>(in.array) * 100000 + in.index,
                           fmt::format("  const double {} = {}[{}];\n", in.local, arr, in.index));
    }
    std::sort(inputs_.begin(), inputs_.end());
    for (const auto& param : params)
      if (!used[param]) out += "  (void)" + param + ";\n";
    if (!inputs_.empty()) out += "  // --- inputs ---\n";
    for (const auto& [k, line] : inputs_) out += line;
    if (check_.mode == FiniteCheck::Mode::inputs) out += finite_check();
    if (results_check() && !p_.guards.empty())
      out += "  // a failing check tests every input first: a NaN or an infinity reads invalid_input\n"
             "  const auto inputs_finite = [&]() noexcept {\n" +
             sum_text("    ", "const double input_sum = ", keyed_terms(check_.all_inputs)) +
             "    return input_sum - input_sum == 0.0;\n  };\n";

    int stage = -1;
    size_t g = 0;
    for (size_t i = 0; i <= p_.nodes.size(); ++i) {
      if (p_.lu.fast() && p_.lu.check_before == static_cast<int>(i)) out += fallback(out_array);
      for (; g < p_.guards.size() && p_.guards[g].before_node == static_cast<int>(i); ++g) {
        const GuardStmt& gs = p_.guards[g];
        // !(a >= b) rather than a < b: a NaN input fails the check too
        const std::string status = results_check() ? fmt::format("inputs_finite() ? Status::{} : Status::invalid_input",
                                                                 status_name(gs.status))
                                                   : "Status::" + std::string(status_name(gs.status));
        out += fmt::format("  if (!({} >= {})) return {};  // {}\n", expr(gs.lhs, 2), expr(gs.rhs, 2),
                           fail_with(status), gs.description);
      }
      if (i == p_.nodes.size()) break;
      const Node& n = p_.nodes[i];
      if (n.op == Op::input || n.op == Op::constant || name_[i].empty()) continue;
      // One banner per stage, or the program's own banner once.
      const int heading = banner_ ? 0 : static_cast<int>(n.stage) + 1;
      if (heading != stage) {
        // The forward directions return to kinematics after the constraints.
        const bool second_order = stage > heading && n.stage == Stage::kinematics;
        stage = heading;
        out += fmt::format("  // --- {} ---\n", banner_ ? banner_ : second_order ? second_order_banner : banner(n.stage));
      }
      out += fmt::format("  const double {} = {};\n", name_[i], definition(static_cast<int>(i)));
    }
    if (p_.lu.n > 0 && !p_.lu.fast()) {
      out += forward() ? "  // --- solve xdd = -M^-1 b: LU with partial pivoting ---\n"
                       : "  // --- solve Gamma = -A^-1 b: LU with partial pivoting (eq. 59) ---\n";
      out += pivoted_lu(out_array, "  ");
    }
    if (results_check()) {
      // the results (and the inputs that reach none of them) summed: non-finite if any input is
      out += "  // --- every result finite, else invalid_input (a NaN or an infinity among the inputs reaches one) ---\n" +
             sum_text("  ", "const double result_sum = ", checked_terms(check_.terms)) +
             fmt::format("  if (!(result_sum - result_sum == 0.0)) return {};\n", fail("invalid_input"));
    }
    if (!p_.outputs.empty()) out += "  // --- outputs ---\n";
    if (!p_.outputs.empty() && labels.size() != p_.outputs.size())
      throw std::logic_error(fmt::format("emit: {} outputs but {} labels", p_.outputs.size(), labels.size()));
    size_t k = 0;
    for (const OutputArray& o : outs)
      for (int i = 0; i < o.count && k < p_.outputs.size(); ++i, ++k)
        out += fmt::format("  {}[{}] = {};  // {}\n", o.name, i, expr(p_.outputs[k], 0), labels[k]);
    // members: every output, named by its label
    if (!outs.empty() && outs.front().count < 0)
      for (; k < p_.outputs.size(); ++k)
        out += fmt::format("  {}.{} = {};\n", outs.front().name, labels[k], expr(p_.outputs[k], 0));
    return out;
  }

  // "return" of a non-ok status: every output array zeroed.
  std::string fail(const std::string& status) const { return fail_with("Status::" + status); }
  std::string fail_with(const std::string& status_expr) const {
    std::string call = status_expr;
    for (auto o = outs_.rbegin(); o != outs_.rend(); ++o) call = fmt::format("kd_fail({}, {}, {})", o->name, o->size, call);
    return call;
  }
  bool results_check() const { return check_.mode == FiniteCheck::Mode::results; }

  static const char* status_name(int status) {
    switch (status) {
      case 1: return "leg_singular";
      case 2: return "platform_singular";
      case 3: return "not_converged";
      case 4: return "unreachable";
      case 5: return "invalid_input";
    }
    return "ok";
  }

  // invalid_input unless every input read is finite: a NaN or an infinity
  // makes their sum non-finite (so does a sum that overflows, ~1e308).
  // Summed as a balanced tree, so the check adds little latency.
  // Layout order, the parameters last; of a prepared program's members only
  // prepare()'s sum of the parameters (plan_finite_check: the prepared values
  // themselves may overflow where the Params function's would).
  long input_key(int node) const {
    if (p_.is_prepared_input(p_.nodes[node])) return 100L * 100000;
    const Input& in = d_.layout.inputs()[p_.nodes[node].input];
    const long array = in.array == InputArray::param ? 100 : static_cast<long>(in.array);
    return array * 100000 + in.index;
  }
  // A results' test's terms (plan_finite_check): the values in their order, then the inputs in layout order.
  std::vector<std::pair<long, std::string>> checked_terms(const std::vector<int>& nodes) const {
    std::vector<std::pair<long, std::string>> terms;
    for (size_t k = 0; k < nodes.size(); ++k) {
      const int node = nodes[k];
      terms.emplace_back(p_.nodes[node].op == Op::input ? 1000000000L + input_key(node) : static_cast<long>(k),
                         expr(node, 1));
    }
    std::sort(terms.begin(), terms.end());
    return terms;
  }
  std::vector<std::pair<long, std::string>> keyed_terms(const std::vector<int>& nodes) const {
    std::vector<std::pair<long, std::string>> keyed;
    for (int i : nodes) keyed.emplace_back(input_key(i), name_[i]);
    std::sort(keyed.begin(), keyed.end());
    return keyed;
  }

  std::string finite_check() const {
    const std::string sum = sum_text("  ", "const double input_sum = ", keyed_terms(check_.all_inputs));
    if (sum.empty()) return "";
    return "  // --- every input finite, else invalid_input ---\n" + sum +
           fmt::format("  if (!(input_sum - input_sum == 0.0)) return {};\n", fail("invalid_input"));
  }

  // "  <head>a + b + (c + d) ...;": a balanced sum of the terms in their
  // order, wrapped at the additions at 110 columns.
  static std::string sum_text(const std::string& indent, const std::string& head,
                              const std::vector<std::pair<long, std::string>>& keyed) {
    const std::string continuation = indent + "    ";
    std::vector<std::string> terms;
    for (const auto& [key, term] : keyed) terms.push_back(term);
    if (terms.empty()) return "";
    std::string sum = balanced_sum(terms, 0, terms.size());
    std::string wrapped, line = indent + head;
    size_t start = 0;
    while (start < sum.size()) {
      size_t next = sum.find(" + ", start);
      const std::string piece = sum.substr(start, next == std::string::npos ? std::string::npos : next + 3 - start);
      if (line.size() + piece.size() > 111 && line.size() > continuation.size() + 2) {
        wrapped += line.substr(0, line.find_last_not_of(' ') + 1) + "\n";
        line = continuation;
      }
      line += piece;
      start = next == std::string::npos ? sum.size() : next + 3;
    }
    return wrapped + line + ";\n";
  }

  // a + b + (c + d) ...: a balanced tree, left-associative where unparenthesised.
  static std::string balanced_sum(const std::vector<std::string>& t, size_t lo, size_t hi) {
    if (hi - lo == 1) return t[lo];
    const size_t mid = lo + (hi - lo + 1) / 2;
    const std::string right = balanced_sum(t, mid, hi);
    return balanced_sum(t, lo, mid) + " + " + (hi - mid > 1 ? "(" + right + ")" : right);
  }

  // The pivoted LU of A and b, writing out_array.
  std::string pivoted_lu(const std::string& out_array, const std::string& indent) const {
    const int n = p_.lu.n;
    std::string out = fmt::format("{}double A[{}][{}] = {{\n", indent, n, n);
    for (int r = 0; r < n; ++r) {
      std::string row;
      for (int c = 0; c < n; ++c) row += (c ? ", " : "") + expr(p_.lu.A[r * n + c], 0);
      out += indent + "    {" + row + "},\n";
    }
    out += indent + "};\n";
    const int m = p_.lu.m;
    if (m == 1) {
      std::string rhs;
      for (int r = 0; r < n; ++r) rhs += (r ? ", " : "") + expr(p_.lu.b[r], 0);
      out += fmt::format("{}double b[{}] = {{{}}};\n", indent, n, rhs);
    } else {  // one row of right-hand sides a line; kd_lu_solve<n, m> writes out_array n x m, row-major
      out += fmt::format("{}double b[{}][{}] = {{\n", indent, n, m);
      for (int r = 0; r < n; ++r) {
        std::string row;
        for (int j = 0; j < m; ++j) row += (j ? ", " : "") + expr(p_.lu.b[r * m + j], 0);
        out += indent + "    {" + row + "},\n";
      }
      out += indent + "};\n";
    }
    out += fmt::format("{}if (!kd_lu_solve(A, b, {})) return {};\n", indent, out_array, fail("platform_singular"));
    if (p_.lu.mapped()) {
      out += indent + "// the unknowns' leg forces to the efforts: scale x + offset\n";
      for (int r = 0; r < n; ++r)
        for (int j = 0; j < m; ++j) {
          const std::string x = fmt::format("{}[{}]", out_array, r * m + j);
          const int scale = p_.lu.scale[r], offset = p_.lu.offset[r * m + j];
          auto is = [&](int node, double v) { return p_.nodes[node].op == Op::constant && p_.nodes[node].value == v; };
          if (is(scale, 1) && is(offset, 0)) continue;
          out += fmt::format("{}{} = {}{}{};\n", indent, x, is(scale, 1) ? "" : expr(scale, 2) + " * ", x,
                             is(offset, 0) ? "" : " + " + expr(offset, 2));
        }
    }
    return out;
  }

  // The fast path's check: every multiplier of the fixed row order bounded,
  // else the pivoted LU (a NaN fails the check too).
  std::string fallback(const std::string& out_array) const {
    std::string cond;
    for (size_t k = 0; k < p_.lu.multipliers.size(); ++k)
      cond += fmt::format("{}(std::fabs({}) <= {})", k ? (k % 4 ? " & " : " &\n        ") : "",
                          expr(p_.lu.multipliers[k], 0), cpp_double(lu_multiplier_bound));
    std::string out = fmt::format(
        "  // --- the row order fixed at generation time is good here unless a multiplier exceeds {}:\n"
        "  //     then LU with partial pivoting ---\n",
        cpp_double(lu_multiplier_bound));
    out += "  if (!(" + cond + ")) {\n";
    if (results_check()) {
      // A and b finite (an infinite pivot would turn an input's infinity into a zero), then the solution
      out += sum_text("    ", "const double entry_sum = ", checked_terms(check_.fallback_terms)) +
             fmt::format("    if (!(entry_sum - entry_sum == 0.0)) return {};\n", fail("invalid_input"));
    }
    out += pivoted_lu(out_array, "    ");
    if (results_check())
      out += fmt::format(
          "    double solution_sum = 0.0;\n"
          "    for (int i = 0; i < {0}; ++i) solution_sum += {1}[i];\n"
          "    if (!(solution_sum - solution_sum == 0.0)) return {2};\n",
          p_.lu.n * p_.lu.m, out_array, fail("invalid_input"));
    out += "    return Status::ok;\n  }\n";
    return out;
  }

  bool uses(Op op) const {
    return std::any_of(p_.nodes.begin(), p_.nodes.end(), [op](const Node& n) { return n.op == op; });
  }

 private:
  static constexpr const char* second_order_banner =
      "second-order kinematics: element accelerations from xdd (eq. 33 projected on x_n), then "
      "omega_dot and the centres of mass (eq. 13, 27-33)";

  bool forward() const { return d_.direction == Direction::forward; }

  const char* banner(Stage s) const {
    switch (s) {
      case Stage::kinematics:
        if (d_.direction == Direction::jacobian) return "kinematics: joint-axis normals y = z x x (eq. 11)";
        return d_.direction == Direction::inverse ? "kinematics: element velocities and accelerations (eq. 11-15, 27-33)"
                                                  : "kinematics: element velocities (eq. 11-15)";
      case Stage::constraints: return "motion constraints by projection on x_n (eq. 37-46)";
      case Stage::forces: return "forces: gravity, inertia, actuators, friction (Table 2, eq. 16-21)";
      case Stage::dynamic_coordinates:
        return forward() ? "dynamic coordinates and constraints, M xdd + b(Gamma) = 0 (eq. 52-58)"
                         : "dynamic coordinates and constraints, A Gamma + b = 0 (eq. 52-58)";
      case Stage::solve:
        if (d_.direction == Direction::jacobian) return "Jacobian: q_dot = J X_dot, row i = (C_i^T x_n / kappa)^T (eq. 37-43)";
        return forward() ? "solve xdd = -M^-1 b" : "solve Gamma = -A^+ b (eq. 59)";
    }
    return "";
  }

  static const char* array_name(InputArray a) {
    switch (a) {
      case InputArray::s: return "s";
      case InputArray::sd: return "sd";
      case InputArray::sdd: return "sdd";
      case InputArray::gamma: return "gamma";
      case InputArray::xdd: return "xdd";
      case InputArray::wrench: return "wrench";
      case InputArray::pose: return "pose";
      case InputArray::twist: return "twist";
      case InputArray::accel: return "accel";
      case InputArray::q: return "q";
      case InputArray::qd: return "qd";
      case InputArray::qdd: return "qdd";
      case InputArray::joint_points: return "joint_points";
      case InputArray::delta: return "delta";
      case InputArray::xdot: return "xdot";
      case InputArray::xddot: return "xddot";
      case InputArray::param: return "p";
    }
    return "";
  }

  // Precedence: 1 sum, 2 product, 3 unary minus, 4 atom.
  std::string expr(int i, int min_prec) const {
    int prec = 4;
    std::string s = name_[i].empty() ? inline_expr(i, prec) : name_[i];
    return prec < min_prec ? "(" + s + ")" : s;
  }

  std::string definition(int i) const {
    int prec = 4;
    return inline_expr(i, prec);
  }

  std::string inline_expr(int i, int& prec) const {
    const Node& n = p_.nodes[i];
    switch (n.op) {
      case Op::input: prec = 4; return name_[i];
      case Op::constant: prec = n.value < 0 ? 3 : 4; return cpp_double(n.value);
      case Op::add: prec = 1; return expr(n.a, 1) + " + " + expr(n.b, 2);
      case Op::sub: prec = 1; return expr(n.a, 1) + " - " + expr(n.b, 2);
      case Op::mul: prec = 2; return expr(n.a, 2) + " * " + expr(n.b, 3);
      case Op::div: prec = 2; return expr(n.a, 2) + " / " + expr(n.b, 3);
      case Op::neg: prec = 3; return "-" + expr(n.a, 4);
      case Op::sqrt: prec = 4; return "std::sqrt(" + expr(n.a, 0) + ")";
      case Op::sign: prec = 4; return "kd_sign(" + expr(n.a, 0) + ")";
      case Op::safe_div: prec = 4; return "kd_safe_div(" + expr(n.a, 0) + ", " + expr(n.b, 0) + ")";
      case Op::cos: prec = 4; return "std::cos(" + expr(n.a, 0) + ")";
      case Op::sin: prec = 4; return "std::sin(" + expr(n.a, 0) + ")";
    }
    return "";
  }

  const Derivation& d_;
  const Slp& p_;
  const char* banner_;
  const std::vector<std::string>* members_;
  FiniteCheck check_;
  std::vector<int> uses_;
  std::vector<std::string> name_;
  std::vector<std::pair<int, std::string>> inputs_;
  std::vector<OutputArray> outs_;
};

}  // namespace

std::string cpp_double(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string generator_version() { return std::string("kedyn ") + KEDYN_VERSION; }

std::string generate_command_options(const EmitOptions& o) {
  std::string s;
  if (o.bake) s += " --bake";
  if (!o.cse) s += " --no-cse";
  s += " --name " + o.name;
  return s;
}

namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// "Status idm(const double* s, ..., double* gamma)", wrapped at 110 columns
// with the arguments aligned after the parenthesis.
std::string signature(const std::string& head, const std::vector<std::string>& args, const std::string& tail) {
  std::string out = head + "(";
  const size_t indent = out.size();
  size_t column = out.size();
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string piece = args[i] + (i + 1 < args.size() ? "," : ")" + tail);
    if (i > 0 && column + 1 + piece.size() > 110) {
      out += "\n" + std::string(indent, ' ');
      column = indent;
    } else if (i > 0) {
      out += " ";
      ++column;
    }
    out += piece;
    column += piece.size();
  }
  return out;
}

// Parameter declarations of a function: C++ (Params) or C ABI (params array).
std::vector<std::string> declared_args(const KernelFunctionSpec& f, bool c_abi) {
  std::vector<std::string> out;
  for (size_t i = 0; i < f.args.size(); ++i) {
    const std::string& a = f.args[i];
    if (a == "p") out.push_back(c_abi ? "const double* params" : "const Params& p");
    else out.push_back((i + f.n_outputs >= f.args.size() ? "double* " : "const double* ") + a);
  }
  return out;
}

// The label of every entry of output array `out`, for the emitted comments.
std::vector<std::string> output_labels(const Derivation& d, const std::string& out,
                                       const BaseParameters* base = nullptr) {
  std::vector<std::string> labels;
  if (out == "pi")
    for (const auto& prm : d.pi->list) labels.push_back(prm.name);
  if (out == "Y")
    for (const auto& a : d.layout.actuators())
      for (const auto& prm : d.pi->list) labels.push_back("d " + a.name + " / d " + prm.name);
  if (out == "Yb")
    for (const auto& a : d.layout.actuators())
      for (const auto& b : base->list) labels.push_back("d " + a.name + " / d " + b.name);
  auto entries = [&](const std::vector<LayoutEntry>& table, bool acceleration) {
    for (const auto& e : table) {
      // p1.x_dot -> p1.x_ddot, platform.v -> platform.a, platform.omega -> platform.alpha
      const std::string name = !acceleration            ? e.name
                               : e.name == "platform.v"     ? "platform.a"
                               : e.name == "platform.omega" ? "platform.alpha"
                                                            : e.name.substr(0, e.name.size() - 4) + "_ddot";
      for (int c = 0; c < e.size; ++c) labels.push_back(e.size == 1 ? name : fmt::format("{}[{}]", name, c));
    }
  };
  if (out == "gamma")
    for (const auto& a : d.layout.actuators()) labels.push_back(a.name);
  if (out == "residual") labels = d.residual_names;
  if (out == "xdd")
    for (int i = 0; i < d.layout.n_xdd(); ++i) labels.push_back("platform " + d.layout.xdd_name(i));
  if (out == "s") entries(d.layout.state(), false);
  if (out == "sd") entries(d.layout.rates(), false);
  if (out == "sdd") entries(d.layout.rates(), true);
  if (out == "J" || out == "K")
    for (const auto& a : d.layout.actuators())
      for (int r : d.rows) labels.push_back((out == "J" ? "d " + a.name : "closure of " + a.element) + " / d " +
                                            twist_name(d.model, r));
  if (out == "rho" || out == "b")
    for (const auto& a : d.layout.actuators()) labels.push_back("closure of " + a.element);
  if (out == "guess" || out == "pose_next")
    for (const auto& in : d.layout.inputs())
      if (in.array == InputArray::pose) labels.push_back(in.local);
  if (out == "joint_points")
    for (const auto& leg : d.model.legs)
      for (const char* what : {"P", "P_dot", "P_ddot"})
        for (const char* c : {"x", "y", "z"}) labels.push_back(fmt::format("leg {} {}_{}", leg.name, what, c));
  return labels;
}

std::string comma_list(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

// One heading for the whole program of a front end or a from_joints step.
const char* program_banner(Direction d) {
  switch (d) {
    case Direction::from_pose:
      return "inverse kinematics of every leg in closed form (home: branches), then the rates and accelerations by "
             "projection on x_n (eq. 37-46, 33)";
    case Direction::fj_joint_points:
      return "joint points P of the joint coordinates q: a revolute's x = cos q zero + sin q (z x zero)";
    case Direction::fj_guess: return "the pose held in s";
    case Direction::fj_closure: return "closures rho = (|B - P|^2 - l^2) / (2 l^2) and their Jacobian K";
    case Direction::fj_update: return "Newton update: p + delta_v; R turned by Cayley(delta_omega), x about z";
    case Direction::fj_velocity: return "velocity equations K X_dot + b = 0";
    case Direction::fj_acceleration: return "acceleration equations K X_ddot + b = 0";
    case Direction::fj_finish:
      return "every element from the joint points, then the rates and accelerations by projection on x_n (eq. 37-46, 33)";
    default: return nullptr;
  }
}

std::string from_joints_constants() {
  return fmt::format(
      "// from_joints: q, qd, qdd hold n_joints entries in gamma's order. Newton stops\n"
      "// when every closure's relative residual is below from_joints_tolerance, and\n"
      "// fails with not_converged after from_joints_max_iterations steps.\n"
      "inline constexpr int from_joints_max_iterations = {};\n"
      "inline constexpr double from_joints_tolerance = {};\n\n",
      from_joints_max_iterations, cpp_double(from_joints_tolerance));
}

// n_dynamic and n_base, and what they count: the dynamic parameters with
// their values at the file's defaults, the base parameters as combinations.
std::string identification_constants(const std::vector<KernelFunction>& functions, const Derivation& d) {
  const KernelFunction* with_base = base_function(functions);
  const BaseParameters* base = with_base ? with_base->base.get() : nullptr;
  const auto& pi = d.pi->list;
  std::string s = fmt::format(
      "// Identification (docs/identification.md): gamma = Y pi = Yb beta. The dynamic\n"
      "// parameters pi, in Y's column order, with their values at the file's defaults:\n");
  for (size_t j = 0; j < pi.size(); ++j) s += fmt::format("//   [{}] {} = {}\n", j, pi[j].name, cpp_double(pi[j].value));
  s += fmt::format("inline constexpr int n_dynamic = {};\n", pi.size());
  if (base) {
    s += "// The base parameters beta, in Yb's column order, as combinations of pi:\n";
    for (size_t i = 0; i < base->list.size(); ++i) {
      std::string sum;
      for (const auto& [j, c] : base->list[i].combination)
        sum += (sum.empty() ? "" : c < 0 ? " - " : " + ") +
               (std::fabs(c) == 1 ? std::string() : cpp_double(std::fabs(c)) + " ") + pi[j].name;
      s += fmt::format("//   [{}] {} = {}\n", i, base->list[i].name, sum);
    }
    s += fmt::format("inline constexpr int n_base = {};\n", base->list.size());
  }
  return s + "\n";
}

// A prepared overload's arguments: the Params replaced by the Prepared.
std::vector<std::string> prepared_args(const KernelFunctionSpec& f, bool c_abi) {
  std::vector<std::string> out = declared_args(f, c_abi);
  for (auto& a : out)
    if (a == "const Params& p" || a == "const double* params") a = c_abi ? "const double* prepared" : "const Prepared& pr";
  return out;
}

}  // namespace

EmittedKernel emit_cpp(const std::vector<KernelFunction>& functions, const EmitOptions& o,
                       const PreparedKernel& prepared) {
  const Derivation& d = *functions.front().derivation;
  const Model& m = d.model;
  const std::string ns = "kedyn::" + o.name + "::";

  std::string params, params_from_array;
  const int n_params = o.bake ? 0 : static_cast<int>(m.parameters.size());
  if (n_params > 0) {
    params_from_array += "  if (params != nullptr) {\n";
    for (size_t i = 0; i < m.parameters.size(); ++i) {
      params += fmt::format("  double {} = {};\n", m.parameters[i].name, cpp_double(m.parameters[i].value));
      params_from_array += fmt::format("    p.{} = params[{}];\n", m.parameters[i].name, i);
    }
    params_from_array += "  }\n";
  } else {
    params_from_array = "  (void)params;\n";
  }

  // Every function: its declaration, definition, C ABI definition and prototype.
  std::vector<Printer> printers;
  printers.reserve(functions.size() + 1 + prepared.functions.size());
  std::string declarations, definitions, c_abi, prototypes;
  for (const KernelFunction& f : functions) {
    const KernelFunctionSpec& spec = *f.spec;
    const std::string ret = spec.returns_status ? "Status" : "void";
    const char* banner = spec.residuals ? "residuals of the measured state" : program_banner(spec.direction);
    printers.emplace_back(*f.derivation, f.program, banner);
    const auto first_out = spec.args.end() - spec.n_outputs;
    const std::vector<std::string> inputs(spec.args.begin(), first_out);
    std::vector<OutputArray> outs;
    std::vector<std::string> labels;
    for (auto a = first_out; a != spec.args.end(); ++a) {
      const std::vector<std::string> l = output_labels(*f.derivation, *a, f.base.get());
      labels.insert(labels.end(), l.begin(), l.end());
      outs.push_back({*a, array_size(*a), static_cast<int>(l.size())});
    }
    std::string body;
    if (spec.composite) {
      body = from_joints_body(from_joints_shape(*f.derivation, o.bake));
    } else if (f.program.outputs.empty() && f.program.lu.n == 0) {
      for (const auto& a : spec.args) body += "  (void)" + a + ";\n";
    } else {
      body = printers.back().body(outs, labels, inputs);
    }
    if (spec.returns_status && !spec.composite) body += "  return Status::ok;\n";
    if (spec.internal) {
      // a step of a composite: internal linkage, no declaration, no C ABI
      definitions += "\n" + signature("static " + ret + " " + spec.name, declared_args(spec, false), " noexcept {") +
                     "\n" + body + "}\n";
      continue;
    }
    if (spec.composite) {
      // with the number of Newton iterations it took, and without
      std::vector<std::string> counted = declared_args(spec, false);
      counted.push_back("int& iterations");
      declarations += from_joints_constants() + spec.doc +
                      signature(ret + " " + spec.name, declared_args(spec, false), " noexcept;") + "\n" +
                      "// The same, with the number of Newton iterations it took.\n" +
                      signature(ret + " " + spec.name, counted, " noexcept;") + "\n\n";
      std::string call = spec.name + "(";
      for (const auto& a : spec.args) call += a + ", ";
      definitions += "\n" + signature(ret + " " + spec.name, counted, " noexcept {") + "\n" + body + "}\n";
      definitions += "\n" + signature(ret + " " + spec.name, declared_args(spec, false), " noexcept {") +
                     "\n  int iterations = 0;\n  return " + call + "iterations);\n}\n";
    } else {
      if (spec.direction == Direction::dynamic_parameters) declarations += identification_constants(functions, *f.derivation);
      declarations += spec.doc + signature(ret + " " + spec.name, declared_args(spec, false), " noexcept;") + "\n\n";
      definitions += "\n" + signature(ret + " " + spec.name, declared_args(spec, false), " noexcept {") + "\n" +
                     body + "}\n";
    }
    const std::string c_name = "kedyn_" + o.name + "_" + spec.name;
    const std::string c_ret = spec.returns_status ? "int" : "void";
    prototypes += signature(c_ret + " " + c_name, declared_args(spec, true), " KEDYN_" + upper(o.name) + "_NOEXCEPT;") +
                  "\n";
    std::string call = ns + spec.name + "(";
    for (size_t i = 0; i < spec.args.size(); ++i) call += (i ? ", " : "") + spec.args[i];
    call += ")";
    c_abi += "\n" + signature("extern \"C\" " + c_ret + " " + c_name, declared_args(spec, true), " noexcept {") +
             "\n  " + ns + "Params p;\n" + params_from_array +
             (spec.returns_status ? "  return static_cast<int>(" + call + ");\n" : "  " + call + ";\n") + "}\n";
  }

  // Prepared parameters: Prepared, prepare() and the prepared overloads, after everything else.
  std::string hpp_includes, prepared_helper;
  if (!prepared.empty()) {
    hpp_includes = "\n#include <cmath>";  // NAN
    const std::vector<std::string>& members = prepared.members;
    declarations += fmt::format(
        "// Prepared parameters (docs/kernel-api.md): prepare(p) computes once every\n"
        "// parameter-only subexpression of idm and fdm (and copies the parameters they\n"
        "// read bare); the overloads taking a Prepared read them instead of recomputing\n"
        "// them on every call, with the same statuses and results, bit for bit. The\n"
        "// finite check reads param_sum_idm, the sum of the parameters idm reads (the\n"
        "// fdm's too, or param_sum_fdm when it reads others): a non-finite parameter\n"
        "// still gives invalid_input. A Prepared not filled by prepare() holds NaN, so\n"
        "// those functions return invalid_input.\n"
        "// C ABI: n_prepared doubles in member order.\n"
        "struct Prepared {{\n");
    for (const auto& m : members) declarations += "  double " + m + " = NAN;\n";
    declarations += fmt::format("}};\ninline constexpr int n_prepared = {};\n\n", members.size());
    declarations += "Prepared prepare(const Params& p) noexcept;\n\n";
    printers.emplace_back(d, prepared.prepare, "parameter-only subexpressions of idm and fdm");
    definitions += "\nPrepared prepare(const Params& p) noexcept {\n  Prepared pr;\n" +
                   printers.back().body({{"pr", "", -1}}, members, {"p"}) + "  return pr;\n}\n";
    const std::string c_prepare = "kedyn_" + o.name + "_prepare";
    prototypes += fmt::format(
        "/* Prepared parameters: kedyn_{0}_prepare fills prepared[KEDYN_{1}_N_PREPARED]\n"
        " * from params (NULL: the defaults) once; the _prepared functions take it in\n"
        " * place of params (NULL: the defaults' prepared values). */\n",
        o.name, upper(o.name));
    prototypes += signature("void " + c_prepare, {"const double* params", "double* prepared"},
                            " KEDYN_" + upper(o.name) + "_NOEXCEPT;") + "\n";
    c_abi += "\n" + signature("extern \"C\" void " + c_prepare, {"const double* params", "double* prepared"}, " noexcept {") +
             "\n  " + ns + "Params p;\n" + params_from_array + "  const " + ns + "Prepared pr = " + ns + "prepare(p);\n";
    prepared_helper = "// The C ABI's prepared array as a Prepared (NULL: prepare() of the defaults).\n"
                      "inline Prepared kd_prepared(const double* a) noexcept {\n"
                      "  if (a == nullptr) return prepare(Params{});\n  Prepared pr;\n";
    for (size_t k = 0; k < members.size(); ++k) {
      c_abi += fmt::format("  prepared[{}] = pr.{};\n", k, members[k]);
      prepared_helper += fmt::format("  pr.{} = a[{}];\n", members[k], k);
    }
    if (members.empty()) c_abi += "  (void)pr;\n  (void)prepared;\n";
    if (members.empty()) prepared_helper += "  (void)a;\n";
    c_abi += "}\n";
    prepared_helper += "  return pr;\n}\n";
    for (const PreparedFunction& pf : prepared.functions) {
      const KernelFunction& f = functions[pf.function];
      const KernelFunctionSpec& spec = *f.spec;
      printers.emplace_back(*f.derivation, pf.program, nullptr, &members);
      const auto first_out = spec.args.end() - spec.n_outputs;
      std::vector<std::string> inputs(spec.args.begin(), first_out);
      for (auto& a : inputs)
        if (a == "p") a = "pr";
      std::vector<OutputArray> outs;
      std::vector<std::string> labels;
      for (auto a = first_out; a != spec.args.end(); ++a) {
        const std::vector<std::string> l = output_labels(*f.derivation, *a, f.base.get());
        labels.insert(labels.end(), l.begin(), l.end());
        outs.push_back({*a, array_size(*a), static_cast<int>(l.size())});
      }
      declarations += "// " + spec.name + " with prepared parameters.\n" +
                      signature("Status " + spec.name, prepared_args(spec, false), " noexcept;") + "\n\n";
      definitions += "\n" + signature("Status " + spec.name, prepared_args(spec, false), " noexcept {") + "\n" +
                     printers.back().body(outs, labels, inputs) + "  return Status::ok;\n}\n";
      const std::string c_name = "kedyn_" + o.name + "_" + spec.name + "_prepared";
      prototypes += signature("int " + c_name, prepared_args(spec, true), " KEDYN_" + upper(o.name) + "_NOEXCEPT;") + "\n";
      std::string call = ns + spec.name + "(";
      for (size_t i = 0; i < spec.args.size(); ++i) call += (i ? ", " : "") + (spec.args[i] == "p" ? std::string("pr") : spec.args[i]);
      c_abi += "\n" + signature("extern \"C\" int " + c_name, prepared_args(spec, true), " noexcept {") + "\n  const " +
               ns + "Prepared pr = " + ns + "kd_prepared(prepared);\n  return static_cast<int>(" + call + "));\n}\n";
    }
  }

  auto any_uses = [&](Op op) {
    return std::any_of(printers.begin(), printers.end(), [op](const Printer& pr) { return pr.uses(op); });
  };
  const bool composite = std::any_of(functions.begin(), functions.end(),
                                     [](const KernelFunction& f) { return f.spec->composite; });
  const bool lu = composite || std::any_of(functions.begin(), functions.end(),
                                           [](const KernelFunction& f) { return f.program.lu.n > 0; });
  std::string helpers;
  if (any_uses(Op::sign))
    helpers += "// sign(v) with sign(0) = 0, for Coulomb friction.\n"
               "inline double kd_sign(double v) noexcept { return static_cast<double>((v > 0.0) - (v < 0.0)); }\n";
  if (any_uses(Op::safe_div))
    helpers += "// a / b, or 0 when b = 0 (direction of a vector Coulomb torque at rest).\n"
               "inline double kd_safe_div(double a, double b) noexcept { return b != 0.0 ? a / b : 0.0; }\n";
  if (lu) helpers += lu_solve_source(platform_singular_threshold);
  // the several-column solve only where a function solves for more than one column
  if (std::any_of(functions.begin(), functions.end(), [](const KernelFunction& f) { return f.program.lu.m > 1; }))
    helpers += lu_solve_columns_source(platform_singular_threshold);
  helpers += "// A non-ok status writes zeros, never NaN or Inf.\n"
             "inline Status kd_fail(double* out, int n, Status status) noexcept {\n"
             "  for (int k = 0; k < n; ++k) out[k] = 0.0;\n"
             "  return status;\n"
             "}\n";
  if (composite) helpers += from_joints_helpers(static_cast<int>(m.legs.size()));
  helpers += prepared_helper;
  const bool cmath = any_uses(Op::sqrt) || lu;
  const std::string includes = cmath ? "\n#include <cmath>\n" : "";

  // Layout: C++ constants and C macros.
  const std::string NAME = upper(o.name);
  std::string layout, state_offsets, rate_offsets;
  for (const auto& e : d.layout.state()) {
    layout += fmt::format("inline constexpr int {} = {};  // size {}\n", identifier_of(e.name), e.offset, e.size);
    state_offsets += fmt::format("#define KEDYN_{}_S_{} {} /* size {} */\n", NAME, upper(identifier_of(e.name)),
                                 e.offset, e.size);
  }
  for (const auto& e : d.layout.rates()) {
    layout += fmt::format("inline constexpr int {} = {};  // size {}\n", identifier_of(e.name), e.offset, e.size);
    rate_offsets += fmt::format("#define KEDYN_{}_SD_{} {} /* size {} */\n", NAME, upper(identifier_of(e.name)),
                                e.offset, e.size);
  }
  std::vector<std::string> actuator_names, xdd_names, wrench_names, dof_names;
  for (const auto& a : d.layout.actuators()) actuator_names.push_back(a.name);
  for (int i = 0; i < d.layout.n_xdd(); ++i) xdd_names.push_back(d.layout.xdd_name(i));
  for (int i = 0; i < d.layout.n_wrench(); ++i) wrench_names.push_back(d.layout.wrench_name(i));
  for (int r : d.rows) dof_names.push_back(twist_name(m, r));
  std::vector<std::string> pose_names, twist_names, accel_names;
  for (const auto& in : d.layout.inputs()) {
    if (in.array == InputArray::pose) pose_names.push_back(in.local);
    if (in.array == InputArray::twist) twist_names.push_back(in.local);
    if (in.array == InputArray::accel) accel_names.push_back(in.local);
  }
  std::string residual_list;
  for (size_t i = 0; i < d.residual_names.size(); ++i)
    residual_list += fmt::format("//   [{}] {}\n", i, d.residual_names[i]);
  const std::vector<std::pair<std::string, size_t>> sizes = {
      {"N_STATE", d.layout.n_state()},          {"N_RATE", d.layout.n_rate()},
      {"N_ACTUATORS", actuator_names.size()},   {"N_PARAMS", n_params},
      {"N_RESIDUALS", d.residuals.size()},      {"N_XDD", xdd_names.size()},
      {"N_WRENCH", wrench_names.size()},        {"N_DOF", dof_names.size()},
      {"N_POSE", pose_names.size()},            {"N_TWIST", twist_names.size()},
      {"N_JOINTS", actuator_names.size()}};
  std::string size_macros;
  for (const auto& [what, n] : sizes) size_macros += fmt::format("#define KEDYN_{}_{} {}\n", NAME, what, n);
  if (!prepared.empty()) size_macros += fmt::format("#define KEDYN_{}_N_PREPARED {}\n", NAME, prepared.members.size());
  for (const auto& f : functions) {
    if (f.spec->direction == Direction::dynamic_parameters)
      size_macros += fmt::format("#define KEDYN_{}_N_DYNAMIC {}\n", NAME, f.derivation->pi->list.size());
    if (f.base) size_macros += fmt::format("#define KEDYN_{}_N_BASE {}\n", NAME, f.base->list.size());
  }

  const std::string description = m.description.empty() ? m.robot : m.description;
  EmittedKernel k;
  k.header = fmt::format(
      fmt::runtime(templates::kernel_hpp_in), fmt::arg("generator", generator_version()),
      fmt::arg("source", o.source), fmt::arg("options", generate_command_options(o)), fmt::arg("robot", m.robot),
      fmt::arg("description", description), fmt::arg("name", o.name), fmt::arg("n_state", d.layout.n_state()),
      fmt::arg("n_rate", d.layout.n_rate()), fmt::arg("n_actuators", actuator_names.size()),
      fmt::arg("n_params", n_params), fmt::arg("layout", layout), fmt::arg("actuator_list", comma_list(actuator_names)),
      fmt::arg("params", params), fmt::arg("leg_threshold", cpp_double(leg_singular_threshold)),
      fmt::arg("platform_threshold", cpp_double(platform_singular_threshold)),
      fmt::arg("n_residuals", d.residuals.size()), fmt::arg("residual_list", residual_list),
      fmt::arg("n_xdd", xdd_names.size()), fmt::arg("xdd_list", comma_list(xdd_names)),
      fmt::arg("n_wrench", wrench_names.size()), fmt::arg("wrench_list", comma_list(wrench_names)),
      fmt::arg("n_dof", dof_names.size()), fmt::arg("dof_list", comma_list(dof_names)),
      fmt::arg("n_pose", pose_names.size()), fmt::arg("pose_list", comma_list(pose_names)),
      fmt::arg("n_twist", twist_names.size()), fmt::arg("twist_list", comma_list(twist_names)),
      fmt::arg("accel_list", comma_list(accel_names)), fmt::arg("declarations", declarations),
      fmt::arg("hpp_includes", hpp_includes));
  k.source = fmt::format(fmt::runtime(templates::kernel_cpp_in), fmt::arg("generator", generator_version()),
                         fmt::arg("source", o.source), fmt::arg("name", o.name), fmt::arg("includes", includes),
                         fmt::arg("helpers", helpers), fmt::arg("definitions", definitions), fmt::arg("c_abi", c_abi));
  k.c_header = fmt::format(fmt::runtime(templates::kernel_h_in), fmt::arg("generator", generator_version()),
                           fmt::arg("source", o.source), fmt::arg("name", o.name), fmt::arg("NAME", NAME),
                           fmt::arg("robot", m.robot), fmt::arg("description", description),
                           fmt::arg("sizes", size_macros), fmt::arg("state_offsets", state_offsets),
                           fmt::arg("rate_offsets", rate_offsets), fmt::arg("prototypes", prototypes));
  return k;
}

}  // namespace kedyn
