// The seed paper end to end as `accelcal demo` prints it: Table 1 recomputed, every run's
// coefficients, the repeatability, K1 per g_n, the paper's budget as published and with each
// quantity once, and the station's own budget.
#pragma once

#include <ostream>

#include "accelcal/calibration/plan.hpp"
#include "accelcal/seed/demo.hpp"

namespace accelcal::seed {

void print_demo(std::ostream& out, const SeedDemo& demo);

/// The heading of `accelcal budget`: the plan, and beside the station's budget the seed
/// paper's arithmetic (eq. 18) from the same station.
void print_budget_header(std::ostream& out, const calibration::Plan& plan);

}  // namespace accelcal::seed
