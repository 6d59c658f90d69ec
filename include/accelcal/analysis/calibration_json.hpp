// The documents of a calibration's analysis (docs/json.md, "report"): the fit and the budget as
// the report embeds them, and the report's whole document from its parts.
#pragma once

#include <string>

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/calibration.hpp"

namespace accelcal::analysis {

/// The document of the analysis, as the report embeds it (docs/json.md, "report"): `fit` and,
/// with a budget, `budget` as `accelcal fit --json` and `accelcal budget --json` write them.
Json fit_document(const io::TumbleData& data, const CalibrationResult& a);
Json budget_document(const calibration::Plan& plan, const calibration::Catalogue& catalogue,
                     const CalibrationResult& a);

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
