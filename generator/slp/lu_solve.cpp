#include "slp/lu_solve.hpp"

#include <cmath>
#include <utility>


namespace kedyn {

bool lu_solve(int n, int m, std::vector<double> A, std::vector<double> b, double threshold, std::vector<double>& x,
              std::vector<int>* row_order) {
  auto a = [&](int r, int c) -> double& { return A[r * n + c]; };
  auto rhs = [&](int r, int j) -> double& { return b[r * m + j]; };
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  auto finish = [&](bool solved) {
    if (row_order) *row_order = order;
    return solved;
  };
  double scale2 = 1;
  for (int c = 0; c < n; ++c) {
    double s = a(0, c) * a(0, c);
    for (int r = 1; r < n; ++r) s += a(r, c) * a(r, c);
    scale2 *= s;
  }
  double det = 1;
  for (int k = 0; k < n; ++k) {
    int p = k;
    for (int r = k + 1; r < n; ++r)
      if (std::fabs(a(r, k)) > std::fabs(a(p, k))) p = r;
    if (p != k) {
      for (int c = k; c < n; ++c) std::swap(a(k, c), a(p, c));
      for (int j = 0; j < m; ++j) std::swap(rhs(k, j), rhs(p, j));
      std::swap(order[k], order[p]);
    }
    if (a(k, k) == 0) return finish(false);
    det *= a(k, k);
    const double inv = 1 / a(k, k);
    a(k, k) = inv;
    for (int r = k + 1; r < n; ++r) {
      const double l = a(r, k) * inv;
      for (int c = k + 1; c < n; ++c) a(r, c) -= l * a(k, c);
      for (int j = 0; j < m; ++j) rhs(r, j) -= l * rhs(k, j);
    }
  }
  if (!(det * det >= threshold * threshold * scale2)) return finish(false);
  // back substitution, one column at a time
  x.assign(n * m, 0);
  std::vector<double> y(n);
  for (int j = 0; j < m; ++j) {
    for (int i = n - 1; i >= 0; --i) {
      double s = rhs(i, j);
      for (int c = i + 1; c < n; ++c) s -= a(i, c) * y[c];
      y[i] = s * a(i, i);
    }
    for (int i = 0; i < n; ++i) x[i * m + j] = -y[i];
  }
  return finish(true);
}

bool lu_solve(int n, std::vector<double> A, std::vector<double> b, double threshold, std::vector<double>& x,
              std::vector<int>* row_order) {
  return lu_solve(n, 1, std::move(A), std::move(b), threshold, x, row_order);
}

}  // namespace kedyn
