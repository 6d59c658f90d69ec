// From a tumble data file to fitted coefficients and their repeatability: the analysis behind
// `accelcal fit` and `accelcal demo`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/fit/four_point.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/stats/summary.hpp"

namespace accelcal::cli {

struct FitSettings {
  /// Sampling resistor, ohm; required when the outputs are voltages.
  std::optional<double> resistance_ohm;
  fit::FourPointOptions options;
};

struct RunFit {
  std::string unit;
  long run = 0;
  fit::FourPointResult result;
  std::vector<io::ReferenceValue> references;
};

/// One reported quantity's Type A summary over the usable runs of a unit.
struct QuantitySummary {
  std::string unit;
  std::string quantity;  ///< JSON key of the quantity, e.g. k1_mA_per_g
  stats::Summary summary;
  double population_std_deviation = 0.0;  ///< divisor n; shown only where asked for
};

struct FitReport {
  std::vector<RunFit> fits;
  std::vector<QuantitySummary> summaries;
};

/// The four outputs of a run as currents (A), matched to 0/90/180/270 deg. Throws
/// accelcal::Error naming the file, line and field for an angle off the four positions, two
/// angles on one position, or a missing position.
fit::FourPointOutputs four_point_outputs(const io::TumbleRun& run, double amperes_per_output_unit,
                                         double angle_tolerance_deg);

/// Fits every run and summarises every unit. Throws accelcal::Error on bad input.
FitReport fit_tumble_data(const io::TumbleData& data, const FitSettings& settings);

/// Name and scale of a reported quantity: the JSON key and the factor from SI.
struct ReportedQuantity {
  const char* key;    ///< e.g. k1_mA_per_g
  const char* label;  ///< e.g. K1 (mA/g)
  double from_si;
};

/// The four reported quantities, in report order, for a mounting (delta_o or delta_p).
std::vector<ReportedQuantity> reported_quantities(model::Mounting mounting);

/// The value of reported quantity `index` (as ordered by reported_quantities) in its unit.
double reported_value(const fit::FourPointResult& r, std::size_t index);

}  // namespace accelcal::cli
