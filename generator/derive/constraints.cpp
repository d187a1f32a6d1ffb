// Stage 2, motion constraints by projection (paper eq. 37-46,
// docs/method.md). Each leg's closure v_tip = sum_j (d_dot_j x_j + d_j x_dot_j)
// is projected on x_n, the direction of its last element, which kills
// x_dot_n. Exactly one other scalar rate u must remain, along g:
//   revolute of element k:  g = d_k (z x x_k)
//   fixed-direction slider: g = x_k
//   strut (d_dot_n):        g = x_n
// Then u = (x_n . v_tip) / kappa with kappa = x_n . g: no matrix inverse and
// no trigonometry. kappa -> 0 is the leg (serial) singularity.
#include "derive/derivation.hpp"
#include "derive/vec3.hpp"
#include "model/error.hpp"

namespace kedyn {
namespace {

[[noreturn]] void does_not_fit(const Derivation& d, int leg, const std::string& why) {
  const Leg& l = d.model.legs[leg];
  throw RobotFileError(d.model.file, l.pos,
                       "leg " + l.name + " does not fit the supported leg structures: " + why +
                           " (supported: fixed elements, then one revolute or slider rate, then a last "
                           "element whose direction is free)");
}

}  // namespace

void derive_constraints(Derivation& d) {
  StageProgram& P = d.program;
  P.set_stage(Stage::constraints);
  const double thr2 = leg_singular_threshold * leg_singular_threshold;
  for (size_t l = 0; l < d.legs.size(); ++l) {
    LegState& leg = d.legs[l];
    const std::string& leg_name = d.model.legs[l].name;
    const ElementState& last = d.elements[leg.last];
    const Element& le = *last.element;
    if (last.fixed) does_not_fit(d, l, "its last element " + le.name + " has a fixed direction");
    if (!d.model.planar() && le.joint.kind == JointKind::revolute)
      does_not_fit(d, l, "its last element " + le.name +
                             " turns about a revolute axis, so its direction cannot follow a spatial tip (use universal or spherical)");
    if (le.cardan && !last.varying_d)
      does_not_fit(d, l, "its spindle " + le.name + " has a fixed length, which would hold the tool cardan on a sphere "
                         "about the base cardan; only a screw (telescopic) shaft leaves the platform free");
    int rates = last.varying_d ? 1 : 0;
    if (last.varying_d) {
      leg.rate = LegRate::strut;
      leg.rate_element = leg.last;
    }
    bool moving_before = false;
    for (int j = leg.first; j < leg.last; ++j) {
      const ElementState& es = d.elements[j];
      const Element& e = *es.element;
      if (es.fixed) {
        if (es.varying_d) {
          ++rates;
          leg.rate = LegRate::slider;
          leg.rate_element = j;
        }
        if (moving_before) does_not_fit(d, l, "fixed element " + e.name + " follows a turning element");
        continue;
      }
      if (e.joint.kind != JointKind::revolute && !d.model.planar())
        does_not_fit(d, l, "element " + e.name + " has a " +
                               (e.joint.kind == JointKind::universal ? "universal" : "spherical") +
                               " joint before the last element (two rates)");
      if (es.varying_d) does_not_fit(d, l, "element " + e.name + " turns and extends (two rates)");
      if (moving_before && !d.model.planar())
        does_not_fit(d, l, "element " + e.name + " turns about an axis that moves");
      moving_before = true;
      ++rates;
      leg.rate = LegRate::revolute;
      leg.rate_element = j;
    }
    if (rates == 0) does_not_fit(d, l, "it has no rate besides the last element's direction");
    if (rates > 1) does_not_fit(d, l, "it has " + std::to_string(rates) + " scalar rates besides the last element's direction");

    P.set_stage(Stage::constraints);
    const ElementState& k = d.elements[leg.rate_element];
    switch (leg.rate) {
      case LegRate::revolute: {
        // kappa = d_k (x_n . y_k); kappa / |g| = x_n . y_k measures the singularity.
        const ex cosine = P.intern("kappa_hat_" + leg_name, dot(last.x, k.y));
        leg.g = k.d * k.y;
        leg.kappa = P.intern("kappa_" + leg_name, k.d * cosine);
        P.add_guard(1, cosine * cosine, thr2, "leg " + leg_name + ": |x_" + le.name + " . y_" + k.element->name + "| < 1e-9");
        break;
      }
      case LegRate::slider: {
        leg.g = k.x;
        leg.kappa = P.intern("kappa_" + leg_name, dot(last.x, k.x));
        P.add_guard(1, leg.kappa * leg.kappa, thr2, "leg " + leg_name + ": |x_" + le.name + " . x_" + k.element->name + "| < 1e-9");
        break;
      }
      case LegRate::strut:
        leg.g = last.x;
        leg.kappa = 1;  // x_n . x_n for a unit x_n: a strut has no leg singularity
        break;
    }
    if (le.cardan) cardan_guards(d, last);
  }
}

}  // namespace kedyn
