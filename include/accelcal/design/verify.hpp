// A design checked by simulation: its plan run `campaigns` times on the simulated station
// (accelcal/simulator/station_sim.hpp, in this process and in its own time), each campaign with
// the station's instruments drawn from their specifications as the budget models them (the
// systematic errors once per campaign, the random ones per run), analysed as `accelcal fit`
// analyses a run; the spread of the results and the fraction that lie within the predicted U of
// the simulated truth.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/design/design.hpp"
#include "accelcal/design/spec.hpp"

namespace accelcal::design {

struct VerifyOptions {
  std::size_t campaigns = 200;
  std::uint64_t seed = 1;
  /// Called after each campaign with the number done (may be empty).
  std::function<void(std::size_t done, std::size_t total)> progress;
  void validate() const;  ///< throws accelcal::Error naming the setting
};

/// One wanted coefficient over the simulated campaigns, in its reported unit.
struct Coverage {
  model::Coefficient coefficient = model::Coefficient::k1;
  std::string name, unit;
  double truth = 0.0;        ///< the simulated unit's
  double predicted_u = 0.0;  ///< the design's u of the mean of runs
  double predicted_U = 0.0;
  double mean_error = 0.0;  ///< mean of (result - truth)
  double spread = 0.0;      ///< standard deviation of the results (divisor n - 1)
  std::size_t within = 0;   ///< campaigns with |result - truth| <= predicted U
  double coverage = 0.0;    ///< within / campaigns
  double coverage_u = 0.0;  ///< its binomial standard uncertainty, sqrt(c (1 - c) / n)
  /// The same for the U each campaign's own analysis states.
  std::size_t within_stated = 0;
  double coverage_stated = 0.0;
  double mean_stated_U = 0.0;
};

struct VerifyResult {
  std::size_t campaigns = 0;
  double coverage_probability = 0.95;  ///< what U is meant to cover
  std::vector<Coverage> coefficients;  ///< one per target
  double station_time_s = 0.0;         ///< simulated, per campaign
};

/// Throws accelcal::Error when a campaign's analysis gives no result for a wanted coefficient
/// (naming the campaign and why).
VerifyResult verify_design(const DesignSpec& spec, const Design& design,
                           const calibration::Catalogue& catalogue, const VerifyOptions& options);

}  // namespace accelcal::design
