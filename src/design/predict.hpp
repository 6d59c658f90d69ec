// Inside the design module: a candidate's budget split the way the mean of runs uses it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/calibration/plan.hpp"
#include "accelcal/design/design.hpp"
#include "accelcal/design/spec.hpp"

namespace accelcal::design::detail {

/// A target's parts at one plan and position set, before the readings per position, the NPLC
/// and the runs are chosen.
struct TargetParts {
  double u_systematic = 0.0;
  double dof_systematic = 0.0;
  double u_random_instruments = 0.0;  ///< of one run, without the reading noise
  double u_per_noise_V = 0.0;  ///< the reading noise's part per volt of a position mean's noise
  Component dominant;
};

struct PositionSetParts {
  bool usable = false;
  std::string reason;  ///< why not (a wanted term not identified, a reading off the range)
  std::vector<std::string> fitted_terms;
  std::vector<TargetParts> targets;  ///< in the spec's target order
};

/// The budget of `plan` at `positions_deg` for the unit's expected readings, fitted with
/// `terms` (empty: the largest set the positions identify; ignored for the four-point tumble).
PositionSetParts position_set_parts(const DesignSpec& spec, const calibration::Plan& plan,
                                    const std::vector<double>& positions_deg,
                                    const std::vector<model::Coefficient>& terms);

/// The noise of a position's mean, V: the unit's white noise at the integration time and the
/// DMM's, over `samples`, and the unit's flicker floor, which does not average.
double position_noise_V(const DesignSpec& spec, const calibration::Plan& plan, double nplc,
                        int samples);

/// The prediction for `runs` runs, as analysis::mean_uncertainty takes the mean of runs.
Prediction predict(const Target& target, const TargetParts& parts, double noise_V, int runs,
                   const DesignSpec& spec, const calibration::Plan& plan);

}  // namespace accelcal::design::detail
