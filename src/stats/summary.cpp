#include "accelcal/stats/summary.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "accelcal/core/error.hpp"

namespace accelcal::stats {

namespace {

void require_finite_values(std::span<const double> values) {
  if (values.empty()) throw Error("no values to summarise");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw Error("value " + std::to_string(i + 1) + " is not a finite number");
    }
  }
}

// Two-pass mean and corrected sum of squares; the second pass's correction term removes the
// rounding error of the first mean [ChanGolubLeVeque1983], corrected two-pass.
struct Moments {
  double mean;
  double sum_sq;
};

Moments moments(std::span<const double> values) {
  const auto n = static_cast<double>(values.size());
  double sum = 0.0;
  for (double v : values) sum += v;
  const double first = sum / n;
  double dev = 0.0;
  double dev_sq = 0.0;
  for (double v : values) {
    const double d = v - first;
    dev += d;
    dev_sq += d * d;
  }
  return {first + dev / n, dev_sq - dev * dev / n};
}

}  // namespace

Summary summarize(std::span<const double> values) {
  require_finite_values(values);
  Summary r;
  r.n = values.size();
  const Moments m = moments(values);
  r.mean = m.mean;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  r.min = *lo;
  r.max = *hi;
  r.range = r.max - r.min;
  if (r.n > 1) {
    r.s = std::sqrt(std::max(0.0, m.sum_sq) / static_cast<double>(r.n - 1));
    r.s_mean = *r.s / std::sqrt(static_cast<double>(r.n));
  }
  return r;
}

double population_std_deviation(std::span<const double> values) {
  require_finite_values(values);
  const Moments m = moments(values);
  return std::sqrt(std::max(0.0, m.sum_sq) / static_cast<double>(values.size()));
}

}  // namespace accelcal::stats
