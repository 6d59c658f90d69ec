// A stored run against the unit's calibration before it: a K1 that moved by more than the two
// calibrations' uncertainties allow is said, not passed silently (a mislabelled column, another
// resistor, a damaged unit).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/analysis/calibration.hpp"
#include "accelcal/analysis/tumble_fit.hpp"
#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/campaign/stored_run.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::campaign {

/// K1 of one set point now and at the unit's previous calibration.
struct CalibrationComparison {
  std::string unit;
  std::optional<double> temperature_C;  ///< the set point (none: no chamber)
  long previous_run = 0;                ///< its id in the database
  std::string previous_started_utc;
  double k1_mA_per_g = 0.0;  ///< the mean of this run's runs
  double previous_k1_mA_per_g = 0.0;
  /// The expanded uncertainties of the two means, when both runs have a plan.
  std::optional<double> expanded_uncertainty;
  std::optional<double> previous_expanded_uncertainty;
  std::optional<double> normalised_error;  ///< E_n, when both have their U
  double relative_change = 0.0;            ///< (K1 - K1_before) / K1_before
  bool consistent = true;  ///< E_n <= 1; without U, a change of at most kGrossChange
};

/// Without uncertainties only a gross change is told: more than this part of K1.
inline constexpr double kGrossChange = 0.01;

/// The unit's previous calibration in `db`: the latest complete run before `run` (a smaller id)
/// of the same unit, analysed under its own stored plan; one comparison per set point the two
/// share (within 1 degC). Empty when there is none, or when it cannot be analysed.
/// A previous run without a plan (an import) is fitted with this analysis's settings (its R,
/// theta0, g and mounting), the same station assumed.
std::vector<CalibrationComparison> compare_with_last_calibration(
    const store::Store& db, const StoredRun& run, const analysis::CalibrationResult& now,
    const calibration::Catalogue& catalogue);

/// A warning for each comparison that is not consistent, added to `report.warnings`.
void add_last_calibration_warnings(const std::vector<CalibrationComparison>& comparisons,
                                   analysis::FitResult& report);

/// A stored run analysed as analyse() does (under `plan`, which must outlive the result; null:
/// coefficients only), its fit's warnings including the comparison with the unit's last
/// calibration: what `fit`, `report` and `run` do with a run of the database.
analysis::CalibrationResult analyse_stored_run(const store::Store& db, const StoredRun& run,
                                               const calibration::Plan* plan,
                                               const analysis::AnalysisOptions& options,
                                               const calibration::Catalogue& catalogue);

}  // namespace accelcal::campaign
