// Temperature coefficients as text for a terminal: the table `accelcal tempco` prints (its
// JSON: accelcal/analysis/tempco_json.hpp; its CSV and workbook: analysis::tempco_table).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "accelcal/analysis/tempco.hpp"

namespace accelcal::analysis {

/// The heading line of `file`'s curves and one row per unit: K1 and K0 at the reference
/// temperature, their coefficients and hysteresis, each with its standard uncertainty.
void print_tempco(std::ostream& out, const std::string& file, const TempcoOptions& options,
                  const std::vector<UnitCurves>& units);

}  // namespace accelcal::analysis
