// The seed paper end to end as `accelcal demo` prints it: Table 1 recomputed, every run's
// coefficients, the repeatability, K1 per g_n, the paper's budget as published and with each
// quantity once, and the station's own budget.
#pragma once

#include <ostream>

#include "accelcal/seed/demo.hpp"

namespace accelcal::seed {

void print_demo(std::ostream& out, const SeedDemo& demo);

}  // namespace accelcal::seed
