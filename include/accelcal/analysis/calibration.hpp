// The analysis of a calibration, whatever front end asks for it: tumble data and the plan it was
// measured under (from files, or a stored run with its stored plan) in; the fitted runs with
// their uncertainty, per unit and set point the mean with its own, and the station's budget out.
// `accelcal fit`, `budget`, `report` and `run` are thin layers over analyse().
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "accelcal/analysis/budget.hpp"
#include "accelcal/analysis/tumble_fit.hpp"
#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/calibration/plan.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/uncertainty/model_file.hpp"

namespace accelcal::analysis {

struct AnalysisOptions {
  /// How to fit. With a plan, its R, theta0, g and mounting replace these settings' own
  /// (use_plan), unless keep_fit_settings.
  FitOptions fit;
  bool keep_fit_settings = false;
  /// Monte Carlo trials of the budget: at nominal readings, at each run's readings and at the
  /// first unit's mean readings (the report's histogram); 0: none.
  std::uint64_t monte_carlo_trials = 0;
  std::uint64_t seed = 1;
  bool run_monte_carlo = true;   ///< also at each run's readings
  bool unit_monte_carlo = true;  ///< also at the first unit's mean readings
  /// Throws accelcal::Error naming the setting that is out of range.
  void validate() const;
};

/// Monte Carlo at one unit's mean readings: the distribution a report charts.
struct UnitMonteCarlo {
  std::string unit;
  std::optional<double> temperature_C;
  uncertainty::PropagationResult guf;  ///< the GUM result at the same readings
  uncertainty::MonteCarloResult mc;
};

struct CalibrationResult {
  FitOptions settings;  ///< as used (its plan points into the caller's plan)
  FitResult fit;
  /// The station's budget: with a plan when every run is a four-point run.
  std::optional<BudgetResult> budget;
  std::optional<UnitMonteCarlo> unit_monte_carlo;
  /// Every run usable.
  bool usable() const;
};

/// Analyses `data` under `plan` (may be null: coefficients only, with the residuals' u for an
/// N-position fit). `plan` must outlive the result. Throws accelcal::Error on bad input.
CalibrationResult analyse(const io::TumbleData& data, const calibration::Plan* plan,
                          const AnalysisOptions& options);

/// The station's budget of `data` under `plan` (the analysis's, which every run's fit shares).
/// Throws accelcal::Error naming the run that is not usable, or saying the runs are not
/// four-point runs (their uncertainty is then in the fit).
BudgetResult station_budget(const io::TumbleData& data, const calibration::Plan& plan,
                            const AnalysisOptions& options);

/// A measurement model file evaluated: the GUM result and, when asked, Monte Carlo.
struct ModelEvaluation {
  uncertainty::PropagationResult guf;
  std::optional<uncertainty::MonteCarloResult> monte_carlo;
};

/// Throws accelcal::Error naming the model's file for a model that cannot be evaluated.
ModelEvaluation evaluate_model(const uncertainty::ModelFile& model,
                               const uncertainty::PropagationOptions& options,
                               const std::optional<uncertainty::MonteCarloOptions>& monte_carlo);

}  // namespace accelcal::analysis
