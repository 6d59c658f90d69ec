// Fit results as text for a terminal: the tables `accelcal fit`, `run` and `demo` print (their
// JSON is written by accelcal/analysis/analysis_json.hpp).
#pragma once

#include <ostream>
#include <string>

#include "accelcal/analysis/calibration.hpp"
#include "accelcal/analysis/tumble_fit.hpp"
#include "accelcal/io/tumble_data.hpp"

namespace accelcal::analysis {

void print_fit_table(std::ostream& out, const FitResult& report, model::Mounting mounting);
/// The standard uncertainty of every coefficient per run and where it came from (nothing when
/// no run has one).
void print_uncertainty_table(std::ostream& out, const FitResult& report);
void print_summary_table(std::ostream& out, const FitResult& report);

/// What `accelcal fit` prints of a calibration's fit: the data and the settings (`method` as
/// asked: auto, four-point or n-position), the fit, uncertainty and repeatability tables, the
/// N-position fits' warnings and unidentified terms, and what four points cannot separate.
void print_calibration_fit(std::ostream& out, const io::TumbleData& data,
                           const CalibrationResult& result, const std::string& method);

}  // namespace accelcal::analysis
