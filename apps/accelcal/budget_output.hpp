// Tables of the station's budget (`accelcal budget`, the demo); its JSON is written by the
// analysis library (accelcal/analysis/analysis_json.hpp).
#pragma once

#include <ostream>

#include "accelcal/analysis/budget.hpp"

namespace accelcal::cli {

void print_budget_report(std::ostream& out, const calibration::Plan& plan,
                         const analysis::BudgetResult& report);

/// The repeatability table alone (used by the demo).
void print_spread_table(std::ostream& out, const analysis::BudgetResult& report);

}  // namespace accelcal::cli
