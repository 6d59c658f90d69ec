// An uncertainty evaluation as text for a terminal: the tables `accelcal uncertainty`, `budget`
// and `demo` print (its JSON: accelcal/analysis/analysis_json.hpp).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "accelcal/uncertainty/model_file.hpp"
#include "accelcal/uncertainty/monte_carlo.hpp"
#include "accelcal/uncertainty/propagation.hpp"

namespace accelcal::analysis {

/// A value written to the resolution its uncertainty warrants (two digits of u and one guard);
/// trailing zeros are kept (they are significant) unless strip_zeros.
std::string format_with_uncertainty(double value, double u, bool strip_zeros = false);

void print_propagation(std::ostream& out, const uncertainty::ModelFile& model,
                       const uncertainty::PropagationOptions& options,
                       const uncertainty::PropagationResult& result);

/// The GUM and Monte Carlo results side by side, with the validation verdicts.
void print_monte_carlo(std::ostream& out, const uncertainty::PropagationResult& guf,
                       const uncertainty::MonteCarloResult& mc);

/// The results table (value, u_c, nu_eff, k, U, interval per output).
void print_propagation_results(std::ostream& out, const uncertainty::PropagationResult& result);

/// The budget table of one output (used by the demo too).
void print_budget_table(std::ostream& out, const uncertainty::OutputResult& r);

}  // namespace accelcal::analysis
