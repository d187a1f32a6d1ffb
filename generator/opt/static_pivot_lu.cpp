#include "opt/static_pivot_lu.hpp"

#include <numeric>
#include <utility>

#include <fmt/format.h>

#include "numeric/static_state.hpp"
#include "slp/interpret.hpp"
#include "slp/lu_solve.hpp"

namespace kedyn {

std::vector<int> home_pivot_order(const Derivation& d, const Slp& p) {
  const int n = p.lu.n;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const Model& m = d.model;
  if (!m.home.given) return order;
  NumericInputs in;
  std::string why;
  int leg = 0;
  if (!static_state_at(d, m.home.p, m.home.R, in, why, leg)) return order;
  in.gamma.assign(d.layout.actuators().size(), 0.0);
  in.xdd.assign(d.layout.n_xdd(), 0.0);
  in.wrench.assign(d.layout.n_wrench(), 0.0);
  const Interpretation r = interpret(p, d.layout, in);
  std::vector<double> a(n * n), x;
  for (int i = 0; i < n * n; ++i) a[i] = r.values[p.lu.A[i]];
  lu_solve(n, a, std::vector<double>(n, 0.0), 0.0, x, &order);  // the order depends on A only
  return order;
}

Slp add_static_pivot_lu(const Slp& p, const std::vector<int>& row_order, double threshold) {
  const int n = p.lu.n, m = p.lu.m;
  SlpBuilder b(p);
  b.set_stage(Stage::solve);
  std::vector<std::vector<int>> a(n, std::vector<int>(n)), rhs(n, std::vector<int>(m));
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) a[r][c] = p.lu.A[row_order[r] * n + c];
    for (int j = 0; j < m; ++j) rhs[r][j] = p.lu.b[row_order[r] * m + j];
  }
  auto name = [&b](const std::string& s, int node) { b.slp.names.push_back({s, node}); };
  // prod_c |a_c|^2, the scale of the unit-column determinant
  int scale2 = -1;
  for (int c = 0; c < n; ++c) {
    int s = b.mul(a[0][c], a[0][c]);
    for (int r = 1; r < n; ++r) s = b.add(s, b.mul(a[r][c], a[r][c]));
    scale2 = scale2 < 0 ? s : b.mul(scale2, s);
  }
  std::vector<int> inv(n), multipliers;
  int det = -1;
  const int one = b.constant(1);
  for (int k = 0; k < n; ++k) {
    det = det < 0 ? a[k][k] : b.mul(det, a[k][k]);
    inv[k] = b.div(one, a[k][k]);
    name(fmt::format("lu_inv_pivot_{}", k), inv[k]);
    for (int r = k + 1; r < n; ++r) {
      const int l = b.mul(a[r][k], inv[k]);
      name(fmt::format("lu_l_{}{}", r, k), l);
      multipliers.push_back(l);
      for (int c = k + 1; c < n; ++c) a[r][c] = b.sub(a[r][c], b.mul(l, a[k][c]));
      // the multipliers depend on A only: every column shares them
      for (int j = 0; j < m; ++j) rhs[r][j] = b.sub(rhs[r][j], b.mul(l, rhs[k][j]));
    }
  }
  const int lhs = b.mul(det, det);
  const int bound = b.mul(b.constant(threshold * threshold), scale2);
  const int check_before = static_cast<int>(b.slp.nodes.size());
  std::vector<std::vector<int>> y(n, std::vector<int>(m));
  for (int j = 0; j < m; ++j)
    for (int i = n - 1; i >= 0; --i) {
      int s = rhs[i][j];
      for (int c = i + 1; c < n; ++c) s = b.sub(s, b.mul(a[i][c], y[c][j]));
      y[i][j] = b.mul(s, inv[i]);
    }
  // the solution is -y, n x m row-major (negations are free), through the output map
  std::vector<int> outputs;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const int x = b.neg(y[i][j]);
      outputs.push_back(p.lu.mapped() ? b.add(b.mul(p.lu.scale[i], x), p.lu.offset[i * m + j]) : x);
    }
  Slp out = std::move(b.slp);
  out.guards.push_back({2, lhs, bound, "|det| (unit columns) < 1e-9", check_before});
  out.outputs = outputs;
  out.lu.multipliers = multipliers;
  out.lu.check_before = check_before;
  return out;
}

}  // namespace kedyn
