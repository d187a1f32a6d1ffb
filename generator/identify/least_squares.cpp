// Each solve scales the columns to unit norm (so that parameters of very
// different units — kg, kg·m², N·m·s — weigh alike), factors the tall matrix
// by Householder QR and the small triangle R by an SVD: the SVD gives the
// condition number, the directions the data cannot see, and (ΦᵀWΦ)⁻¹
// without ever forming ΦᵀWΦ (which would square the condition number).
#include "identify/least_squares.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "identify/errors.hpp"

namespace kedyn {

namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
constexpr double inf = std::numeric_limits<double>::infinity();

struct Solution {
  Eigen::VectorXd x;
  Eigen::VectorXd unit_variance;  // diag((AᵀA)⁻¹) in the parameters' own units
  Eigen::VectorXd singular;       // of A with unit-norm columns, descending
  Eigen::MatrixXd v;              // its right singular vectors (columns)
};

Solution solve(Eigen::MatrixXd a, const Eigen::VectorXd& b) {
  const Eigen::Index m = a.rows(), n = a.cols();
  Eigen::VectorXd d = a.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < n; ++j)
    if (d(j) == 0) d(j) = 1;  // an all-zero column stays zero: a zero singular value
  a = a * d.cwiseInverse().asDiagonal();
  // in place: the stacked matrix is by far the largest object here
  const Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> qr(a);
  const Eigen::MatrixXd r = qr.matrixQR().topRows(n).triangularView<Eigen::Upper>();
  const Eigen::VectorXd c = (qr.householderQ().adjoint() * b).head(n);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Solution out;
  out.singular = svd.singularValues();
  out.v = svd.matrixV();
  // numerical rank as in LAPACK's gelss: below this a singular value is noise
  const double tol = out.singular.size() ? out.singular(0) * double(std::max(m, n)) * std::numeric_limits<double>::epsilon() : 0;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  out.unit_variance = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const bool seen = out.singular(i) > tol;
    if (seen) y += out.v.col(i) * (svd.matrixU().col(i).dot(c) / out.singular(i));
    for (Eigen::Index j = 0; j < n; ++j) {
      const double vji = out.v(j, i);
      if (seen)
        out.unit_variance(j) += vji * vji / (out.singular(i) * out.singular(i));
      else if (std::abs(vji) > 1e-8)
        out.unit_variance(j) = inf;
    }
  }
  out.x = y.cwiseQuotient(d);
  out.unit_variance = out.unit_variance.cwiseQuotient(d.cwiseAbs2());
  return out;
}

Eigen::Map<const RowMajor> phi_of(const Regression& r) {
  return {r.phi.data(), Eigen::Index(r.equations()), Eigen::Index(r.n_base)};
}

Eigen::Map<const Eigen::VectorXd> gamma_of(const Regression& r) { return {r.gamma.data(), Eigen::Index(r.equations())}; }

// Per actuator, sqrt of the mean of the squares of entries a, a+k, a+2k, ...
std::vector<double> rms_by_actuator(const Eigen::VectorXd& e, size_t k) {
  std::vector<double> out(k, 0.0);
  const size_t n = size_t(e.size()) / k;
  for (size_t i = 0; i < n; ++i)
    for (size_t a = 0; a < k; ++a) out[a] += e(Eigen::Index(i * k + a)) * e(Eigen::Index(i * k + a));
  for (auto& v : out) v = n ? std::sqrt(v / double(n)) : 0.0;
  return out;
}

}  // namespace

Residuals residuals(const Regression& r, const std::vector<double>& beta) {
  const Eigen::Map<const Eigen::VectorXd> b(beta.data(), Eigen::Index(beta.size()));
  const Eigen::VectorXd e = gamma_of(r) - phi_of(r) * b;
  Residuals out;
  out.rms = rms_by_actuator(e, r.n_actuators);
  const std::vector<double> measured = rms_by_actuator(gamma_of(r), r.n_actuators);
  for (size_t a = 0; a < r.n_actuators; ++a)
    out.rms_rel.push_back(measured[a] > 0 ? out.rms[a] / measured[a] : out.rms[a] == 0 ? 0.0 : inf);
  return out;
}

Fit fit_base_parameters(const Regression& r, bool weighted) {
  const size_t m = r.equations(), n = r.n_base, k = r.n_actuators;
  if (m == 0) throw IdentifyError("no usable sample");
  if (m < n)
    throw IdentifyError(std::to_string(m) + " equations for " + std::to_string(n) + " base parameters");
  const auto phi = phi_of(r);
  const auto gamma = gamma_of(r);

  Fit fit;
  fit.weighted = weighted;
  const Solution ols = solve(phi, gamma);
  const double smax = ols.singular.size() ? ols.singular(0) : 0;
  const double smin = ols.singular.size() ? ols.singular(Eigen::Index(n) - 1) : 0;
  fit.condition = smin > 0 ? smax / smin : inf;
  if (fit.condition > poor_condition) {
    std::vector<bool> marked(n, false);
    for (size_t i = 0; i < n; ++i) {
      const double s = ols.singular(Eigen::Index(i));
      if (s > 0 && smax / s <= poor_condition) continue;
      for (size_t j = 0; j < n; ++j)
        if (std::abs(ols.v(Eigen::Index(j), Eigen::Index(i))) >= 0.1) marked[j] = true;
    }
    for (size_t j = 0; j < n; ++j)
      if (marked[j]) fit.inseparable.push_back(j);
  }

  // σ_k: the RMS residual of actuator k under the ordinary fit. Floored at
  // 1e-12 of the largest RMS torque so that exact data gets equal, finite
  // weights (any weighting then gives the same estimate).
  fit.sigma = rms_by_actuator(gamma - phi * ols.x, k);
  const std::vector<double> measured = rms_by_actuator(gamma, k);
  const double floor = 1e-12 * *std::max_element(measured.begin(), measured.end());
  for (auto& s : fit.sigma) s = floor > 0 ? std::max(s, floor) : 1.0;

  Eigen::VectorXd w = Eigen::VectorXd::Ones(Eigen::Index(m));  // square roots of the weights
  if (weighted)
    for (size_t e = 0; e < m; ++e) w(Eigen::Index(e)) = 1.0 / fit.sigma[e % k];
  const Solution wls = weighted ? solve(w.asDiagonal() * phi, w.asDiagonal() * gamma) : ols;

  const Eigen::VectorXd e = w.asDiagonal() * (gamma - phi * wls.x);
  const double sigma2 = m > n ? e.squaredNorm() / double(m - n) : std::numeric_limits<double>::quiet_NaN();
  fit.estimate.assign(wls.x.data(), wls.x.data() + n);
  for (size_t j = 0; j < n; ++j) {
    const double u = wls.unit_variance(Eigen::Index(j));
    fit.std.push_back(std::isinf(u) ? inf : std::sqrt(sigma2 * u));
  }
  fit.residuals = residuals(r, fit.estimate);
  return fit;
}

}  // namespace kedyn
