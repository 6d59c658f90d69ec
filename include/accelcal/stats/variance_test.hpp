// Whether an observed spread is what a predicted standard deviation explains: the two-sided
// chi-square test of a variance (e.g. NIST/SEMATECH e-Handbook of Statistical Methods, 7.2.3.1).
#pragma once

#include <cstddef>
#include <string>

namespace accelcal::stats {

enum class SpreadVerdict { consistent, more_than_predicted, less_than_predicted };

const char* to_string(SpreadVerdict v);

struct VarianceTest {
  std::size_t n = 0;
  double observed_s = 0.0;    ///< s with divisor n - 1
  double predicted_sd = 0.0;  ///< sigma under the hypothesis
  double statistic = 0.0;     ///< (n - 1) s^2 / sigma^2, chi-square with n - 1 dof if it holds
  double dof = 0.0;
  double p_value = 0.0;  ///< two-sided: 2 min(F(X), 1 - F(X))
  double alpha = 0.05;
  SpreadVerdict verdict = SpreadVerdict::consistent;
};

/// Tests H0: the population standard deviation is `predicted_sd`, from n >= 2 observations with
/// experimental standard deviation `observed_s`, at significance alpha. Throws accelcal::Error
/// for n < 2, a non-positive predicted_sd, a negative s, or alpha outside (0, 1).
VarianceTest chi_square_variance_test(double observed_s, std::size_t n, double predicted_sd,
                                      double alpha = 0.05);

/// The two-sided confidence interval of a population standard deviation from an experimental
/// one `s` with `dof` degrees of freedom (normal data): sqrt(dof s² / χ²) at the chi-square
/// quantiles 1 − α/2 and α/2 ([NISTeHandbook] §7.2.3.1). Throws accelcal::Error for dof < 1,
/// s < 0 or a confidence outside (0, 1).
struct SdInterval {
  double lower = 0.0;
  double upper = 0.0;
};
SdInterval sd_confidence_interval(double s, double dof, double confidence = 0.95);

}  // namespace accelcal::stats
