// A first-order transient y(t) = final + amplitude exp(-t / time_constant): a warm-up, a
// thermal settling. Least squares by variable projection: for a time constant the model is
// linear in final and amplitude, so that only the time constant is searched (a log-spaced grid,
// then Brent's method on its bracket), and the three parameters' covariance is
// s^2 (J^T J)^-1 from the Jacobian at the optimum ([GolubPereyra2003]).
#pragma once

#include <Eigen/Dense>
#include <span>
#include <string>
#include <vector>

namespace accelcal::fit {

struct ExponentialFit {
  bool usable = false;
  std::string reason;  ///< why not usable
  double final_value = 0.0;
  double amplitude = 0.0;  ///< y(0) - final
  double time_constant = 0.0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< of (final, amplitude, time constant)
  double residual_std = 0.0;                             ///< sqrt(RSS / (n - 3))
  std::size_t dof = 0;
  std::vector<double> residuals;
  double u_final() const { return std::sqrt(covariance(0, 0)); }
  double u_amplitude() const { return std::sqrt(covariance(1, 1)); }
  double u_time_constant() const { return std::sqrt(covariance(2, 2)); }
  /// The model at t.
  double at(double t) const;
};

/// Fits (t, y), t ascending, n >= 4. The time constant is sought between a tenth of the
/// smallest spacing and ten times the span of t; one at either end of that range (no transient
/// the record resolves) gives a fit that is not usable and says why. Throws accelcal::Error for
/// sizes that differ, fewer than 4 points or values that are not finite.
ExponentialFit fit_exponential(std::span<const double> t, std::span<const double> y);

}  // namespace accelcal::fit
