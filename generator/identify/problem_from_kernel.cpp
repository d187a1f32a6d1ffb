// The identification problem of a generated kernel: its layout's CSV
// names, its base parameters, and regressor_base evaluated by the SLP
// interpreter (the same program the kernel's C++ runs); --joints through
// from_joints' numeric twin.
#include <memory>
#include <stdexcept>

#include "identify/errors.hpp"
#include "identify/identify.hpp"
#include "numeric/from_joints_twin.hpp"
#include "numeric/static_state.hpp"
#include "pipeline.hpp"
#include "slp/interpret.hpp"

namespace kedyn {

IdentifyProblem identify_problem(const Generated& g) {
  const KernelFunction* base = base_function(g.functions);
  if (!base) throw IdentifyError("the robot has no base parameters (its file needs home:)");
  const Derivation& d = *base->derivation;
  IdentifyProblem pb;
  pb.robot = g.emit.name;
  for (const auto& e : d.layout.state())
    for (int c = 0; c < e.size; ++c) pb.state_columns.push_back("s:" + e.name + "." + std::to_string(c));
  for (const auto& e : d.layout.rates())
    for (int c = 0; c < e.size; ++c) pb.rate_columns.push_back(e.name + "." + std::to_string(c));
  for (const auto& a : d.layout.actuators()) pb.actuators.push_back(a.name);
  const auto& pi = d.pi->list;
  for (const auto& b : base->base->list) {
    IdentifyProblem::Base out{b.name, {}};
    double beta = 0;
    for (const auto& [j, c] : b.combination) {
      out.combination.emplace_back(pi[j].name, c);
      beta += c * pi[j].value;
    }
    pb.base.push_back(out);
    pb.beta_default.push_back(beta);
  }

  // regressor_base at one sample: the kernel's program through the interpreter
  struct Evaluation {
    const Slp* program;
    const Layout* layout;
    NumericInputs in;
    FiniteCheck plan;
  };
  auto eval = std::make_shared<Evaluation>(Evaluation{&base->program, &d.layout, {}, plan_finite_check(base->program)});
  for (const auto& p : d.model.parameters) eval->in.params.push_back(p.value);
  const size_t ns = static_cast<size_t>(d.layout.n_state()), nr = static_cast<size_t>(d.layout.n_rate());
  const size_t ny = pb.actuators.size() * pb.base.size();
  pb.regressor_base = [eval, ns, nr, ny](const double* s, const double* sd, const double* sdd, double* Yb) {
    eval->in.s.assign(s, s + ns);
    eval->in.sd.assign(sd, sd + nr);
    eval->in.sdd.assign(sdd, sdd + nr);
    const Interpretation r = interpret(*eval->program, *eval->layout, eval->in, eval->plan);
    for (size_t i = 0; i < ny; ++i) Yb[i] = r.status == 0 ? r.gamma[i] : 0.0;
    return r.status;
  };

  // --joints: from_joints as the kernel runs it, at the file's defaults
  if (from_joints_available(g)) {
    auto twin = std::make_shared<FromJointsTwin>(g);
    pb.from_joints = [twin](const double* q, const double* qd, const double* qdd, double* s, double* sd,
                            double* sdd) { return (*twin)(q, qd, qdd, nullptr, s, sd, sdd); };
  }
  // from_joints' first guess: the static state at home
  NumericInputs home;
  std::string why;
  int leg = -1;
  if (d.model.home.given && static_state_at(d, d.model.home.p, d.model.home.R, home, why, leg)) pb.home_state = home.s;
  return pb;
}

}  // namespace kedyn
