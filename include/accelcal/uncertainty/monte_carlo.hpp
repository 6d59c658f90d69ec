// Propagation of distributions by Monte Carlo ([JCGM101] 7), fixed or adaptive (7.9), and the
// validation of the GUM uncertainty framework against it (8).
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "accelcal/uncertainty/expression.hpp"
#include "accelcal/uncertainty/input.hpp"
#include "accelcal/uncertainty/model_function.hpp"
#include "accelcal/uncertainty/propagation.hpp"

namespace accelcal::uncertainty {

struct MonteCarloOptions {
  std::uint64_t trials = 1'000'000;  ///< M for a fixed run
  std::uint64_t seed = 1;            ///< the same seed gives the same numbers, any thread count
  unsigned threads = 0;              ///< 0: all hardware threads
  double coverage_probability = 0.95;
  bool adaptive = false;  ///< [JCGM101] 7.9: batches until n_dig digits are stable
  int digits = 2;         ///< n_dig, significant digits of u(y) asked for (adaptive, 8)
  std::uint64_t max_trials = 50'000'000;  ///< the adaptive procedure stops here at the latest
  std::function<void(double)> progress;   ///< called with the fraction done, from one thread

  void validate() const;
};

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

/// Coverage intervals of [JCGM101] 7.7 from M output values, without sorting them all. Throws
/// accelcal::Error if there are too few values for p (M - q < 1) or a value is not finite.
/// `lo`/`hi` are the smallest and largest value.
struct CoverageIntervals {
  Interval symmetric;  ///< probabilistically symmetric: y_(r) and y_(r+q), 7.7.1
  Interval shortest;   ///< the shortest of all [y_(r), y_(r+q)], 7.7.2; the symmetric on a tie
};
CoverageIntervals coverage_intervals(std::span<const double> values, double p, double lo,
                                     double hi);

struct Histogram {
  double low = 0.0;   ///< left edge of the first bin
  double high = 0.0;  ///< right edge of the last bin
  std::vector<std::uint64_t> counts;
};

/// [JCGM101] 8: the GUM interval y +- U_p against the Monte Carlo probabilistically symmetric
/// interval, with the numerical tolerance delta of n_dig significant digits of u(y).
struct Validation {
  int digits = 2;
  double delta = 0.0;
  double guf_low = 0.0;
  double guf_high = 0.0;
  double d_low = 0.0;
  double d_high = 0.0;
  bool passed = false;
  std::string verdict;
};

struct MonteCarloOutput {
  std::string name;
  std::string unit;
  double mean = 0.0;             ///< y, the average of the model values ([JCGM101] 7.6)
  double std_uncertainty = 0.0;  ///< u(y), their standard deviation
  CoverageIntervals intervals;
  Histogram histogram;
  std::optional<Validation> validation;
};

struct MonteCarloResult {
  bool usable = true;
  std::string reason;  ///< why not usable (e.g. the model is not finite for some trials)
  std::uint64_t trials = 0;
  std::uint64_t seed = 0;
  unsigned threads = 0;
  double coverage_probability = 0.95;
  bool adaptive = false;
  bool converged = true;  ///< adaptive: the tolerance was met before max_trials
  std::uint64_t batches = 0;
  std::uint64_t batch_trials = 0;
  std::vector<MonteCarloOutput> outputs;
  Eigen::MatrixXd correlation;  ///< of the outputs' values
  std::vector<std::string> warnings;
};

/// The numerical tolerance of [JCGM101] 7.9.2: u written with n_dig significant digits as
/// c x 10^l gives delta = 10^l / 2.
double numerical_tolerance(double u, int digits);

/// Runs the Monte Carlo method. `expressions` are the outputs, their variable slots indexing
/// `inputs`. When `guf` is given, each output is validated against it ([JCGM101] 8), at the
/// Monte Carlo's coverage probability. Throws accelcal::Error for invalid options or inputs
/// Monte Carlo cannot draw.
MonteCarloResult run_monte_carlo(const std::vector<Input>& inputs,
                                 const std::vector<Correlation>& correlations,
                                 const std::vector<Expression>& expressions,
                                 const std::vector<std::string>& names,
                                 const std::vector<std::string>& units,
                                 const MonteCarloOptions& options,
                                 const PropagationResult* guf = nullptr);

/// The same for a model written in C++ (accelcal/uncertainty/model_function.hpp), evaluated one
/// trial at a time: slower than a model file's batch evaluation, for models such as the tumble
/// test's that solve a system rather than evaluate a formula.
MonteCarloResult run_monte_carlo(const std::vector<Input>& inputs,
                                 const std::vector<Correlation>& correlations,
                                 const ModelFunction& function,
                                 const std::vector<std::string>& names,
                                 const std::vector<std::string>& units,
                                 const MonteCarloOptions& options,
                                 const PropagationResult* guf = nullptr);

}  // namespace accelcal::uncertainty
