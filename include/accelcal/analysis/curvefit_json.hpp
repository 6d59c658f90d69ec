// A curve fit as `accelcal curvefit --json` writes it (docs/json.md).
#pragma once

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/curvefit.hpp"

namespace accelcal::analysis {

/// `accelcal curvefit --json` (docs/json.md).
Json column_fit_json(const ColumnFitOptions& request, const ColumnFit& result);

}  // namespace accelcal::analysis
