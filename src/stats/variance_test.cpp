#include "accelcal/stats/variance_test.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>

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

}  // namespace accelcal::stats
