// Fit results as text for a terminal: the tables `accelcal fit`, `run` and `demo` print (their
// JSON is written by accelcal/analysis/analysis_json.hpp).
#pragma once

#include <ostream>

#include "accelcal/analysis/tumble_fit.hpp"

namespace accelcal::analysis {

void print_fit_table(std::ostream& out, const FitResult& report, model::Mounting mounting);
/// The standard uncertainty of every coefficient per run and where it came from (nothing when
/// no run has one).
void print_uncertainty_table(std::ostream& out, const FitResult& report);
void print_summary_table(std::ostream& out, const FitResult& report);

}  // namespace accelcal::analysis
