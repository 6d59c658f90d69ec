// Polynomial least squares y = B0 + B1 x + ... + Bn x^n for calibration curves, robust on
// ill-conditioned designs.
//
// Method: the Vandermonde design with each column scaled to unit norm, factored by Householder
// QR with column pivoting in extended precision (long double), so that designs such as NIST's
// Wampler sets keep 10 or more significant digits; the coefficients' covariance is
// s^2 (R^T R)^-1, unscaled (or, with standard uncertainties of y given, (A^T W A)^-1).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace accelcal::fit {

struct PolynomialFit {
  bool usable = false;
  std::string reason;                   ///< why not usable (e.g. the design is rank deficient)
  std::vector<double> coefficients;     ///< B0 .. Bn
  std::vector<double> std_uncertainty;  ///< of each coefficient
  Eigen::MatrixXd covariance;
  std::vector<double> residuals;  ///< y - fit, in the order of the data
  double residual_std = 0.0;      ///< sqrt(sum of squared (weighted) residuals / dof)
  std::size_t dof = 0;            ///< n - (degree + 1)
  bool weighted = false;          ///< standard uncertainties of y were given
  double condition = 0.0;         ///< estimate of the scaled design's condition number
  /// Results that may have lost significance say so here (e.g. an ill-conditioned design).
  std::vector<std::string> warnings;
};

/// Designs whose column-scaled condition number exceeds this (half the digits of a double) are
/// flagged in the fit's warnings.
inline constexpr double kIllConditioned = 1e8;

/// The warning for a design of condition number `condition` (empty below kIllConditioned).
std::string conditioning_warning(double condition);

/// Fits a polynomial of `degree` (0 to 20) to (x, y). `u_y`, when given, holds the standard
/// uncertainty of each y (weights 1/u^2; all > 0). Throws accelcal::Error for mismatched or
/// non-finite data, too few points (n <= degree), or a degree out of range.
PolynomialFit fit_polynomial(std::span<const double> x, std::span<const double> y, int degree,
                             std::optional<std::span<const double>> u_y = std::nullopt);

/// The fitted curve at one x.
struct Prediction {
  double x = 0.0;
  double value = 0.0;            ///< B0 + B1 x + ... + Bn x^n
  double std_uncertainty = 0.0;  ///< of the value, from the coefficients' covariance
  /// Of one new observation at x: sqrt(u^2 + s^2), with s the residual standard deviation; only
  /// for an unweighted fit, whose residuals estimate the observations' scatter.
  std::optional<double> new_observation_std_uncertainty;
};

/// The curve of a usable fit at `x` (in the fit's own x, an offset already taken off): u^2 =
/// a^T V a with a = (1, x, ..., x^n), [JCGM100] eq. (13) over the correlated coefficients, which
/// for a line is eq. (H.15). Throws accelcal::Error for a fit that is not usable.
Prediction predict(const PolynomialFit& f, double x);

/// The coefficients' correlation matrix, r_ij = V_ij / (u_i u_j) ([JCGM100] eq. (14); H.3 gives
/// r(y1, y2) = -0.930 for its line).
Eigen::MatrixXd coefficient_correlation(const PolynomialFit& f);

/// The log relative error of a value against a certified one: -log10(|v - c| / |c|), or
/// -log10|v - c| for c = 0; capped at 15 (agreement to all digits of a double).
double log_relative_error(double value, double certified);

}  // namespace accelcal::fit
