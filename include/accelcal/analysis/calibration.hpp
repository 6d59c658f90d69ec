// The analysis of a calibration, whatever front end asks for it: tumble data and the plan it was
// measured under (from files, or a stored run with its stored plan) in; the fitted runs with
// their uncertainty, per unit and set point the mean with its own, and the station's budget out.
// `accelcal fit`, `budget`, `report` and `run` are thin layers over analyse().
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "accelcal/analysis/budget.hpp"
#include "accelcal/analysis/json.hpp"
#include "accelcal/analysis/tumble_fit.hpp"
#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/calibration/plan.hpp"
#include "accelcal/io/tumble_data.hpp"

namespace accelcal::analysis {

struct AnalysisOptions {
  /// How to fit. With a plan, its R, theta0, g and mounting replace these settings' own
  /// (use_plan), unless keep_fit_settings.
  FitSettings fit;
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

struct CalibrationAnalysis {
  FitSettings settings;  ///< as used (its plan points into the caller's plan)
  FitReport fit;
  /// The station's budget: with a plan when every run is a four-point run.
  std::optional<BudgetReport> budget;
  std::optional<UnitMonteCarlo> unit_monte_carlo;
  /// Every run usable.
  bool usable() const;
};

/// Analyses `data` under `plan` (may be null: coefficients only, with the residuals' u for an
/// N-position fit). `plan` must outlive the result. Throws accelcal::Error on bad input.
CalibrationAnalysis analyse(const io::TumbleData& data, const calibration::Plan* plan,
                            const AnalysisOptions& options);

/// The station's budget of `data` under `plan` (the analysis's, which every run's fit shares).
/// Throws accelcal::Error naming the run that is not usable, or saying the runs are not
/// four-point runs (their uncertainty is then in the fit).
BudgetReport station_budget(const io::TumbleData& data, const calibration::Plan& plan,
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

/// The document of the analysis, as the report embeds it (docs/json.md, "report"): `fit` and,
/// with a budget, `budget` as `accelcal fit --json` and `accelcal budget --json` write them.
Json fit_document(const io::TumbleData& data, const CalibrationAnalysis& a);
Json budget_document(const calibration::Plan& plan, const calibration::Catalogue& catalogue,
                     const CalibrationAnalysis& a);

/// What a report is of and what it holds: each part as its command writes it.
struct ReportParts {
  std::string source;          ///< what the report is of, e.g. "run 3 in runs.db"
  Json identification;         ///< object: station, run_id, instruments, ... (may be empty)
  Json fit;                    ///< fit_document
  Json budget = nullptr;       ///< budget_document, or null
  Json allan = nullptr;        ///< allan_json, or null
  Json temperature = nullptr;  ///< temperature_section, or null
  Json turn_on = nullptr;      ///< turn_on_section, or null
  /// A run of another static test instead of tumbles (fit null): its key (warm_up,
  /// bias_stability, threshold) and document (static_test_section).
  std::string static_key;
  Json static_test = nullptr;
  /// A stored run's status (store::to_string): a report of a run that is not complete says so
  /// in its title and on every page. Empty for a data file.
  std::string run_status;
  /// Whether the report's results may be used: its static test's verdict, else every fitted
  /// run usable. What `accelcal report` exits with.
  bool usable() const;
};

/// The report's document (docs/json.md, "report"): its parts with a title and a date. The HTML
/// report is rendered from it.
Json report_document(ReportParts parts, const std::string& version);

}  // namespace accelcal::analysis
