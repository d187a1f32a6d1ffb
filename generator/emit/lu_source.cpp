#include "emit/lu_source.hpp"

#include "emit/emit_cpp.hpp"

namespace kedyn {

namespace {

// The pivoted LU's text for one right-hand side (b[n]) or m of them
// (b[n][m], one factorisation of A): every line on A is the same in both.
std::string lu_text(double threshold, bool columns) {
  std::string s = columns ? R"(// The same with m right-hand sides, the columns of b, and one factorisation of A;
// x is n x m, row-major (x[i * m + j]).
template <int n, int m>
inline bool kd_lu_solve(double (&A)[n][n], double (&b)[n][m], double* x) noexcept {
)"
                          : R"(// x = -A^-1 b by LU with partial pivoting, fixed size (the loops unroll).
// Returns false, x untouched, when A with unit-norm columns has |det| < threshold.
template <int n>
inline bool kd_lu_solve(double (&A)[n][n], double (&b)[n], double* x) noexcept {
)";
  s += R"(  double scale2 = 1.0;  // prod_c |a_c|^2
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
)";
  s += columns ? R"(      for (int j = 0; j < m; ++j) {
        const double t = b[k][j];
        b[k][j] = b[p][j];
        b[p][j] = t;
      }
)"
               : R"(      const double t = b[k];
      b[k] = b[p];
      b[p] = t;
)";
  s += R"(    }
    if (A[k][k] == 0.0) return false;
    det *= A[k][k];
    const double inv = 1.0 / A[k][k];
    A[k][k] = inv;
    for (int r = k + 1; r < n; ++r) {
      const double l = A[r][k] * inv;
      for (int c = k + 1; c < n; ++c) A[r][c] -= l * A[k][c];
)";
  s += columns ? "      for (int j = 0; j < m; ++j) b[r][j] -= l * b[k][j];\n" : "      b[r] -= l * b[k];\n";
  s += "    }\n  }\n  if (!(det * det >= " + cpp_double(threshold * threshold) + " * scale2)) return false;\n";
  s += "  double y[n];\n";
  s += columns ? R"(  for (int j = 0; j < m; ++j) {
    for (int i = n - 1; i >= 0; --i) {
      double s = b[i][j];
      for (int c = i + 1; c < n; ++c) s -= A[i][c] * y[c];
      y[i] = s * A[i][i];
    }
    for (int i = 0; i < n; ++i) x[i * m + j] = -y[i];
  }
)"
               : R"(  for (int i = n - 1; i >= 0; --i) {
    double s = b[i];
    for (int c = i + 1; c < n; ++c) s -= A[i][c] * y[c];
    y[i] = s * A[i][i];
  }
  for (int i = 0; i < n; ++i) x[i] = -y[i];
)";
  return s + "  return true;\n}\n";
}

}  // namespace

std::string lu_solve_source(double threshold) { return lu_text(threshold, false); }

std::string lu_solve_columns_source(double threshold) { return lu_text(threshold, true); }

OpCount lu_solve_ops(int n, int m) {
  // the factorisation once; each further column adds its elimination
  // (n (n - 1) / 2 multiply-subtracts) and its back substitution
  // (n (n + 1) / 2 multiplications, n (n - 1) / 2 subtractions)
  OpCount c = lu_solve_ops(n);
  c.mul += (m - 1) * n * n;
  c.add += (m - 1) * n * (n - 1);
  return c;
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

}  // namespace kedyn
