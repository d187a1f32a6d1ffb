// Stage 5, the linear solution (paper eq. 58-59, docs/method.md):
// Gamma = -A^-1 b in closed form for a square A (Cramer, k <= 3), by an
// unrolled LU with partial pivoting in the kernel for k > 3, and the
// minimum-norm Gamma = -A^T (A A^T)^-1 b for redundant actuation (k > r).
// The fdm's symmetric M: Cramer for r <= 2, L D L^T from 3 on.
// Before any division by det, a guard returns platform_singular when the
// column-normalised A (A A^T if redundant) has |det| below the threshold.
#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "derive/derivation.hpp"
#include "derive/vec3.hpp"
#include "model/error.hpp"

namespace kedyn {
namespace {

using Matrix = std::vector<std::vector<ex>>;

// The guard det^2 >= thr^2 prod |m_c|^2 holds as 0 >= 0 when a column is
// zero (an fdm with no inertia in some direction): the smallest normal
// double on the right makes det = 0 fail it too, and no physical det^2 is
// that small.
const ex zero_column_floor = GiNaC::numeric(std::numeric_limits<double>::min());

ex determinant(const Matrix& a) {
  const size_t n = a.size();
  if (n == 1) return a[0][0];
  if (n == 2) return a[0][0] * a[1][1] - a[0][1] * a[1][0];
  // n == 3: cofactor expansion along the first row
  return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

// x = M^-1 rhs for every right-hand side by Cramer's rule, M square (n <=
// 3), with one division by det, preceded by the platform guard det^2 < thr^2
// scale2 + floor unless scale2 = 0 (the caller guards otherwise).
std::vector<std::vector<ex>> cramer_columns(StageProgram& P, const Matrix& M, const Matrix& columns,
                                            const ex& scale2, const std::string& name, const ex& floor = 0) {
  const size_t n = M.size();
  const ex det = P.intern("det_" + name, determinant(M));
  const double thr2 = platform_singular_threshold * platform_singular_threshold;
  if (!scale2.is_zero()) P.add_guard(2, det * det, thr2 * scale2 + floor, "|det " + name + "| (unit columns) < 1e-9");
  const ex inv = P.intern("inv_det_" + name, 1 / det);
  std::vector<std::vector<ex>> xs;
  for (const auto& rhs : columns) {
    std::vector<ex> x(n);
    for (size_t k = 0; k < n; ++k) {
      Matrix Mk = M;
      for (size_t i = 0; i < n; ++i) Mk[i][k] = rhs[i];
      x[k] = determinant(Mk) * inv;
    }
    xs.push_back(x);
  }
  return xs;
}

std::vector<ex> cramer(StageProgram& P, const Matrix& M, const std::vector<ex>& rhs, const ex& scale2,
                       const std::string& name, const ex& floor = 0) {
  return cramer_columns(P, M, {rhs}, scale2, name, floor).front();
}

// x = M^-1 rhs for a symmetric definite M by M = L D L^T, without pivoting:
// stable for a definite matrix, as the fdm's M is (minus a sum of J^T M_b J
// with positive inertias). One reciprocal per pivot, each pivot guarded
// against 0 before it; then the platform guard of cramer() on det = prod D_j.
// About n^3 / 3 products where the adjugate or an LU takes twice that.
std::vector<ex> ldlt(StageProgram& P, const Matrix& M, const std::vector<ex>& rhs, const ex& scale2,
                     const std::string& name) {
  const size_t n = M.size();
  Matrix L(n, std::vector<ex>(n, 0)), U(n, std::vector<ex>(n, 0));  // U_kj = D_k L_jk
  std::vector<ex> inv(n);
  ex det = 1;
  for (size_t j = 0; j < n; ++j) {
    ex pivot = M[j][j];
    for (size_t k = 0; k < j; ++k) pivot -= L[j][k] * U[k][j];
    const ex D = P.intern(fmt::format("D_{}_{}", name, j), pivot);
    det *= D;
    P.add_guard(2, D * D, zero_column_floor, fmt::format("pivot {} of {} is 0", j, name));
    inv[j] = P.intern(fmt::format("inv_D_{}_{}", name, j), 1 / D);
    for (size_t i = j + 1; i < n; ++i) {
      ex v = M[i][j];
      for (size_t k = 0; k < j; ++k) v -= L[i][k] * U[k][j];
      U[j][i] = P.intern(fmt::format("U_{}_{}{}", name, j, i), v);
      L[i][j] = P.intern(fmt::format("L_{}_{}{}", name, i, j), U[j][i] * inv[j]);
    }
  }
  det = P.intern("det_" + name, det);
  const double thr2 = platform_singular_threshold * platform_singular_threshold;
  P.add_guard(2, det * det, thr2 * scale2 + zero_column_floor, "|det " + name + "| (unit columns) < 1e-9");
  std::vector<ex> y(n), x(n);
  for (size_t i = 0; i < n; ++i) {
    ex v = rhs[i];
    for (size_t k = 0; k < i; ++k) v -= L[i][k] * y[k];
    y[i] = P.intern(fmt::format("y_{}_{}", name, i), v);
  }
  for (size_t i = n; i-- > 0;) {
    ex v = y[i] * inv[i];
    for (size_t k = i + 1; k < n; ++k) v -= L[k][i] * x[k];
    x[i] = P.intern(fmt::format("x_{}_{}", name, i), v);
  }
  return x;
}

}  // namespace

namespace {

std::vector<ex> negated(const std::vector<ex>& b) {
  std::vector<ex> minus_b;
  for (const ex& v : b) minus_b.push_back(-v);
  return minus_b;
}

// Scale of the column-normalised determinant of a square M: prod_c |m_c|^2,
// each |m_c|^2 named after the unknown of column c (of unknown unknowns[c]
// when M is a block of a larger matrix).
ex unit_column_scale2(StageProgram& P, const Matrix& M, const std::string& prefix,
                      const std::vector<size_t>* unknowns = nullptr) {
  ex scale2 = 1;
  for (size_t c = 0; c < M.size(); ++c) {
    ex n2 = 0;
    for (size_t i = 0; i < M.size(); ++i) n2 += M[i][c] * M[i][c];
    scale2 *= P.intern(prefix + P.effort_names()[unknowns ? (*unknowns)[c] : c], n2);
  }
  return scale2;
}

// fdm: M xdd + b = 0, M square (the platform's inertia seen through the legs).
void solve_forward(Derivation& d) {
  StageProgram& P = d.program;
  const size_t r = d.rows.size();
  if (d.model.turns_about_axis()) {
    // (a, theta_ddot) in closed form, then x_ddot = theta_ddot t - theta_dot^2 x_h
    // (a tool: psi_ddot, then t_ddot likewise).
    const std::vector<ex> x = ldlt(P, d.A, negated(d.b), unit_column_scale2(P, d.A, "norm2_M_"), "M");
    const PlatformState& pf = d.platform;
    const bool tool = d.model.has_tool();
    d.solution.clear();
    for (int i = 0; i < 3; ++i) d.solution.push_back(P.intern("xdd_" + P.effort_names()[i], x[i]));
    const ex theta_dd = P.intern(tool ? "xdd_psi_ddot" : "xdd_theta_ddot", x[3]);
    const Vec3 xdd = P.intern(tool ? "xdd_t_ddot" : "xdd_x_ddot", theta_dd * pf.t - (pf.theta_d * pf.theta_d) * pf.xh);
    for (int c = 0; c < 3; ++c) d.solution.push_back(xdd[c]);
    return;
  }
  // M is symmetric (dynamic_coordinates.cpp): L D L^T from r = 3 on, Cramer below.
  const ex scale2 = unit_column_scale2(P, d.A, "norm2_M_");
  const std::vector<ex> x = r >= 3 ? ldlt(P, d.A, negated(d.b), scale2, "M")
                                   : cramer(P, d.A, negated(d.b), scale2, "M", zero_column_floor);
  d.solution.assign(d.layout.n_xdd(), 0);
  for (size_t i = 0; i < r; ++i)
    d.solution[d.rows[i]] = P.intern("xdd_" + P.effort_names()[i], x[i]);
}

// The independent square blocks of A (rows and unknowns that no non-zero
// entry joins to the others), when there are several: a 4-axis Delta's A
// is blockdiag(A_arms, 1), each block solved on its own in closed form.
struct Block {
  std::vector<size_t> rows, cols;
};
std::vector<Block> square_blocks(const Matrix& A) {
  const size_t r = A.size(), k = r ? A[0].size() : 0;
  std::vector<int> row_block(r, -1), col_block(k, -1);
  std::vector<Block> blocks;
  for (size_t start = 0; start < r; ++start) {
    if (row_block[start] >= 0) continue;
    const int b = static_cast<int>(blocks.size());
    blocks.emplace_back();
    std::vector<size_t> todo{start};
    row_block[start] = b;
    while (!todo.empty()) {
      const size_t i = todo.back();
      todo.pop_back();
      blocks[b].rows.push_back(i);
      for (size_t c = 0; c < k; ++c) {
        if (A[i][c].is_zero() || col_block[c] >= 0) continue;
        col_block[c] = b;
        blocks[b].cols.push_back(c);
        for (size_t j = 0; j < r; ++j)
          if (row_block[j] < 0 && !A[j][c].is_zero()) row_block[j] = b, todo.push_back(j);
      }
    }
  }
  for (auto& blk : blocks) {
    std::sort(blk.rows.begin(), blk.rows.end());
    std::sort(blk.cols.begin(), blk.cols.end());
    if (blk.rows.size() != blk.cols.size() || blk.rows.size() > 3) return {};
  }
  for (size_t c = 0; c < k; ++c)
    if (col_block[c] < 0) return {};
  return blocks.size() > 1 ? blocks : std::vector<Block>{};
}

// The blocks a square A with r > 3 rows splits into (none: the LU, or r <= 3).
std::vector<Block> closed_form_blocks(const Matrix& A, size_t k) {
  const size_t r = A.size();
  return k == r && r > 3 ? square_blocks(A) : std::vector<Block>{};
}

// x = A^-1 rhs per column, block by block; a 1x1 block with a numeric
// entry is one division and needs no guard.
std::vector<std::vector<ex>> block_columns(StageProgram& P, const Matrix& A, const std::vector<Block>& blocks,
                                           const Matrix& columns) {
  std::vector<std::vector<ex>> xs(columns.size(), std::vector<ex>(A.empty() ? 0 : A[0].size()));
  for (size_t b = 0; b < blocks.size(); ++b) {
    const Block& blk = blocks[b];
    Matrix M(blk.rows.size(), std::vector<ex>(blk.cols.size()));
    for (size_t i = 0; i < blk.rows.size(); ++i)
      for (size_t c = 0; c < blk.cols.size(); ++c) M[i][c] = A[blk.rows[i]][blk.cols[c]];
    Matrix sub(columns.size(), std::vector<ex>(blk.rows.size()));
    for (size_t j = 0; j < columns.size(); ++j)
      for (size_t i = 0; i < blk.rows.size(); ++i) sub[j][i] = columns[j][blk.rows[i]];
    std::vector<std::vector<ex>> x;
    if (M.size() == 1 && GiNaC::is_a<GiNaC::numeric>(M[0][0])) {
      for (const auto& rhs : sub) x.push_back({rhs[0] / M[0][0]});
    } else {
      x = cramer_columns(P, M, sub, unit_column_scale2(P, M, "norm2_A_", &blk.cols),
                         b == 0 ? std::string("A") : fmt::format("A{}", b + 1));
    }
    for (size_t j = 0; j < columns.size(); ++j)
      for (size_t c = 0; c < blk.cols.size(); ++c) xs[j][blk.cols[c]] = x[j][c];
  }
  return xs;
}

// Gamma = -A^-1 b for every column -b (k <= 3): Cramer's rule for a square
// A; redundant actuation (k > r): the minimum-norm Gamma = A^T y with
// (A A^T) y = -b, guarded on A D^-1 (unit columns).
std::vector<std::vector<ex>> solve_columns(Derivation& d, const Matrix& columns) {
  StageProgram& P = d.program;
  const size_t r = d.rows.size();
  const size_t k = d.gamma.size();
  const auto& acts = d.layout.actuators();
  if (r == k) return cramer_columns(P, d.A, columns, unit_column_scale2(P, d.A, "norm2_A_"), "A");
  std::vector<ex> inv_norm2(k);
  for (size_t c = 0; c < k; ++c) {
    ex n2 = 0;
    for (size_t i = 0; i < r; ++i) n2 += d.A[i][c] * d.A[i][c];
    inv_norm2[c] = P.intern("inv_norm2_A_" + acts[c].ident, 1 / n2);
  }
  Matrix M(r, std::vector<ex>(r)), N(r, std::vector<ex>(r));
  for (size_t i = 0; i < r; ++i)
    for (size_t j = 0; j < r; ++j) {
      ex mij = 0, nij = 0;
      for (size_t c = 0; c < k; ++c) {
        mij += d.A[i][c] * d.A[j][c];
        nij += d.A[i][c] * d.A[j][c] * inv_norm2[c];
      }
      M[i][j] = j < i ? M[j][i] : P.intern(fmt::format("AAt_{}{}", i, j), mij);
      N[i][j] = j < i ? N[j][i] : P.intern(fmt::format("AAt_unit_{}{}", i, j), nij);
    }
  const ex detN = P.intern("det_AAt_unit", determinant(N));
  const double thr2 = platform_singular_threshold * platform_singular_threshold;
  P.add_guard(2, detN * detN, thr2, "|det A A^T| (unit columns of A) < 1e-9");
  std::vector<std::vector<ex>> gammas;
  for (const auto& y0 : cramer_columns(P, M, columns, 0, "AAt")) {
    std::vector<ex> y(r);
    for (size_t i = 0; i < r; ++i) y[i] = P.intern(fmt::format("y_{}", i), y0[i]);
    std::vector<ex> g(k);
    for (size_t c = 0; c < k; ++c)
      for (size_t i = 0; i < r; ++i) g[c] += d.A[i][c] * y[i];
    gammas.push_back(g);
  }
  return gammas;
}

// Gamma_k = scale u + offset from unknown k's solution u: its leg force's
// (kappa u - n0) / c (LegForce), or u itself. The offset is the one of
// right-hand side `column`: -1 the idm's b, else the regressor's column of
// dynamic parameter `column` (n0's coefficient of it).
const LegForce* leg_force_of(const Derivation& d, size_t k) {
  for (const auto& lf : d.leg_forces)
    if (lf.actuator == k) return &lf;
  return nullptr;
}
std::pair<ex, ex> effort_map(const Derivation& d, size_t k, int column) {
  const LegForce* lf = leg_force_of(d, k);
  if (!lf) return {1, 0};
  const ex n0 = column < 0 ? lf->n0 : lf->n0.diff(d.pi->list[static_cast<size_t>(column)].symbol);
  return {lf->kappa / lf->c, -n0 / lf->c};
}

// Gamma_k from u (effort_map), u named after the leg force it is.
ex effort_from(Derivation& d, size_t k, const ex& u, int column) {
  const LegForce* lf = leg_force_of(d, k);
  if (!lf) return u;
  const auto [scale, offset] = effort_map(d, k, column);
  if ((scale - 1).is_zero() && offset.is_zero()) return u;
  return scale * d.program.intern(lf->mu.get_name(), u) + offset;
}

// An LU's output map (Derivation::lu_scale, lu_offset) for m right-hand
// sides; none when no unknown is a leg force.
void set_lu_map(Derivation& d, size_t m) {
  if (d.leg_forces.empty()) return;
  const size_t k = d.gamma.size();
  d.lu_scale.assign(k, 1);
  d.lu_offset.assign(k * m, 0);
  for (size_t a = 0; a < k; ++a)
    for (size_t j = 0; j < m; ++j) {
      const auto [scale, offset] = effort_map(d, a, d.pi ? static_cast<int>(j) : -1);
      d.lu_scale[a] = scale;
      d.lu_offset[a * m + j] = offset;
    }
}

// The regressor: A Gamma + B pi = 0, so Y = -A^-1 B, one solve per column
// of B sharing A's factorisation (the kernel's LU when r > 3).
void solve_regressor(Derivation& d) {
  StageProgram& P = d.program;
  const size_t r = d.rows.size(), k = d.gamma.size(), n = d.pi->list.size();
  Matrix B(r);
  for (size_t i = 0; i < r; ++i) {
    B[i].assign(d.A[i].begin() + static_cast<long>(k), d.A[i].end());
    d.A[i].resize(k);
  }
  const std::vector<Block> blocks = closed_form_blocks(d.A, k);
  if (r > 3 && blocks.empty()) {
    d.lu_solve = true;
    d.lu_columns = n;
    d.b.clear();
    for (size_t i = 0; i < r; ++i) d.b.insert(d.b.end(), B[i].begin(), B[i].end());
    set_lu_map(d, n);
    return;
  }
  Matrix columns(n, std::vector<ex>(r));
  for (size_t j = 0; j < n; ++j)
    for (size_t i = 0; i < r; ++i) columns[j][i] = -B[i][j];
  const std::vector<std::vector<ex>> x = blocks.empty() ? solve_columns(d, columns) : block_columns(P, d.A, blocks, columns);
  const auto& acts = d.layout.actuators();
  d.solution.assign(k * n, 0);
  for (size_t a = 0; a < k; ++a)
    for (size_t j = 0; j < n; ++j)
      d.solution[a * n + j] = P.intern("Y_" + acts[a].ident + "_" + P.effort_names()[k + j],
                                       effort_from(d, a, x[j][a], static_cast<int>(j)));
}

}  // namespace

void derive_solve(Derivation& d) {
  StageProgram& P = d.program;
  P.set_stage(Stage::solve);
  if (d.direction == Direction::forward) return solve_forward(d);
  const size_t r = d.rows.size();
  const size_t k = d.layout.actuators().size();
  const auto& acts = d.layout.actuators();
  if (r > k)
    throw RobotFileError(d.model.file, d.model.robot_pos,
                         fmt::format("the robot has {} actuators for {} motion directions: it is under-actuated "
                                     "(a planar robot needs plane:)", k, r));
  if (r > 3 && k > r)
    throw RobotFileError(d.model.file, d.model.robot_pos,
                         fmt::format("redundant actuation ({} actuators) with {} > 3 motion directions is not "
                                     "supported yet", k, r));
  if (d.pi) return solve_regressor(d);
  const std::vector<Block> blocks = closed_form_blocks(d.A, k);
  if (r > 3 && blocks.empty()) {
    // A fixed-size LU with partial pivoting in the kernel (emit/): no closed form.
    d.lu_solve = true;
    set_lu_map(d, 1);
    return;
  }
  const std::vector<ex> minus_b = negated(d.b);
  d.solution.assign(k, 0);
  const std::vector<std::vector<ex>> x =
      blocks.empty() ? solve_columns(d, {minus_b}) : block_columns(P, d.A, blocks, {minus_b});
  for (size_t c = 0; c < k; ++c) d.solution[c] = P.intern("Gamma_" + acts[c].ident, effort_from(d, c, x[0][c], -1));
}

}  // namespace kedyn
