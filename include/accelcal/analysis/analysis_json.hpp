// The JSON documents of the analysis (docs/json.md), one writer per typed result: `--json` of
// fit, budget and uncertainty, what a station run stores with its readings, and the document
// the report is rendered from.
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/analysis/budget.hpp"
#include "accelcal/analysis/tumble_fit.hpp"
#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/calibration/plan.hpp"
#include "accelcal/uncertainty/model_file.hpp"
#include "accelcal/uncertainty/monte_carlo.hpp"
#include "accelcal/uncertainty/propagation.hpp"

namespace accelcal::analysis {

using Json = nlohmann::ordered_json;

/// A number as JSON, or null when absent.
Json json_number(const std::optional<double>& v);

/// A matrix as JSON, an array of its rows.
Json matrix_json(const Eigen::MatrixXd& m);

/// A reference value compared with the fit: its index among reported_quantities, or empty when
/// the file's reference quantity is not one the fit reports (delta_o with the PA mounting).
std::optional<std::size_t> reference_quantity_index(const io::ReferenceValue& ref,
                                                    model::Mounting mounting);

/// The site's gravity a document's results are per (docs/json.md, "gravity"): value and its
/// standard uncertainty in m/s^2 and g_n, origin, source, site, and what the coefficients are
/// per ("g_n" or "local_g").
Json gravity_json(const gravity::SiteGravity& g);

Json summary_json(const QuantitySummary& s);
Json fit_json(const RunFit& f);
/// `accelcal fit --json`.
Json fit_report_json(const io::TumbleData& data, const FitOptions& settings,
                     const FitResult& report);

/// `accelcal uncertainty --json` (and each budget of `accelcal budget --json`).
Json propagation_json(const uncertainty::ModelFile& model,
                      const uncertainty::PropagationOptions& options,
                      const uncertainty::PropagationResult& result);
Json propagation_json(const std::string& file, const std::string& title,
                      const std::vector<std::string>& file_warnings,
                      const uncertainty::PropagationOptions& options,
                      const uncertainty::PropagationResult& result);
Json monte_carlo_json(const uncertainty::MonteCarloResult& mc);

/// `accelcal budget --json`.
Json budget_json(const calibration::Plan& plan, const calibration::Catalogue& catalogue,
                 const BudgetResult& report);

}  // namespace accelcal::analysis
