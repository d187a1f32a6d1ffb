#include "numeric/static_state.hpp"

#include <algorithm>
#include <cmath>

#include "model/exact.hpp"
#include "numeric/vec.hpp"

namespace kedyn {

using namespace numeric_vec;

std::array<V, 3> rotated(const V& axis, double angle, const std::array<V, 3>& R) {
  const double c = std::cos(angle), s = std::sin(angle);
  const V& k = axis;
  const std::array<V, 3> K{{{0, -k[2], k[1]}, {k[2], 0, -k[0]}, {-k[1], k[0], 0}}};
  std::array<V, 3> Q, QR;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Q[i][j] = (i == j ? c : 0) + (1 - c) * k[i] * k[j] + s * K[i][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) QR[i][j] = Q[i][0] * R[0][j] + Q[i][1] * R[1][j] + Q[i][2] * R[2][j];
  return QR;
}

bool static_state_at(const Derivation& d, const V& p, const std::array<V, 3>& R, NumericInputs& in,
                     std::string& why, int& failed_leg) {
  const Model& m = d.model;
  const AtDefaults num(m);
  in.s.assign(d.layout.n_state(), 0.0);
  in.sd.assign(d.layout.n_rate(), 0.0);
  in.sdd.assign(d.layout.n_rate(), 0.0);
  in.params.clear();
  for (const auto& prm : m.parameters) in.params.push_back(prm.value);
  auto put_x = [&](const ElementState& es, const V& x) {
    if (es.fixed) return;
    const int o = d.layout.state_offset(es.element->name + ".x");
    for (int k = 0; k < 3; ++k) in.s[o + k] = x[k];
  };
  auto put_d = [&](const ElementState& es, double v) {
    if (es.varying_d) in.s[d.layout.state_offset(es.element->name + ".d")] = v;
  };
  if (m.platform.kind != PlatformKind::point) {
    const int o = d.layout.state_offset("platform.p");
    for (int k = 0; k < 3; ++k) in.s[o + k] = p[k];
  }
  if (m.platform.kind == PlatformKind::spatial) {
    const int o = d.layout.state_offset("platform.R");
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) in.s[o + 3 * i + j] = R[i][j];
  }
  // A nacelle's pose (p, x) is (p, R x_home), R a turn about its axis; a tool's (p, t) likewise.
  const auto& home_dir = m.turning_home();
  const V x_nacelle{dot(R[0], home_dir), dot(R[1], home_dir), dot(R[2], home_dir)};
  if (m.turns_about_axis()) {
    const int o = d.layout.state_offset(m.turning_state());
    for (int k = 0; k < 3; ++k) in.s[o + k] = x_nacelle[k];
  }
  for (size_t l = 0; l < d.legs.size(); ++l) {
    failed_leg = static_cast<int>(l);
    const LegState& leg = d.legs[l];
    const Leg& ml = m.legs[l];
    V b = num(ml.attach);
    if (m.platform.kind == PlatformKind::spatial)
      b = {dot(R[0], b), dot(R[1], b), dot(R[2], b)};
    if (m.platform.kind == PlatformKind::nacelle)
      b = add(b, scale(ml.part * num(m.platform.nacelle.length) / 2, x_nacelle));
    const V tip = m.platform.kind == PlatformKind::point ? p : add(p, b);
    // Point before the moving part of the leg, and the constant offsets after u.
    V A = num(ml.base), offset{0, 0, 0};
    const ElementState& last = d.elements[leg.last];
    const ElementState& k = d.elements[leg.rate_element];
    for (int j = leg.first; j < leg.last; ++j) {
      const ElementState& es = d.elements[j];
      if (j == leg.rate_element) continue;
      const V step = scale(num(es.d), num(es.x));
      (j < leg.rate_element ? A : offset) = add(j < leg.rate_element ? A : offset, step);
    }
    const double dn = last.varying_d ? 0 : num(last.d);
    const double branch = m.home.branches.empty() ? 1.0 : m.home.branches[l];
    V w = sub(sub(tip, A), offset);
    switch (leg.rate) {
      case LegRate::strut: {
        const double len = std::sqrt(dot(w, w));
        if (len <= 0) { why = "its tip coincides with its base"; return false; }
        put_x(last, scale(1 / len, w));
        put_d(last, len);
        break;
      }
      case LegRate::slider: {
        const V xk = num(k.x);
        const double bq = dot(w, xk), disc = bq * bq - dot(w, w) + dn * dn;
        if (disc < 0) { why = "its last element is too short to reach the tip"; return false; }
        // branch +1: the shorter positive stroke, -1: the longer
        double dk = branch > 0 ? bq - std::sqrt(disc) : bq + std::sqrt(disc);
        if (dk <= 0 && branch > 0) dk = bq + std::sqrt(disc);
        if (dk <= 0) { why = "its slider would need a negative length"; return false; }
        put_d(k, dk);
        put_x(last, scale(1 / dn, sub(w, scale(dk, xk))));
        break;
      }
      case LegRate::revolute: {
        const V z = num(k.z);
        w = sub(tip, add(A, offset));
        const double dk = num(k.d);
        const V w_perp = sub(w, scale(dot(w, z), z));
        const double wp = std::sqrt(dot(w_perp, w_perp));
        const double c = (dot(w, w) + dk * dk - dn * dn) / (2 * dk);
        if (wp <= 0 || std::fabs(c) > wp) { why = "it cannot reach its tip (the tip is out of its workspace)"; return false; }
        const V u = scale(1 / wp, w_perp), v = cross(z, u);
        const double cq = c / wp, sq = std::sqrt(std::max(0.0, 1 - cq * cq));
        const V xk = add(scale(cq, u), scale(branch * sq, v));  // branch: left (+1) or right of w
        put_x(k, xk);
        put_x(last, scale(1 / dn, sub(w, scale(dk, xk))));
        break;
      }
    }
  }
  return true;
}

}  // namespace kedyn
