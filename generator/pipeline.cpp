#include "pipeline.hpp"

#include <cmath>

#include "model/error.hpp"
#include "opt/dead_code.hpp"
#include "report/report.hpp"
#include "slp/lower.hpp"

namespace kedyn {

Generated generate(const Model& model, const GenerateOptions& options, const std::string& source) {
  Generated g;
  try {
    g.derivation = derive(model);
  } catch (const GiNaC::pole_error& e) {
    // e.g. a slider along the plane normal: kappa is zero at every configuration
    throw RobotFileError(model.file, model.robot_pos,
                         std::string("the model divides by zero at every configuration (") + e.what() +
                             "): a leg is singular by construction");
  }
  Slp p = lower(*g.derivation, {options.cse, options.bake});
  p = eliminate_dead_code(p);
  for (const Node& n : p.nodes)
    if (n.op == Op::constant && !std::isfinite(n.value))
      throw RobotFileError(model.file, model.robot_pos, "a constant of the model overflows a double");
  g.program = std::move(p);
  g.residual_program = eliminate_dead_code(lower_state_residuals(*g.derivation, {options.cse, options.bake}));
  g.ops = count_ops(g.program);
  g.emit = {options.name.empty() ? model.robot : options.name, source, options.bake, options.cse};
  g.kernel = emit_cpp(*g.derivation, g.program, g.residual_program, g.emit);
  g.report_json = report_json(*g.derivation, g.ops, g.emit);
  g.report_md = report_markdown(*g.derivation, g.ops, g.emit);
  return g;
}

}  // namespace kedyn
