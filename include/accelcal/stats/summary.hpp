// Type A summary of repeated results ([JCGM100] 4.2).
#pragma once

#include <cstddef>
#include <optional>
#include <span>

namespace accelcal::stats {

struct Summary {
  std::size_t n = 0;
  double mean = 0.0;
  /// Experimental standard deviation s, divisor n - 1 ([JCGM100] eq. (4)); absent for n = 1.
  std::optional<double> s;
  /// Experimental standard deviation of the mean s / sqrt(n) ([JCGM100] eq. (5)); absent for n = 1.
  std::optional<double> s_mean;
  double min = 0.0;
  double max = 0.0;
  double range = 0.0;
  /// Degrees of freedom of s, n - 1.
  std::size_t dof() const { return n - 1; }
};

/// Summarises observations. Throws accelcal::Error if empty or if any value is not finite.
Summary summarize(std::span<const double> values);

/// The population standard deviation, divisor n. Not a GUM estimate: offered only to compare
/// with sources that used it, and labelled as such wherever shown. Throws on empty input.
double population_std_deviation(std::span<const double> values);

}  // namespace accelcal::stats
