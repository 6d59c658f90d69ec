// From a tumble data file to fitted coefficients and their repeatability: the analysis behind
// `accelcal fit` and `accelcal demo`.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "accelcal/calibration/plan.hpp"
#include "accelcal/calibration/station_model.hpp"
#include "accelcal/fit/four_point.hpp"
#include "accelcal/fit/n_position.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/stats/summary.hpp"

namespace accelcal::cli {

enum class FitMethod { automatic, four_point, n_position };

struct FitSettings {
  /// Sampling resistor, ohm; required when the outputs are voltages.
  std::optional<double> resistance_ohm;
  fit::FourPointOptions options;
  /// automatic: N-position least squares for runs of 8 or more positions, else the four-point
  /// closed form (strict about its positions).
  FitMethod method = FitMethod::automatic;
  std::vector<fit::Term> terms;  ///< N-position terms; empty: the largest identifiable set
  /// The station's plan: each run's coefficients then also get their uncertainty from the
  /// instruments, through the uncertainty engine, and that is the one used. The plan supplies
  /// R, theta0, g and the default mounting.
  const calibration::Plan* plan = nullptr;
};

/// A reported value: its JSON key (with its unit, e.g. k1_mA_per_g) and value in that unit.
struct KeyedValue {
  std::string key;
  double value = 0.0;
  std::optional<double> std_uncertainty;  ///< the one used (RunFit::uncertainty_basis)
  std::optional<double> u_residuals;      ///< from the residuals of an N-position fit
  std::optional<double> u_instruments;    ///< from the plan's instruments
};

/// Forward against reverse sequence at the same angles: (I_reverse - I_forward) / K1.
struct SequenceHysteresis {
  std::size_t pairs = 0;
  double largest_ug = 0.0;  ///< the largest in magnitude
  double at_angle_deg = 0.0;
  double mean_ug = 0.0;
};

struct RunFit {
  std::string unit;
  long run = 0;
  std::string method;  ///< four_point or n_position
  /// The run's mounting (the file's, else --mounting); for a run in both, the default.
  model::Mounting mounting = model::Mounting::output_axis_along_head;
  bool both_mountings = false;
  bool usable = false;
  std::string reason;
  /// Where std_uncertainty comes from: "instruments" (a plan was given), "residuals" (an
  /// N-position fit without a plan) or "none" (four points without a plan).
  std::string uncertainty_basis = "none";
  std::vector<KeyedValue> values;  ///< the reported coefficients, in report order
  fit::FourPointResult result;     ///< the four-point result (method four_point)
  std::optional<fit::NPositionResult> n_position;
  std::optional<SequenceHysteresis> hysteresis;  ///< when forward and reverse share angles
  std::vector<io::ReferenceValue> references;

  const KeyedValue* find(const std::string& key) const;
  /// output_axis_along_head, pendulous_axis_along_head or both.
  std::string mounting_name() const;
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

/// The four readings of a run in V for the station's measurement model, matched to 0, 90, 180
/// and 270 deg. Throws accelcal::Error for current files and for the position errors of
/// four_point_outputs.
calibration::RunReadings four_point_readings(const io::TumbleData& data, const io::TumbleRun& run);

/// Fits every run and summarises every unit. Throws accelcal::Error on bad input.
FitReport fit_tumble_data(const io::TumbleData& data, const FitSettings& settings);

/// Settings taken from a station's plan: R, theta0, g, the mounting, and the plan itself (so
/// that each run's uncertainty comes from the instruments). `plan` must outlive the settings.
void use_plan(FitSettings& settings, const calibration::Plan& plan);

/// true when every run took the four-point closed form (what the station budget models).
bool all_four_point(const FitReport& report);

/// Name and scale of a four-point reported quantity: the JSON key and the factor from SI.
struct ReportedQuantity {
  const char* key;  ///< e.g. k1_mA_per_g (its table heading: key_label)
  double from_si;
};

/// The four reported quantities, in report order, for a mounting (delta_o or delta_p).
std::vector<ReportedQuantity> reported_quantities(model::Mounting mounting);

/// The value of four-point quantity `index` (as ordered by reported_quantities) in its unit.
double reported_value(const fit::FourPointResult& r, std::size_t index);

/// The table heading of a key, e.g. "K3 (µg/g³)" for k3_ug_per_g3.
std::string key_label(const std::string& key);

}  // namespace accelcal::cli
