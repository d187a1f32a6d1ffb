#include "pipeline.hpp"

#include "opt/dead_code.hpp"
#include "report/report.hpp"
#include "slp/lower.hpp"

namespace kedyn {

Generated generate(const Model& model, const GenerateOptions& options, const std::string& source) {
  Generated g;
  g.derivation = derive(model);
  Slp p = lower(*g.derivation, {options.cse, options.bake});
  p = eliminate_dead_code(p);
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
