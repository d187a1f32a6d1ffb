#include "pipeline.hpp"

#include <cmath>

#include "model/error.hpp"
#include "opt/dead_code.hpp"
#include "report/report.hpp"
#include "slp/lower.hpp"

namespace kedyn {

namespace {

// Lowering, dead-code elimination, and a finite check of every constant.
Slp optimise(const Model& model, Slp p) {
  p = eliminate_dead_code(p);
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
  g.program = optimise(model, lower(*g.derivation, lower_options));
  g.residual_program = optimise(model, lower_state_residuals(*g.derivation, lower_options));
  g.fdm_program = optimise(model, lower(*g.forward, lower_options));
  g.accelerations_program = optimise(model, lower(*g.accelerations, lower_options));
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
