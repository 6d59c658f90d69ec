#include "accelcal/stats/variance_test.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>

#include "accelcal/core/check.hpp"

namespace accelcal::stats {

const char* to_string(SpreadVerdict v) {
  switch (v) {
    case SpreadVerdict::consistent:
      return "consistent";
    case SpreadVerdict::more_than_predicted:
      return "more_than_predicted";
    case SpreadVerdict::less_than_predicted:
      return "less_than_predicted";
  }
  return "consistent";
}

VarianceTest chi_square_variance_test(double observed_s, std::size_t n, double predicted_sd,
                                      double alpha) {
  if (n < 2) throw Error("a variance test needs at least 2 observations, got " + std::to_string(n));
  check::non_negative(observed_s, "observed standard deviation");
  check::positive(predicted_sd, "predicted standard deviation");
  if (!(alpha > 0.0 && alpha < 1.0))
    throw Error("alpha must lie in (0, 1), got " + format_number(alpha));
  VarianceTest t;
  t.n = n;
  t.observed_s = observed_s;
  t.predicted_sd = predicted_sd;
  t.alpha = alpha;
  t.dof = static_cast<double>(n - 1);
  t.statistic = t.dof * (observed_s / predicted_sd) * (observed_s / predicted_sd);
  const boost::math::chi_squared_distribution<double> chi2(t.dof);
  const double lower = boost::math::cdf(chi2, t.statistic);
  const double upper = boost::math::cdf(boost::math::complement(chi2, t.statistic));
  t.p_value = std::min(1.0, 2.0 * std::min(lower, upper));
  if (t.p_value < alpha) {
    t.verdict =
        upper < lower ? SpreadVerdict::more_than_predicted : SpreadVerdict::less_than_predicted;
  }
  return t;
}

// [NISTeHandbook] §7.2.3.1: (n − 1) s² / σ² is chi-square with n − 1 degrees of freedom.
SdInterval sd_confidence_interval(double s, double dof, double confidence) {
  if (!(dof >= 1.0)) throw Error("a standard deviation's interval needs dof >= 1");
  check::non_negative(s, "standard deviation");
  if (!(confidence > 0.0 && confidence < 1.0))
    throw Error("the confidence must lie in (0, 1), got " + format_number(confidence));
  const boost::math::chi_squared_distribution<double> chi2(dof);
  const double alpha = 1.0 - confidence;
  const double hi_q = boost::math::quantile(chi2, 1.0 - alpha / 2.0);
  const double lo_q = boost::math::quantile(chi2, alpha / 2.0);
  return {s * std::sqrt(dof / hi_q), s * std::sqrt(dof / lo_q)};
}

}  // namespace accelcal::stats
