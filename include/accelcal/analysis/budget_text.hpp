// The station's budget as text for a terminal (`accelcal budget`, the demo); its JSON is written
// by accelcal/analysis/analysis_json.hpp.
#pragma once

#include <ostream>

#include "accelcal/analysis/budget.hpp"

namespace accelcal::analysis {

/// Each quantity once at the budget's readings, its K1 budget, every run at its own readings,
/// the repeatability test and Monte Carlo, when the budget has them.
void print_budget_report(std::ostream& out, const BudgetResult& report);

/// The repeatability table alone (used by the demo).
void print_spread_table(std::ostream& out, const BudgetResult& report);

}  // namespace accelcal::analysis
