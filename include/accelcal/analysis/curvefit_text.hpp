// A fit of two columns as text for a terminal: what `accelcal curvefit` prints (its JSON:
// accelcal/analysis/curvefit_json.hpp; its CSV and workbook: analysis::curvefit_table).
#pragma once

#include <ostream>

#include "accelcal/analysis/curvefit.hpp"

namespace accelcal::analysis {

/// The model's line, then either why the fit is not usable or its coefficients with their
/// standard uncertainties, the fit's figures and warnings, the coefficients' correlation and
/// the predictions (with the u of a new observation when `new_observation`). Returns whether
/// the fit is usable.
bool print_column_fit(std::ostream& out, const ColumnFitOptions& options, const ColumnFit& fit,
                      bool new_observation);

}  // namespace accelcal::analysis
