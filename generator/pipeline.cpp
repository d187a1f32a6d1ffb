#include "pipeline.hpp"

#include <cmath>

#include "model/error.hpp"
#include "opt/dead_code.hpp"
#include "opt/static_pivot_lu.hpp"
#include "report/report.hpp"
#include "slp/lower.hpp"

namespace kedyn {

namespace {

// Dead-code elimination, the LU's fast path, and a finite check of every constant.
Slp optimise(const Derivation& d, Slp p) {
  const Model& model = d.model;
  p = eliminate_dead_code(p);
  if (p.lu.n > 0) p = eliminate_dead_code(add_static_pivot_lu(p, home_pivot_order(d, p), platform_singular_threshold));
  for (const Node& n : p.nodes)
    if (n.op == Op::constant && !std::isfinite(n.value))
      throw RobotFileError(model.file, model.robot_pos, "a constant of the model overflows a double");
  return p;
}

}  // namespace

Generated generate(const Model& model, const GenerateOptions& options, const std::string& source) {
  Generated g;
  try {
    g.derivation = derive(model);
    g.forward = derive(model, Direction::forward);
    g.accelerations = derive(model, Direction::accelerations);
  } catch (const GiNaC::pole_error& e) {
    // e.g. a slider along the plane normal: kappa is zero at every configuration
    throw RobotFileError(model.file, model.robot_pos,
                         std::string("the model divides by zero at every configuration (") + e.what() +
                             "): a leg is singular by construction");
  }
  const LowerOptions lower_options{options.cse, options.bake};
  g.program = optimise(*g.derivation, lower(*g.derivation, lower_options));
  g.residual_program = optimise(*g.derivation, lower_state_residuals(*g.derivation, lower_options));
  g.fdm_program = optimise(*g.forward, lower(*g.forward, lower_options));
  g.accelerations_program = optimise(*g.accelerations, lower(*g.accelerations, lower_options));
  g.ops = count_ops(g.program);
  g.function_ops = {{"fdm", count_ops(g.fdm_program).total},
                    {"accelerations", count_ops(g.accelerations_program).total},
                    {"check_state", count_ops(g.residual_program).total}};
  g.emit = {options.name.empty() ? model.robot : options.name, source, options.bake, options.cse};
  g.kernel = emit_cpp({*g.derivation, g.program, g.residual_program, *g.forward, g.fdm_program, *g.accelerations,
                       g.accelerations_program},
                      g.emit);
  g.report_json = report_json(*g.derivation, g.ops, g.function_ops, g.emit);
  g.report_md = report_markdown(*g.derivation, g.ops, g.function_ops, g.emit);
  return g;
}

}  // namespace kedyn
