// The demo as `accelcal demo --json` writes it, and the report of its station analysis
// (docs/json.md, "demo", "report").
#pragma once

#include <string>
#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/seed/demo.hpp"
#include "accelcal/seed/seed_json.hpp"

namespace accelcal::seed {

/// The report of the demo's station analysis, of `source` (docs/json.md, "report").
Json seed_demo_report(const SeedDemo& demo, const calibration::Catalogue& catalogue,
                      const std::string& source, const std::string& version);

/// `accelcal demo --json` (docs/json.md, "demo"); `report_file` the report's, empty for none.
Json seed_demo_json(const SeedDemo& demo, const calibration::Catalogue& catalogue,
                    const std::string& report_file);

}  // namespace accelcal::seed
