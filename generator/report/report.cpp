#include "report/report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "emit/from_joints_source.hpp"
#include "emit/templates.inc"

namespace kedyn {
namespace {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", c);
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string json_counts(const OpCount& c) {
  // cos and sin (from_joints' joint angles only) are function calls
  return fmt::format(R"({{"add": {}, "mul": {}, "div": {}, "sqrt": {}, "fn": {}, "cmp": {}}})", c.add, c.mul,
                     c.div, c.sqrt, c.fn + c.trig, c.cmp);
}

std::string json_layout(const std::vector<LayoutEntry>& entries) {
  std::string s = "[";
  for (size_t i = 0; i < entries.size(); ++i)
    s += fmt::format("{}\n    {{\"name\": {}, \"offset\": {}, \"size\": {}}}", i ? "," : "",
                     json_string(entries[i].name), entries[i].offset, entries[i].size);
  return s + (entries.empty() ? "]" : "\n  ]");
}

// The paper's Table 3 (vision-based column) for the five-bar.
constexpr int paper_add = 404, paper_mul = 656;

// "total", "arithmetic" and "stages" of an op report, the body of "ops".
std::string json_ops(const OpReport& ops) {
  std::string s = "    \"total\": " + json_counts(ops.total) + ",\n";
  s += fmt::format("    \"arithmetic\": {},\n", ops.total.arithmetic());
  s += "    \"stages\": {";
  for (int i = 0; i < n_stages; ++i)
    s += fmt::format("{}\n      {}: {}", i ? "," : "", json_string(stage_name(static_cast<Stage>(i))),
                     json_counts(ops.stages[i]));
  return s + "\n    }\n";
}

// The prepared functions' name in the report: idm_prepared, fdm_prepared.
std::string prepared_name(const std::vector<KernelFunction>& functions, const PreparedFunction& f) {
  return functions[f.function].spec->name + "_prepared";
}

// The regressor's parameters: pi with its defaults, beta as combinations of
// pi, and how clearly the columns were told apart (docs/identification.md).
const Derivation* regressor_derivation(const std::vector<KernelFunction>& functions) {
  for (const auto& f : functions)
    if (f.derivation->pi) return f.derivation;
  return nullptr;
}

std::string identification_json(const std::vector<KernelFunction>& functions) {
  const Derivation* d = regressor_derivation(functions);
  if (!d) return "";
  const auto& pi = d->pi->list;
  std::string s = "  \"dynamic_parameters\": [";
  for (size_t j = 0; j < pi.size(); ++j)
    s += fmt::format("{}\n    {{\"name\": {}, \"value\": {}}}", j ? "," : "", json_string(pi[j].name),
                     fmt::format("{}", pi[j].value));
  s += "\n  ],\n";
  const KernelFunction* f = base_function(functions);
  if (!f) return s;
  const BaseParameters& b = *f->base;
  s += "  \"base_parameters\": [";
  for (size_t i = 0; i < b.list.size(); ++i) {
    std::string combination;
    for (const auto& [j, c] : b.list[i].combination)
      combination += fmt::format("{}{}: {}", combination.empty() ? "" : ", ", json_string(pi[j].name), c);
    s += fmt::format("{}\n    {{\"name\": {}, \"combination\": {{{}}}}}", i ? "," : "", json_string(b.list[i].name),
                     combination);
  }
  s += "\n  ],\n";
  std::string none;
  for (size_t j : b.unidentifiable) none += (none.empty() ? "" : ", ") + json_string(pi[j].name);
  s += fmt::format("  \"unidentifiable\": [{}],\n", none);
  s += fmt::format(
      "  \"base_parameters_found\": {{\"states\": {}, \"seed\": {}, \"zero_column\": {}, \"dependence\": {}, "
      "\"smallest_kept\": {:.3g}, \"largest_regrouped\": {:.3g}}},\n",
      b.states, base_seed, base_zero_column, base_dependence, b.smallest_kept, b.largest_regrouped);
  return s;
}

std::string identification_markdown(const std::vector<KernelFunction>& functions) {
  const Derivation* d = regressor_derivation(functions);
  const KernelFunction* f = base_function(functions);
  if (!d || !f) return "";
  const auto& pi = d->pi->list;
  const BaseParameters& b = *f->base;
  std::string s = fmt::format(
      "\n## Identification\n\n{} dynamic parameters, {} base parameters (gamma = Yb beta; {} not identifiable).\n\n"
      "| base parameter | combination of the dynamic parameters |\n|---|---|\n",
      pi.size(), b.list.size(), b.unidentifiable.size());
  for (const auto& p : b.list) {
    std::string sum;
    for (const auto& [j, c] : p.combination)
      sum += (sum.empty() ? "" : c < 0 ? " - " : " + ") + (std::fabs(c) == 1 ? std::string() : fmt::format("{} ", std::fabs(c))) +
             pi[j].name;
    s += fmt::format("| {} | {} |\n", p.name, sum);
  }
  return s;
}

}  // namespace

std::string report_json(const std::vector<KernelFunction>& functions, const EmitOptions& o,
                        const PreparedKernel& prepared) {
  const Derivation& d = *functions.front().derivation;
  const OpReport& ops = functions.front().ops;
  const Model& m = d.model;
  std::string s = "{\n";
  s += fmt::format("  \"robot\": {},\n  \"generator\": {},\n", json_string(o.name), json_string(generator_version()));
  s += fmt::format("  \"source\": {},\n  \"baked\": {},\n", json_string(o.source), o.bake ? "true" : "false");
  s += "  \"state\": " + json_layout(d.layout.state()) + ",\n";
  s += "  \"rates\": " + json_layout(d.layout.rates()) + ",\n";
  s += "  \"params\": [";
  if (!o.bake)
    for (size_t i = 0; i < m.parameters.size(); ++i)
      s += fmt::format("{}\n    {{\"name\": {}, \"default\": {}}}", i ? "," : "", json_string(m.parameters[i].name),
                       fmt::format("{}", m.parameters[i].value));
  s += (o.bake || m.parameters.empty()) ? "],\n" : "\n  ],\n";
  s += "  \"actuators\": [";
  const auto& acts = d.layout.actuators();
  for (size_t i = 0; i < acts.size(); ++i)
    s += fmt::format("{}\n    {{\"name\": {}, \"element\": {}, \"mobility\": {}}}", i ? "," : "",
                     json_string(acts[i].name), json_string(acts[i].element), json_string(acts[i].mobility));
  s += "\n  ],\n";
  s += "  \"residuals\": [";
  for (size_t i = 0; i < d.residual_names.size(); ++i)
    s += fmt::format("{}{}", i ? ", " : "", json_string(d.residual_names[i]));
  s += "],\n";
  s += "  \"wrench\": [";
  for (int i = 0; i < d.layout.n_wrench(); ++i) s += (i ? ", " : "") + json_string(d.layout.wrench_name(i));
  s += "],\n  \"dof\": [";
  for (size_t i = 0; i < d.rows.size(); ++i) s += (i ? ", " : "") + json_string(twist_name(m, d.rows[i]));
  s += "],\n";
  s += fmt::format("  \"thresholds\": {{\"leg_singular\": {}, \"platform_singular\": {}}},\n",
                   leg_singular_threshold, platform_singular_threshold);
  s += identification_json(functions);
  s += "  \"ops\": {\n";
  s += "    \"total\": " + json_counts(ops.total) + ",\n";
  s += fmt::format("    \"arithmetic\": {},\n", ops.total.arithmetic());
  s += "    \"stages\": {";
  for (int i = 0; i < n_stages; ++i)
    s += fmt::format("{}\n      {}: {}", i ? "," : "", json_string(stage_name(static_cast<Stage>(i))),
                     json_counts(ops.stages[i]));
  s += "\n    }\n  },\n";
  // The prepared idm (docs/report.md, "ops_prepared"), same shape as "ops".
  for (const PreparedFunction& f : prepared.functions)
    if (f.function == 0) s += "  \"ops_prepared\": {\n" + json_ops(f.ops) + "  },\n";
  // The front ends under their own keys too (docs/report.md).
  for (size_t i = 1; i < functions.size(); ++i) {
    const KernelFunction& f = functions[i];
    if (f.spec->direction == Direction::from_pose)
      s += fmt::format("  \"ops_{}\": {},\n", f.spec->name, json_counts(f.ops.total));
    if (f.spec->composite)
      s += fmt::format("  \"ops_{}\": {{\"iterations\": {}, \"per_iteration\": {}, \"total\": {}, \"cos_sin\": {}}},\n",
                       f.spec->name, from_joints_max_iterations, json_counts(f.per_iteration),
                       json_counts(f.ops.total), f.ops.total.trig);
  }
  s += "  \"functions\": {";
  bool first = true;
  for (size_t i = 1; i < functions.size(); ++i) {
    if (functions[i].spec->internal) continue;
    s += fmt::format("{}\n    {}: {}", first ? "" : ",", json_string(functions[i].spec->name),
                     json_counts(functions[i].ops.total));
    first = false;
  }
  if (!prepared.empty()) {
    s += ",\n    \"prepare\": " + json_counts(prepared.prepare_ops.total);
    for (const PreparedFunction& f : prepared.functions)
      if (f.function != 0)
        s += fmt::format(",\n    {}: {}", json_string(prepared_name(functions, f)), json_counts(f.ops.total));
  }
  s += "\n  }\n}\n";
  return s;
}

std::string report_markdown(const std::vector<KernelFunction>& functions, const EmitOptions& o,
                            const PreparedKernel& prepared) {
  const Derivation& d = *functions.front().derivation;
  const OpReport& ops = functions.front().ops;
  const Model& m = d.model;
  std::string rows;
  auto row = [](const std::string& name, const OpCount& c) {
    return fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", name, c.add, c.mul, c.div, c.sqrt, c.fn + c.trig,
                       c.cmp);
  };
  for (int i = 0; i < n_stages; ++i) rows += row(stage_name(static_cast<Stage>(i)), ops.stages[i]);
  rows += row("**total**", ops.total);
  std::string function_rows;
  for (size_t i = 1; i < functions.size(); ++i) {
    const KernelFunction& f = functions[i];
    if (f.spec->internal) continue;
    function_rows += row(f.spec->composite ? fmt::format("{} (bound: {} iterations)", f.spec->name,
                                                         from_joints_max_iterations)
                                           : f.spec->name,
                         f.ops.total);
    if (f.spec->composite) function_rows += row(f.spec->name + ", one Newton iteration", f.per_iteration);
  }
  std::string prepared_note;
  if (!prepared.empty()) {
    function_rows += row("prepare (once per parameter set)", prepared.prepare_ops.total);
    for (const PreparedFunction& f : prepared.functions) function_rows += row(prepared_name(functions, f), f.ops.total);
    for (const PreparedFunction& f : prepared.functions)
      if (f.function == 0)
        prepared_note = fmt::format(
            "\n\nWith prepared parameters (prepare() once per parameter set, then idm(..., const Prepared&, ...)): "
            "**{}** arithmetic operations per call; prepare() costs {}.",
            f.ops.total.arithmetic(), prepared.prepare_ops.total.arithmetic());
  }
  std::string actuator_list;
  for (const auto& a : d.layout.actuators()) actuator_list += (actuator_list.empty() ? "" : ", ") + a.name;
  std::string paper;
  if (m.robot == "five_bar") {
    const OpCount& t = ops.total;
    paper = fmt::format(
        "\n## Against the paper (Table 3, five-bar)\n\n"
        "| operation | paper, encoders | paper, vision | kedyn |\n|---|---:|---:|---:|\n"
        "| addition | 484 | {} | {} |\n| multiplication | 778 | {} | {} |\n| division | - | - | {} |\n"
        "| square root | - | - | {} |\n| sine + cosine | 4 | 0 | 0 |\n| **arithmetic** | 1262 | {} | {} |\n\n"
        "kedyn needs {:.1f}x fewer arithmetic operations than the paper's vision-based count.\n",
        paper_add, t.add, paper_mul, t.mul, t.div, t.sqrt, paper_add + paper_mul, t.arithmetic(),
        static_cast<double>(paper_add + paper_mul) / std::max(1, t.arithmetic()));
  }
  std::string options_note = o.bake ? " with every parameter baked in (--bake)" : " with run-time parameters";
  return fmt::format(fmt::runtime(templates::report_md_in), fmt::arg("robot", o.name),
                     fmt::arg("generator", generator_version()), fmt::arg("source", o.source),
                     fmt::arg("options_note", options_note),
                     fmt::arg("description", m.description.empty() ? m.robot : m.description),
                     fmt::arg("n_state", d.layout.n_state()), fmt::arg("n_rate", d.layout.n_rate()),
                     fmt::arg("n_actuators", d.layout.actuators().size()),
                     fmt::arg("actuator_list", actuator_list),
                     fmt::arg("n_params", o.bake ? 0 : m.parameters.size()), fmt::arg("stage_rows", rows),
                     fmt::arg("arithmetic", ops.total.arithmetic()), fmt::arg("paper", paper),
                     fmt::arg("prepared_note", prepared_note),
                     fmt::arg("function_rows", function_rows),
                     fmt::arg("identification", identification_markdown(functions)));
}

}  // namespace kedyn
