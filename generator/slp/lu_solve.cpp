#include "slp/lu_solve.hpp"

#include <cmath>
#include <utility>

#include "slp/cpp_literal.hpp"

namespace kedyn {

std::string lu_solve_source(double threshold) {
  return R"(// x = -A^-1 b by LU with partial pivoting, fixed size (the loops unroll).
// Returns false, x untouched, when A with unit-norm columns has |det| < threshold.
template <int n>
inline bool kd_lu_solve(double (&A)[n][n], double (&b)[n], double* x) noexcept {
  double scale2 = 1.0;  // prod_c |a_c|^2
  for (int c = 0; c < n; ++c) {
    double s = A[0][c] * A[0][c];
    for (int r = 1; r < n; ++r) s += A[r][c] * A[r][c];
    scale2 *= s;
  }
  double det = 1.0;
  for (int k = 0; k < n; ++k) {
    int p = k;
    for (int r = k + 1; r < n; ++r)
      if (std::fabs(A[r][k]) > std::fabs(A[p][k])) p = r;
    if (p != k) {
      for (int c = k; c < n; ++c) {
        const double t = A[k][c];
        A[k][c] = A[p][c];
        A[p][c] = t;
      }
      const double t = b[k];
      b[k] = b[p];
      b[p] = t;
    }
    if (A[k][k] == 0.0) return false;
    det *= A[k][k];
    const double inv = 1.0 / A[k][k];
    A[k][k] = inv;
    for (int r = k + 1; r < n; ++r) {
      const double l = A[r][k] * inv;
      for (int c = k + 1; c < n; ++c) A[r][c] -= l * A[k][c];
      b[r] -= l * b[k];
    }
  }
  if (!(det * det >= )" + cpp_double(threshold * threshold) + R"( * scale2)) return false;
  double y[n];
  for (int i = n - 1; i >= 0; --i) {
    double s = b[i];
    for (int c = i + 1; c < n; ++c) s -= A[i][c] * y[c];
    y[i] = s * A[i][i];
  }
  for (int i = 0; i < n; ++i) x[i] = -y[i];
  return true;
}
)";
}

OpCount lu_solve_ops(int n) {
  OpCount c;
  c.mul += n * n + n;  // column norms and their product
  c.add += n * (n - 1);
  for (int k = 0; k < n; ++k) {
    const int m = n - k - 1;
    c.cmp += m + 1;  // pivot search, zero pivot
    c.mul += 1;      // det
    c.div += 1;
    c.mul += m * (1 + m + 1);
    c.add += m * (m + 1);
  }
  c.mul += 2;  // det^2, threshold^2 scale2
  c.cmp += 1;
  for (int i = 0; i < n; ++i) {
    c.mul += n - 1 - i + 1;
    c.add += n - 1 - i;
  }
  return c;
}

bool lu_solve(int n, std::vector<double> A, std::vector<double> b, double threshold, std::vector<double>& x,
              std::vector<int>* row_order) {
  auto a = [&](int r, int c) -> double& { return A[r * n + c]; };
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
      std::swap(b[k], b[p]);
      std::swap(order[k], order[p]);
    }
    if (a(k, k) == 0) return finish(false);
    det *= a(k, k);
    const double inv = 1 / a(k, k);
    a(k, k) = inv;
    for (int r = k + 1; r < n; ++r) {
      const double l = a(r, k) * inv;
      for (int c = k + 1; c < n; ++c) a(r, c) -= l * a(k, c);
      b[r] -= l * b[k];
    }
  }
  if (!(det * det >= threshold * threshold * scale2)) return finish(false);
  std::vector<double> y(n);
  for (int i = n - 1; i >= 0; --i) {
    double s = b[i];
    for (int c = i + 1; c < n; ++c) s -= a(i, c) * y[c];
    y[i] = s * a(i, i);
  }
  x.assign(n, 0);
  for (int i = 0; i < n; ++i) x[i] = -y[i];
  return finish(true);
}

}  // namespace kedyn
