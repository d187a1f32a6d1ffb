#include "numeric/base_parameters.hpp"

#include <algorithm>
#include <cmath>

#include "model/at_defaults.hpp"
#include "numeric/static_state.hpp"
#include "numeric/vec.hpp"
#include "slp/interpret.hpp"

namespace kedyn {

std::vector<size_t> BaseParameters::columns() const {
  std::vector<size_t> c;
  for (const auto& b : list) c.push_back(b.column);
  return c;
}

namespace {

using numeric_vec::V;
using numeric_vec::cross;

// Uniform numbers from a 64-bit generator of our own: the same on every
// platform (the standard distributions are not).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : state_(seed) {}
  double operator()(double lo, double hi) {
    state_ += 0x9e3779b97f4a7c15ULL;  // splitmix64
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

// A random vector of the platform's motion: in the plane of a planar robot.
V random_vector(const Model& m, Uniform& u, double r, bool rotation) {
  V v{u(-r, r), u(-r, r), u(-r, r)};
  if (m.planar())
    for (int k = 0; k < 3; ++k)
      if ((k == m.plane_axis) != rotation) v[k] = 0;
  return v;
}

// The platform's pose, twist and acceleration at a random state near home:.
void random_motion(const Model& m, Uniform& u, NumericInputs& in) {
  in.pose.clear();
  in.twist.clear();
  in.accel.clear();
  auto append = [](std::vector<double>& to, const V& v) { to.insert(to.end(), v.begin(), v.end()); };
  V p = m.home.p;
  const V dp = random_vector(m, u, 0.01, false);
  for (int k = 0; k < 3; ++k) p[k] += dp[k];
  append(in.pose, p);
  append(in.twist, random_vector(m, u, 1.0, false));
  append(in.accel, random_vector(m, u, 10.0, false));
  if (m.platform.kind == PlatformKind::spatial) {
    V axis = m.planar() ? V{0, 0, 0} : V{u(-1, 1), u(-1, 1), u(-1, 1)};
    if (m.planar()) axis[m.plane_axis] = 1;
    const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    for (double& a : axis) a /= n;
    const auto R = rotated(axis, u(-0.1, 0.1), m.home.R);
    for (const auto& row : R) append(in.pose, row);
    append(in.twist, random_vector(m, u, 1.0, true));
    append(in.accel, random_vector(m, u, 10.0, true));
  }
  if (m.turns_about_axis()) {
    const AtDefaults at(m);
    const V z = at(m.turning_axis());
    const auto R = rotated(z, u(-0.3, 0.3), {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
    V x{0, 0, 0};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) x[i] += R[i][j] * m.turning_home()[j];
    const V t = cross(z, x);
    const double w = u(-1, 1), alpha = u(-10, 10);
    append(in.pose, x);
    append(in.twist, {w * t[0], w * t[1], w * t[2]});
    append(in.accel, {alpha * t[0] - w * w * x[0], alpha * t[1] - w * w * x[1], alpha * t[2] - w * w * x[2]});
  }
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// Rounded to 12 significant digits, so that the report reads the same for
// any seed; a near-integer is that integer.
double tidy(double c) {
  if (c == 0 || !std::isfinite(c)) return c;
  const double r = std::round(c);
  if (std::fabs(c - r) <= 1e-12 * std::max(1.0, std::fabs(c))) return r;
  const double scale = std::pow(10.0, 11 - static_cast<int>(std::floor(std::log10(std::fabs(c)))));
  return std::round(c * scale) / scale;
}

}  // namespace

BaseParameters base_parameters(const Derivation& d, const Slp& regressor, const Slp& from_pose, std::uint64_t seed) {
  const Model& m = d.model;
  const size_t n = d.pi->list.size();
  const size_t k = d.layout.actuators().size();
  if (!m.home.given) throw FrontEndUnavailable("the robot file has no home: near which to sample states");
  NumericInputs in;
  for (const auto& prm : m.parameters) in.params.push_back(prm.value);
  Uniform u(seed);
  std::vector<std::vector<double>> Y(n);  // the stacked columns
  BaseParameters out;
  const size_t ns = static_cast<size_t>(d.layout.n_state()), nr = static_cast<size_t>(d.layout.n_rate());
  const FiniteCheck pose_plan = plan_finite_check(from_pose), regressor_plan = plan_finite_check(regressor);
  for (int attempt = 0; attempt < 20 * base_states && out.states < base_states; ++attempt) {
    random_motion(m, u, in);
    const Interpretation state = interpret(from_pose, d.layout, in, pose_plan);
    if (state.status != 0) continue;
    in.s.assign(state.gamma.begin(), state.gamma.begin() + static_cast<long>(ns));
    in.sd.assign(state.gamma.begin() + static_cast<long>(ns), state.gamma.begin() + static_cast<long>(ns + nr));
    in.sdd.assign(state.gamma.begin() + static_cast<long>(ns + nr), state.gamma.end());
    const Interpretation y = interpret(regressor, d.layout, in, regressor_plan);
    if (y.status != 0) continue;
    for (size_t a = 0; a < k; ++a)
      for (size_t j = 0; j < n; ++j) Y[j].push_back(y.gamma[a * n + j]);
    ++out.states;
  }
  if (out.states < base_states)
    throw FrontEndUnavailable("too few consistent states near home: to find the base parameters");

  double largest = 0;
  for (const auto& c : Y) largest = std::max(largest, std::sqrt(dot(c, c)));
  // Gram-Schmidt in parameter order (twice, for orthogonality to round-off):
  // Y_kept = Q Rk, Rk upper triangular.
  std::vector<std::vector<double>> Q;
  std::vector<std::vector<double>> Rk;  // Rk[i] = column i of the triangle (length i + 1)
  std::vector<size_t> kept;
  std::vector<std::pair<size_t, std::vector<double>>> regrouped;  // (column, coordinates in Q)
  out.smallest_kept = 1;
  for (size_t j = 0; j < n; ++j) {
    const double norm = std::sqrt(dot(Y[j], Y[j]));
    if (norm <= base_zero_column * largest) {
      out.unidentifiable.push_back(j);
      continue;
    }
    std::vector<double> w = Y[j], c(Q.size(), 0.0);
    for (int pass = 0; pass < 2; ++pass)
      for (size_t i = 0; i < Q.size(); ++i) {
        const double ci = dot(Q[i], w);
        c[i] += ci;
        for (size_t t = 0; t < w.size(); ++t) w[t] -= ci * Q[i][t];
      }
    const double rest = std::sqrt(dot(w, w));
    if (rest > base_dependence * norm) {
      out.smallest_kept = std::min(out.smallest_kept, rest / norm);
      for (double& v : w) v /= rest;
      Q.push_back(w);
      c.push_back(rest);
      Rk.push_back(c);
      kept.push_back(j);
    } else {
      out.largest_regrouped = std::max(out.largest_regrouped, rest / norm);
      regrouped.emplace_back(j, c);
    }
  }
  for (size_t i = 0; i < kept.size(); ++i) {
    BaseParameter b;
    b.column = kept[i];
    b.combination.emplace_back(kept[i], 1.0);
    out.list.push_back(b);
  }
  // Y_j = Q c = Y_kept Rk^-1 c: back substitution for its coefficients.
  for (const auto& [j, c] : regrouped) {
    // (c spans the columns kept before j; the later ones take no part)
    std::vector<double> coef(kept.size(), 0.0);
    for (size_t i = c.size(); i-- > 0;) {
      double s = c[i];
      for (size_t t = i + 1; t < c.size(); ++t) s -= Rk[t][i] * coef[t];
      coef[i] = s / Rk[i][i];
    }
    const double norm = std::sqrt(dot(Y[j], Y[j]));
    for (size_t i = 0; i < kept.size(); ++i) {
      // a coefficient whose share of the column is round-off is zero
      if (std::fabs(coef[i]) * std::sqrt(dot(Y[kept[i]], Y[kept[i]])) <= 1e-10 * norm) continue;
      out.list[i].combination.emplace_back(j, tidy(coef[i]));
    }
  }
  for (auto& b : out.list) {
    b.name = d.pi->list[b.column].name + (b.combination.size() > 1 ? "R" : "");
    std::sort(b.combination.begin() + 1, b.combination.end());
  }
  return out;
}

}  // namespace kedyn
