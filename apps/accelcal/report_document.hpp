// The document `accelcal report` renders (docs/json.md, "report"): the fit and budget records
// the other commands write, with the report's identification around them. The HTML report is
// rendered from it, so its numbers are these.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include "accelcal/core/file.hpp"

#include "accelcal/calibration/plan.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "allan_analysis.hpp"

namespace accelcal::cli {

using ReportJson = nlohmann::ordered_json;

struct ReportParts {
  std::string source;           ///< what the report is of, e.g. "run 3 in runs.db"
  ReportJson identification;    ///< object: station, run_id, instruments, ... (may be empty)
  ReportJson fit;               ///< `accelcal fit --json`
  ReportJson budget = nullptr;  ///< `accelcal budget --json` with its monte_carlo, or null
  ReportJson allan = nullptr;   ///< `accelcal allan --json`, or null
};

ReportJson report_document(ReportParts parts);

/// The fit and, for four-point runs, the budget with Monte Carlo (`trials`, `seed`) of `data`
/// under `plan`: the parts `accelcal run` stores, plus the Monte Carlo the report charts.
void evaluate_for_report(const calibration::Plan& plan, const calibration::Catalogue& catalogue,
                         const io::TumbleData& data, std::uint64_t trials, std::uint64_t seed,
                         ReportParts& parts);

/// Writes the HTML report of `doc` to `path`, whole or not at all, never over an input
/// (file::write_output).
void write_report_html(const ReportJson& doc, const std::string& path,
                       const file::OutputOptions& options);

}  // namespace accelcal::cli
