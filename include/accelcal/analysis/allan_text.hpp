// An Allan analysis as text for a terminal: the table `accelcal allan` prints (its JSON:
// accelcal/analysis/allan_json.hpp; its CSV and workbook: analysis::allan_table).
#pragma once

#include <ostream>

#include "accelcal/analysis/allan.hpp"

namespace accelcal::analysis {

/// "white phase", "flicker rate", ... for the power-law exponent alpha (2 ... -2).
const char* noise_name(int alpha);

/// The heading line, the table of deviations per tau with their 68 % intervals, and the noise
/// terms read from the overlapping ADEV.
void print_allan(std::ostream& out, const AllanFileOptions& options, const AllanFileResult& result);

}  // namespace accelcal::analysis
