// Output of fit results: tables for people, JSON for machines (docs/json.md).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

#include "tumble_fit.hpp"

namespace accelcal::cli {

using Json = nlohmann::ordered_json;

/// A reference value compared with the fit: its index among reported_quantities, or empty when
/// the file's reference quantity is not one the fit reports (delta_o with the PA mounting).
std::optional<std::size_t> reference_quantity_index(const io::ReferenceValue& ref,
                                                    model::Mounting mounting);

/// A number as JSON, or null when absent.
Json json_number(const std::optional<double>& v);

Json summary_json(const QuantitySummary& s);
Json fit_json(const RunFit& f);
Json fit_report_json(const io::TumbleData& data, const FitSettings& settings,
                     const FitReport& report);

void print_fit_table(std::ostream& out, const FitReport& report, model::Mounting mounting);
/// The standard uncertainty of every coefficient per run and where it came from (nothing when
/// no run has one).
void print_uncertainty_table(std::ostream& out, const FitReport& report);
void print_summary_table(std::ostream& out, const FitReport& report);

}  // namespace accelcal::cli
