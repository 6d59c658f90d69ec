// Turn-on to turn-on repeatability ([GJB1037A], [IEEE1293] §12.3): a unit power-cycled before
// each run, each run a four-point tumble; the bias and the scale factor of every turn-on, their
// spread across turn-ons, and the part of it the turn-ons cause, separated from what the run's
// own readings scatter ([ISO5725-2] §7.4: the between-group variance less the within-group part).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/analysis/calibration.hpp"
#include "accelcal/analysis/tumble_fit.hpp"
#include "accelcal/io/tumble_data.hpp"

namespace accelcal::analysis {

/// One coefficient across the turn-ons, in its reported unit (k1_mA_per_g, k0_ug).
struct TurnOnQuantity {
  std::string key;
  std::vector<double> values;  ///< one per turn-on (usable run), in run order
  double mean = 0.0;
  double s_between = 0.0;  ///< experimental standard deviation of the values, divisor n − 1
  /// The standard deviation a turn-on's value has from its own readings' scatter alone.
  double s_in_run = 0.0;
  /// The turn-on to turn-on standard deviation: sqrt(max(0, s_between² − s_in_run²)).
  double sigma_turn_on = 0.0;
  /// Its 95 % interval, from the chi-square interval of s_between with n − 1 degrees of freedom
  /// less the in-run part (whose own uncertainty is neglected: it is the smaller).
  double sigma_lower = 0.0, sigma_upper = 0.0;
  /// For the scale factor, sigma_turn_on relative to the mean, ppm; else empty.
  std::optional<double> sigma_turn_on_ppm;
};

struct TurnOnRepeatability {
  std::string unit;
  int turn_ons = 0;
  std::vector<long> runs;
  std::vector<TurnOnQuantity> quantities;  ///< k0_ug, k1_mA_per_g
  bool usable = false;
  std::string reason;  ///< why not usable
  std::vector<std::string> notes;
};

/// From the runs of `data` (one unit; each run after a turn-on) and their four-point fits with
/// the output resistance `resistance_ohm` (outputs in V). Fewer than three usable runs, or runs
/// that are not four-point tumbles, give a result that says it is not usable and why.
TurnOnRepeatability turn_on_repeatability(const io::TumbleData& data, const FitResult& fits,
                                          double resistance_ohm, double gravity_g);

}  // namespace accelcal::analysis
