#include "emit/emit_cpp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "emit/templates.inc"
#include "slp/lu_solve.hpp"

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

class Printer {
 public:
  // `banner`: one heading for the whole program instead of the stages'.
  Printer(const Derivation& d, const Slp& p, const char* banner = nullptr) : d_(d), p_(p), banner_(banner) {
    uses_.assign(p.nodes.size(), 0);
    for (const Node& n : p.nodes) {
      if (n.a >= 0) ++uses_[n.a];
      if (n.b >= 0) ++uses_[n.b];
    }
    for (int o : p.outputs) ++uses_[o];
    for (int o : p.lu.A) ++uses_[o];
    for (int o : p.lu.b) ++uses_[o];
    for (const auto& g : p.guards) ++uses_[g.lhs], ++uses_[g.rhs];
    name_.assign(p.nodes.size(), "");
    for (const auto& nv : p.names)
      if (name_[nv.node].empty() && p.nodes[nv.node].op != Op::input && p.nodes[nv.node].op != Op::constant)
        name_[nv.node] = nv.name;
    int t = 0;
    for (size_t i = 0; i < p.nodes.size(); ++i) {
      const Node& n = p.nodes[i];
      if (n.op == Op::input) {
        const Input& in = d.layout.inputs()[n.input];
        name_[i] = in.array == InputArray::param ? "p." + in.local : in.local;
      } else if (n.op != Op::constant && name_[i].empty() && uses_[i] > 1) {
        name_[i] = fmt::format("t{}", t++);
      }
    }
  }

  // The function body; `out_array` receives the outputs (gamma, residual,
  // xdd, sdd), `n_out` names their count; `params` are the function's
  // array parameters, each cast to void when the body does not read it.
  std::string body(const std::string& out_array, const std::string& n_out, const std::vector<std::string>& labels,
                   const std::vector<std::string>& params) {
    std::string out;
    std::map<std::string, bool> used;
    // Inputs as named locals, in layout order.
    for (size_t i = 0; i < p_.nodes.size(); ++i) {
      const Node& n = p_.nodes[i];
      if (n.op != Op::input) continue;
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

    int stage = -1;
    size_t g = 0;
    for (size_t i = 0; i <= p_.nodes.size(); ++i) {
      if (p_.lu.fast() && p_.lu.check_before == static_cast<int>(i)) out += fallback(out_array, n_out);
      for (; g < p_.guards.size() && p_.guards[g].before_node == static_cast<int>(i); ++g) {
        const GuardStmt& gs = p_.guards[g];
        // !(a >= b) rather than a < b: a NaN input fails the check too
        out += fmt::format("  if (!({} >= {})) return kd_fail({}, {}, Status::{});  // {}\n", expr(gs.lhs, 2),
                           expr(gs.rhs, 2), out_array, n_out, gs.status == 1 ? "leg_singular" : "platform_singular",
                           gs.description);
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
      out += pivoted_lu(out_array, n_out, "  ");
    }
    if (!p_.outputs.empty()) out += "  // --- outputs ---\n";
    for (size_t k = 0; k < p_.outputs.size(); ++k)
      out += fmt::format("  {}[{}] = {};  // {}\n", out_array, k, expr(p_.outputs[k], 0), labels[k]);
    return out;
  }

  // The pivoted LU of A and b, writing out_array.
  std::string pivoted_lu(const std::string& out_array, const std::string& n_out, const std::string& indent) const {
    const int n = p_.lu.n;
    std::string out = fmt::format("{}double A[{}][{}] = {{\n", indent, n, n);
    for (int r = 0; r < n; ++r) {
      std::string row;
      for (int c = 0; c < n; ++c) row += (c ? ", " : "") + expr(p_.lu.A[r * n + c], 0);
      out += indent + "    {" + row + "},\n";
    }
    out += indent + "};\n";
    std::string rhs;
    for (int r = 0; r < n; ++r) rhs += (r ? ", " : "") + expr(p_.lu.b[r], 0);
    out += fmt::format("{}double b[{}] = {{{}}};\n", indent, n, rhs);
    out += fmt::format("{0}if (!kd_lu_solve(A, b, {1})) return kd_fail({1}, {2}, Status::platform_singular);\n", indent,
                       out_array, n_out);
    return out;
  }

  // The fast path's check: every multiplier of the fixed row order bounded,
  // else the pivoted LU (a NaN fails the check too).
  std::string fallback(const std::string& out_array, const std::string& n_out) const {
    std::string cond;
    for (size_t k = 0; k < p_.lu.multipliers.size(); ++k)
      cond += fmt::format("{}(std::fabs({}) <= {})", k ? (k % 4 ? " & " : " &\n        ") : "",
                          expr(p_.lu.multipliers[k], 0), cpp_double(lu_multiplier_bound));
    std::string out = fmt::format(
        "  // --- the row order fixed at generation time is good here unless a multiplier exceeds {}:\n"
        "  //     then LU with partial pivoting ---\n",
        cpp_double(lu_multiplier_bound));
    out += "  if (!(" + cond + ")) {\n";
    out += pivoted_lu(out_array, n_out, "    ");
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
        return d_.direction == Direction::inverse ? "kinematics: element velocities and accelerations (eq. 11-15, 27-33)"
                                                  : "kinematics: element velocities (eq. 11-15)";
      case Stage::constraints: return "motion constraints by projection on x_n (eq. 37-46)";
      case Stage::forces: return "forces: gravity, inertia, actuators, friction (Table 2, eq. 16-21)";
      case Stage::dynamic_coordinates:
        return forward() ? "dynamic coordinates and constraints, M xdd + b(Gamma) = 0 (eq. 52-58)"
                         : "dynamic coordinates and constraints, A Gamma + b = 0 (eq. 52-58)";
      case Stage::solve: return forward() ? "solve xdd = -M^-1 b" : "solve Gamma = -A^+ b (eq. 59)";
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
    }
    return "";
  }

  const Derivation& d_;
  const Slp& p_;
  const char* banner_;
  std::vector<int> uses_;
  std::vector<std::string> name_;
  std::vector<std::pair<int, std::string>> inputs_;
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

EmittedKernel emit_cpp(const KernelPrograms& k_in, const EmitOptions& o) {
  const Derivation& d = k_in.inverse;
  const Model& m = d.model;
  const Slp& p = k_in.idm;
  const Slp& residuals = k_in.check_state;
  Printer printer(d, p);
  std::vector<std::string> actuator_names;
  for (const auto& a : d.layout.actuators()) actuator_names.push_back(a.name);
  const std::string body = printer.body("gamma", "n_actuators", actuator_names, {"s", "sd", "sdd", "p"});
  Printer residual_printer(d, residuals, "residuals of the measured state");
  const std::string residual_body =
      residuals.outputs.empty() ? "  (void)s;\n  (void)sd;\n  (void)p;\n  (void)residual;\n"
                                : residual_printer.body("residual", "n_residuals", d.residual_names, {"s", "sd", "p"});
  std::string residual_list;
  for (size_t i = 0; i < d.residual_names.size(); ++i)
    residual_list += fmt::format("//   [{}] {}\n", i, d.residual_names[i]);

  std::vector<std::string> xdd_names, xdd_labels;
  for (int i = 0; i < d.layout.n_xdd(); ++i) {
    xdd_names.push_back(d.layout.xdd_name(i));
    xdd_labels.push_back("platform " + d.layout.xdd_name(i));
  }
  Printer fdm_printer(k_in.forward, k_in.fdm);
  const std::string fdm_body = fdm_printer.body("xdd", "n_xdd", xdd_labels, {"s", "sd", "gamma", "p"});
  std::vector<std::string> rate_labels;
  for (const auto& e : d.layout.rates()) {
    // p1.x_dot -> p1.x_ddot, platform.v -> platform.a, platform.omega -> platform.alpha
    const std::string acc = e.name == "platform.v"       ? "platform.a"
                            : e.name == "platform.omega" ? "platform.alpha"
                                                         : e.name.substr(0, e.name.size() - 4) + "_ddot";
    for (int c = 0; c < e.size; ++c) rate_labels.push_back(e.size == 1 ? acc : fmt::format("{}[{}]", acc, c));
  }
  Printer acc_printer(k_in.accelerations, k_in.element_accelerations);
  const std::string acc_body = acc_printer.body("sdd", "n_rate", rate_labels, {"s", "sd", "xdd", "p"});
  std::string xdd_list;
  for (const auto& n : xdd_names) xdd_list += (xdd_list.empty() ? "" : ", ") + n;

  std::string layout;
  for (const auto& e : d.layout.state())
    layout += fmt::format("inline constexpr int {} = {};  // size {}\n", identifier_of(e.name), e.offset, e.size);
  for (const auto& e : d.layout.rates())
    layout += fmt::format("inline constexpr int {} = {};  // size {}\n", identifier_of(e.name), e.offset, e.size);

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

  std::string actuator_list;
  for (const auto& a : d.layout.actuators()) actuator_list += (actuator_list.empty() ? "" : ", ") + a.name;

  const std::vector<const Printer*> printers{&printer, &residual_printer, &fdm_printer, &acc_printer};
  auto any_uses = [&](Op op) {
    return std::any_of(printers.begin(), printers.end(), [op](const Printer* pr) { return pr->uses(op); });
  };
  const bool lu = p.lu.n > 0 || k_in.fdm.lu.n > 0;  // the pivoted LU (fast path's fallback or the solve)
  std::string helpers;
  if (any_uses(Op::sign))
    helpers += "// sign(v) with sign(0) = 0, for Coulomb friction.\n"
               "inline double kd_sign(double v) noexcept { return static_cast<double>((v > 0.0) - (v < 0.0)); }\n";
  if (any_uses(Op::safe_div))
    helpers += "// a / b, or 0 when b = 0 (direction of a vector Coulomb torque at rest).\n"
               "inline double kd_safe_div(double a, double b) noexcept { return b != 0.0 ? a / b : 0.0; }\n";
  if (lu) helpers += lu_solve_source(platform_singular_threshold);
  helpers += "// A non-ok status writes zeros, never NaN or Inf.\n"
             "inline Status kd_fail(double* out, int n, Status status) noexcept {\n"
             "  for (int k = 0; k < n; ++k) out[k] = 0.0;\n"
             "  return status;\n"
             "}\n";
  const bool cmath = any_uses(Op::sqrt) || lu;
  const std::string includes = cmath ? "\n#include <cmath>\n" : "";
  const std::string c_indent(std::string("extern \"C\" int kedyn_" + o.name + "_idm(").size(), ' ');
  const std::string c_indent_acc(std::string("extern \"C\" int kedyn_" + o.name + "_accelerations(").size(), ' ');

  EmittedKernel k;
  k.header = fmt::format(
      fmt::runtime(templates::kernel_hpp_in), fmt::arg("generator", generator_version()),
      fmt::arg("source", o.source), fmt::arg("options", generate_command_options(o)), fmt::arg("robot", m.robot),
      fmt::arg("description", m.description.empty() ? m.robot : m.description), fmt::arg("name", o.name),
      fmt::arg("n_state", d.layout.n_state()), fmt::arg("n_rate", d.layout.n_rate()),
      fmt::arg("n_actuators", d.layout.actuators().size()), fmt::arg("n_params", n_params),
      fmt::arg("layout", layout), fmt::arg("actuator_list", actuator_list), fmt::arg("params", params),
      fmt::arg("leg_threshold", cpp_double(leg_singular_threshold)),
      fmt::arg("platform_threshold", cpp_double(platform_singular_threshold)), fmt::arg("c_indent", c_indent),
      fmt::arg("n_residuals", d.residuals.size()), fmt::arg("residual_list", residual_list),
      fmt::arg("n_xdd", d.layout.n_xdd()), fmt::arg("xdd_list", xdd_list), fmt::arg("c_indent_acc", c_indent_acc));
  k.source = fmt::format(fmt::runtime(templates::kernel_cpp_in), fmt::arg("generator", generator_version()),
                         fmt::arg("source", o.source), fmt::arg("name", o.name), fmt::arg("includes", includes),
                         fmt::arg("helpers", helpers), fmt::arg("body", body),
                         fmt::arg("residual_body", residual_body), fmt::arg("fdm_body", fdm_body),
                         fmt::arg("acc_body", acc_body), fmt::arg("params_from_array", params_from_array),
                         fmt::arg("c_indent", c_indent), fmt::arg("c_indent_acc", c_indent_acc));
  return k;
}

}  // namespace kedyn
