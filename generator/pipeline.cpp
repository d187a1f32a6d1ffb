#include "pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "emit/from_joints_source.hpp"
#include "model/error.hpp"
#include "opt/dead_code.hpp"
#include "opt/hoist_parameters.hpp"
#include "opt/reassociate.hpp"
#include "opt/select_columns.hpp"
#include "opt/static_pivot_lu.hpp"
#include "report/report.hpp"
#include "slp/lower.hpp"

namespace kedyn {

namespace {

// The functions with a prepared overload (parameter-only values are free there).
constexpr const char* prepared_functions[] = {"idm", "fdm", "idm_wrench", "fdm_wrench", "accelerations"};
bool has_prepared_overload(const KernelFunctionSpec& spec) {
  return std::find(std::begin(prepared_functions), std::end(prepared_functions), spec.name) !=
         std::end(prepared_functions);
}

// Dead-code elimination, reassociation (with CSE on), the LU's fast path,
// and a finite check of every constant.
Slp optimise(const Derivation& d, Slp p, bool reassociation, bool parameters_free) {
  const Model& model = d.model;
  auto tidy = [&](Slp q) {
    q = eliminate_dead_code(q);
    return reassociation ? eliminate_dead_code(reassociate(q, d.layout, parameters_free)) : q;
  };
  p = tidy(std::move(p));
  if (p.lu.n > 0) p = tidy(add_static_pivot_lu(p, home_pivot_order(d, p), platform_singular_threshold));
  for (const Node& n : p.nodes)
    if (n.op == Op::constant && !std::isfinite(n.value))
      throw RobotFileError(model.file, model.robot_pos, "a constant of the model overflows a double");
  return p;
}

// The derivation a function is lowered from, derived once per (direction, options).
const Derivation& derivation_for(Generated& g, const Model& model, const KernelFunctionSpec& spec) {
  for (const auto& d : g.derivations)
    if (d->direction == spec.direction && d->options == spec.options) return *d;
  try {
    g.derivations.push_back(derive(model, spec.direction, spec.options));
  } catch (const GiNaC::pole_error& e) {
    // a leg whose kappa is zero at every configuration (a structural leg singularity)
    throw RobotFileError(model.file, model.robot_pos,
                         std::string("the model divides by zero at every configuration (") + e.what() +
                             "): a leg is singular by construction");
  }
  return *g.derivations.back();
}

// Whether generate() derives the function (GenerateOptions::only).
bool wanted(const GenerateOptions& o, const KernelFunctionSpec& spec) {
  if (o.only.empty()) return true;
  auto named = [&](const std::string& n) { return std::find(o.only.begin(), o.only.end(), n) != o.only.end(); };
  if (spec.name == "idm" || named(spec.name)) return true;  // idm: the layout, the home check
  if (!spec.group.empty() && named(spec.group)) return true;
  return (spec.name == "regressor" || spec.name == "from_pose") && named("regressor_base");
}

}  // namespace

const KernelFunction& Generated::function(const std::string& name) const {
  for (const auto& f : functions)
    if (f.spec->name == name) return f;
  throw std::logic_error("no kernel function " + name);
}

Generated generate(const Model& model, const GenerateOptions& options, const std::string& source) {
  Generated g;
  const LowerOptions lower_options{options.cse, options.bake};
  std::vector<std::string> omitted_groups;
  auto omitted = [&](const std::string& group) {
    return !group.empty() && std::find(omitted_groups.begin(), omitted_groups.end(), group) != omitted_groups.end();
  };
  for (const KernelFunctionSpec& spec : kernel_function_specs()) {
    if (omitted(spec.group) || !wanted(options, spec)) continue;
    const Derivation* d = nullptr;
    try {
      d = &derivation_for(g, model, spec);
    } catch (const FrontEndUnavailable& e) {
      // the group's functions come and go together
      omitted_groups.push_back(spec.group);
      g.omitted.push_back(spec.group + ": " + e.what());
      auto first = std::remove_if(g.functions.begin(), g.functions.end(),
                                  [&](const KernelFunction& f) { return f.spec->group == spec.group; });
      g.functions.erase(first, g.functions.end());
      continue;
    }
    if (spec.base_columns) {
      // regressor_base: the regressor's kept columns (numeric/base_parameters)
      const KernelFunction& full = g.function("regressor");
      std::shared_ptr<const BaseParameters> base;
      try {
        base = std::make_shared<BaseParameters>(base_parameters(*d, full.program, g.function("from_pose").program));
      } catch (const FrontEndUnavailable& e) {
        g.omitted.push_back(spec.group + ": " + e.what());
        continue;
      }
      // (already optimised: the LU's fast path, if any, carries over)
      Slp program = select_columns(full.program, d->layout.actuators().size(), d->pi->list.size(), base->columns());
      program.finite_inputs = true;
      const OpReport ops = count_ops(program);
      g.functions.push_back({&spec, d, std::move(program), ops, {}, base});
      continue;
    }
    if (spec.composite) {
      // from_joints: its steps, already in g.functions, make up its count
      std::vector<OpCount> steps;
      for (const auto& f : g.functions)
        if (f.spec->internal && f.spec->group == spec.group) steps.push_back(f.ops.total);
      const FromJointsOps ops = from_joints_ops(from_joints_shape(*d, options.bake), steps);
      KernelFunction f{&spec, d, Slp{}, {}, ops.per_iteration, nullptr};
      f.ops.total = ops.total;
      g.functions.push_back(std::move(f));
      continue;
    }
    Slp program = optimise(*d, spec.residuals ? lower_state_residuals(*d, lower_options) : lower(*d, lower_options),
                           options.cse, !options.bake && has_prepared_overload(spec));
    // A NaN or an infinity among the inputs never leaves a function that has a status to say so
    // (internal steps: their caller checks its inputs).
    program.finite_inputs = spec.returns_status && !spec.internal;
    const OpReport ops = count_ops(program);
    g.functions.push_back({&spec, d, std::move(program), ops, {}, nullptr});
  }
  g.derivation = g.derivations.front().get();
  g.emit = {options.name.empty() ? model.robot : options.name, source, options.bake, options.cse};
  if (!options.only.empty()) return g;
  // Prepared parameters for the functions of a control loop; a baked kernel
  // has no parameters to prepare. (The regressors' parameter-only terms are
  // 0.3 % of their operations: a prepared copy would double the kernel's
  // largest functions for nothing.)
  if (!options.bake) {
    std::vector<size_t> prepared;
    for (const char* name : prepared_functions)
      for (size_t i = 0; i < g.functions.size(); ++i)
        if (g.functions[i].spec->name == name) prepared.push_back(i);
    g.prepared = hoist_parameters(g.derivation->layout, g.functions, prepared);
  }
  g.kernel = emit_cpp(g.functions, g.emit, g.prepared);
  g.report_json = report_json(g.functions, g.emit, g.prepared);
  g.report_md = report_markdown(g.functions, g.emit, g.prepared);
  return g;
}

}  // namespace kedyn
