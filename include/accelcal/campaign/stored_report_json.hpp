// A calibration report's parts and a stored run's preliminary fit, as every front end makes them
// (`accelcal report`, `fit --partial`, the web view of `accelcal serve`), so that each shows the
// same numbers.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "accelcal/analysis/allan.hpp"
#include "accelcal/analysis/allan_json.hpp"
#include "accelcal/analysis/calibration.hpp"
#include "accelcal/analysis/calibration_json.hpp"
#include "accelcal/analysis/static_tests.hpp"
#include "accelcal/analysis/static_tests_json.hpp"
#include "accelcal/analysis/turn_on_json.hpp"
#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/calibration/plan.hpp"
#include "accelcal/campaign/static_tests_json.hpp"
#include "accelcal/campaign/stored_run.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::campaign {

using analysis::Json;

struct ReportOptions {
  std::uint64_t monte_carlo_trials = 200000;  ///< of the budget at the first unit's readings
  std::uint64_t seed = 1;
  double reference_C = 25.0;  ///< of a temperature campaign's coefficients
};

/// The fit, the budget (with Monte Carlo) and the temperature section of `data` under `plan`
/// into `parts`. With `db` and `run` (the stored run `data` is of), the fit is also compared
/// with the unit's last calibration. Throws accelcal::Error on bad input.
void evaluate_report(const calibration::Plan& plan, const calibration::Catalogue& catalogue,
                     const io::TumbleData& data, const ReportOptions& options,
                     analysis::ReportParts& parts, const store::Store* db = nullptr,
                     const StoredRun* run = nullptr);

/// The report's parts of a data file's runs `data` under `plan` (read from `plan_file`): what
/// `accelcal report --data FILE --plan PLAN` renders.
analysis::ReportParts file_report_parts(const calibration::Plan& plan, const std::string& plan_file,
                                        const io::TumbleData& data,
                                        const calibration::Catalogue& catalogue,
                                        const ReportOptions& options);

/// The same with the plan read from `plan_file` (calibration::read_plan's errors).
analysis::ReportParts file_report_parts(const std::string& plan_file, const io::TumbleData& data,
                                        const calibration::Catalogue& catalogue,
                                        const ReportOptions& options);

/// The report's Allan section (docs/json.md, "report"): allan_json of the record, with
/// `record_unit` for its chart (the request's unit, else "record unit").
Json report_allan_section(const analysis::AllanFileOptions& request);

/// The report's parts of stored run `run_id` under its stored plan (or `override_plan`, read from
/// that file): what `accelcal report --run N --db DB` renders. Throws accelcal::Error for an
/// unknown run, one without readings or without a plan, or one that is not complete enough to fit.
analysis::ReportParts stored_report_parts(const store::Store& db, long run_id,
                                          const calibration::Catalogue& catalogue,
                                          const ReportOptions& options,
                                          const std::string& override_plan = "");

/// What to fit of a stored run, and how.
struct StoredFitOptions {
  /// Of a run still going (or interrupted), its complete tumbles only; the document then
  /// carries "preliminary" (the run's status and the tumbles left out).
  bool partial = false;
  std::string override_plan;  ///< a plan file to fit under instead of the stored plan
  /// A front end's own settings over the plan's (`accelcal fit --resistance-ohm`, ...), applied
  /// after use_plan; settings.plan says whether there is a plan. May be empty.
  std::function<void(analysis::FitOptions&)> adjust;
};

/// A stored run's fit as `accelcal fit --db DB --run N [--partial] --json` writes it and the web
/// view shows it: every tumble of a complete run, or with partial the complete ones.
struct StoredFit {
  std::unique_ptr<const StoredRun> run;  ///< the data fitted; the analysis points into its plan
  /// The stored plan with the front end's settings over it (R, theta0, g, the mounting), when
  /// they differ from the plan's: the fit and the uncertainty model then read this one plan.
  std::unique_ptr<const calibration::Plan> overridden;
  store::RunRecord record;
  analysis::CalibrationResult analysis;
  Json document;                      ///< fit_document, with "preliminary" when partial
  std::vector<std::string> left_out;  ///< tumbles not fitted, with partial
  bool usable = false;                ///< every fitted tumble usable
};
/// What a fit document carries under "preliminary" for a run's complete tumbles: the run's
/// status and the tumbles left out.
Json preliminary_json(const store::RunRecord& record, const std::vector<std::string>& left_out);

/// "preliminary: run N is STATUS; its K complete tumble(s) fitted[, left out:]" and a line for
/// each tumble left out: what a front end says of a partial fit (StoredFitOptions::partial).
std::string preliminary_text(long run_id, const StoredFit& fit);

/// Under the run's stored plan (or options.override_plan) and the fit's default settings.
/// Throws accelcal::Error as load_stored_run and analyse_stored_run do, and (partial) when no
/// tumble is complete.
StoredFit stored_fit(const store::Store& db, long run_id, const calibration::Catalogue& catalogue,
                     const StoredFitOptions& options);

/// A complete run's results, as they are stored with it when the run ends (`accelcal run`, or any
/// front end that drives a campaign): a warm-up, bias stability or threshold run's analysis; else
/// the fit with the instruments' uncertainty, for four-point runs the budget, for a turn-on test
/// its section, each saved under its key (fit, budget, turn_on_repeatability).
struct FinishedRun {
  std::unique_ptr<const StoredRun> run;  ///< held apart: the analysis points into its plan
  std::optional<StaticTestSection> static_test;
  std::optional<analysis::CalibrationResult> calibration;  ///< when not a static test
  Json fit = nullptr;                                      ///< fit_document of the calibration
  Json turn_on = nullptr;                                  ///< turn_on_section, or null
  const calibration::Plan& plan() const;  ///< the stored plan it was analysed under
  /// The static test's verdict, else every fitted run usable.
  bool usable() const;
};

/// Analyses stored run `run_id` under its stored plan and saves the results with it. Throws
/// accelcal::Error as load_stored_run and analyse_stored_run do, and for a run without a plan.
FinishedRun store_finished_run(store::Store& db, long run_id,
                               const calibration::Catalogue& catalogue);

/// `accelcal run --json` at the end of a complete run: its id, "complete", and the static
/// test's document under its key, or the fit with the turn-on repeatability.
Json finished_run_json(long run_id, const FinishedRun& done);

/// What `accelcal run` prints at the end of a complete run: the static test's results, or the
/// fit, uncertainty and repeatability tables with the turn-on repeatability.
void print_finished_run(std::ostream& out, long run_id, const FinishedRun& done);

/// Where a run that stopped before its end stands, and the command that resumes it.
struct StoppedRun {
  long run_id = 0;
  store::RunStatus status = store::RunStatus::interrupted;
  std::string reason;
  std::optional<long> readings;  ///< stored; none when the database cannot be reached
  long planned_readings = 0;
  std::string resume;  ///< "accelcal run --resume N --db DB"
};

/// The stopped run `run` with `status` for `reason`: its readings counted where `db` answers,
/// since the advice to resume holds even with the database gone.
StoppedRun stopped_run(const store::Store& db, const store::RunRecord& run, store::RunStatus status,
                       const std::string& reason);

/// `accelcal run --json` of a stopped run: run_id, status, reason, readings (null when not
/// known), planned_readings and resume.
Json stopped_run_json(const StoppedRun& r);

/// "accelcal: run N interrupted after M of P readings: REASON", and how to resume it.
void print_stopped_run(std::ostream& out, const StoppedRun& r);

}  // namespace accelcal::campaign
