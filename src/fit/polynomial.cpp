#include "accelcal/fit/polynomial.hpp"

#include <algorithm>
#include <cmath>

#include "accelcal/core/error.hpp"

namespace accelcal::fit {

namespace {
using MatrixL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using VectorL = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
}  // namespace

PolynomialFit fit_polynomial(std::span<const double> x, std::span<const double> y, int degree,
                             std::optional<std::span<const double>> u_y) {
  if (degree < 0 || degree > 20) {
    throw Error("the degree must be 0 to 20, got " + std::to_string(degree));
  }
  const std::size_t n = x.size();
  const auto p = static_cast<std::size_t>(degree) + 1;
  if (y.size() != n || (u_y && u_y->size() != n)) throw Error("x, y (and u_y) differ in length");
  if (n <= p - 1 || n < p) {
    throw Error("a degree-" + std::to_string(degree) + " polynomial needs at least " +
                std::to_string(p) + " points, got " + std::to_string(n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      throw Error("point " + std::to_string(i + 1) + " is not finite");
    }
    if (u_y && !((*u_y)[i] > 0.0 && std::isfinite((*u_y)[i]))) {
      throw Error("the uncertainty of point " + std::to_string(i + 1) + " must be > 0");
    }
  }
  // Weighted rows sqrt(w_i) = 1/u_i; columns x^j scaled to unit norm.
  MatrixL a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(p));
  VectorL b(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const long double w = u_y ? 1.0L / static_cast<long double>((*u_y)[i]) : 1.0L;
    long double power = 1.0L;
    for (std::size_t j = 0; j < p; ++j) {
      a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = w * power;
      power *= static_cast<long double>(x[i]);
    }
    b(static_cast<Eigen::Index>(i)) = w * static_cast<long double>(y[i]);
  }
  VectorL scale(static_cast<Eigen::Index>(p));
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    const long double norm = a.col(j).norm();
    scale(j) = norm > 0.0L ? norm : 1.0L;
    a.col(j) /= scale(j);
  }
  const Eigen::ColPivHouseholderQR<MatrixL> qr(a);
  PolynomialFit f;
  f.dof = n - p;
  f.weighted = u_y.has_value();
  if (qr.rank() < static_cast<Eigen::Index>(p)) {
    f.reason = "the design is rank deficient (rank " + std::to_string(qr.rank()) + " of " +
               std::to_string(p) + "): too few distinct x for this degree";
    return f;
  }
  const VectorL c_scaled = qr.solve(b);
  const MatrixL r = qr.matrixR()
                        .topLeftCorner(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p))
                        .template triangularView<Eigen::Upper>();
  const long double rmax = r.diagonal().cwiseAbs().maxCoeff();
  const long double rmin = r.diagonal().cwiseAbs().minCoeff();
  f.condition = static_cast<double>(rmax / rmin);
  if (auto w = conditioning_warning(f.condition); !w.empty()) f.warnings.push_back(w);
  // (A^T A)^-1 = P R^-1 R^-T P^T for the scaled design.
  const MatrixL rinv = r.template triangularView<Eigen::Upper>().solve(
      MatrixL::Identity(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p)));
  const MatrixL perm = qr.colsPermutation();
  const MatrixL cov_scaled = perm * (rinv * rinv.transpose()) * perm.transpose();

  const VectorL resid = b - a * c_scaled;
  long double rss = resid.squaredNorm();
  const long double s2 = f.dof > 0 ? rss / static_cast<long double>(f.dof) : 0.0L;
  f.residual_std = static_cast<double>(std::sqrt(s2));
  const long double factor = f.weighted ? 1.0L : s2;
  f.coefficients.resize(p);
  f.std_uncertainty.resize(p);
  f.covariance.resize(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));
  for (std::size_t j = 0; j < p; ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    f.coefficients[j] = static_cast<double>(c_scaled(jj) / scale(jj));
    for (std::size_t k = 0; k < p; ++k) {
      const auto kk = static_cast<Eigen::Index>(k);
      f.covariance(jj, kk) =
          static_cast<double>(factor * cov_scaled(jj, kk) / (scale(jj) * scale(kk)));
    }
    f.std_uncertainty[j] = std::sqrt(std::max(0.0, f.covariance(jj, jj)));
  }
  f.residuals.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    long double fit_value = 0.0L;
    for (std::size_t j = p; j-- > 0;) {
      fit_value = fit_value * static_cast<long double>(x[i]) +
                  c_scaled(static_cast<Eigen::Index>(j)) / scale(static_cast<Eigen::Index>(j));
    }
    f.residuals[i] = static_cast<double>(static_cast<long double>(y[i]) - fit_value);
  }
  f.usable = true;
  return f;
}

std::string conditioning_warning(double condition) {
  if (!(condition > kIllConditioned)) return "";
  return "the design is ill-conditioned (condition number " + format_number(condition) +
         " after column scaling): the coefficients may have lost about " +
         std::to_string(static_cast<int>(std::log10(condition))) +
         " significant digits; choose points that separate the terms better, or fewer terms";
}

double log_relative_error(double value, double certified) {
  const double diff = std::abs(value - certified);
  if (diff == 0.0) return 15.0;
  const double lre = certified == 0.0 ? -std::log10(diff) : -std::log10(diff / std::abs(certified));
  return std::min(15.0, lre);
}

// [JCGM100] eq. (13) over the coefficients: u^2(y(x)) = a^T V a, a_j = x^j.
Prediction predict(const PolynomialFit& f, double x) {
  if (!f.usable) throw Error("no prediction from a fit that is not usable: " + f.reason);
  const auto m = static_cast<Eigen::Index>(f.coefficients.size());
  Eigen::VectorXd a(m);
  double power = 1.0;
  for (Eigen::Index j = 0; j < m; ++j, power *= x) a(j) = power;
  Prediction p;
  p.x = x;
  for (Eigen::Index j = m - 1; j >= 0; --j) p.value = p.value * x + f.coefficients[j];
  p.std_uncertainty = std::sqrt(std::max(0.0, a.dot(f.covariance * a)));
  if (!f.weighted && f.dof > 0) {
    p.new_observation_std_uncertainty = std::hypot(p.std_uncertainty, f.residual_std);
  }
  return p;
}

// [JCGM100] eq. (14): r(x_i, x_j) = u(x_i, x_j) / (u(x_i) u(x_j)).
Eigen::MatrixXd coefficient_correlation(const PolynomialFit& f) {
  const Eigen::Index m = f.covariance.rows();
  Eigen::MatrixXd r(m, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j < m; ++j) {
      const double d = std::sqrt(f.covariance(i, i) * f.covariance(j, j));
      r(i, j) = i == j ? 1.0 : (d > 0.0 ? f.covariance(i, j) / d : 0.0);
    }
  }
  return r;
}

}  // namespace accelcal::fit
