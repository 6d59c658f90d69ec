// A stored run's static test (warm-up, bias stability, threshold) as its plan names it, as
// JSON (docs/json.md: "warm_up", "bias_stability", "threshold").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/static_tests.hpp"
#include "accelcal/calibration/plan.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::campaign {

using analysis::Json;

/// {key, document}: key one of warm_up, bias_stability, threshold.
struct StaticTestSection {
  std::string key;
  Json document = nullptr;
};

/// Empty for a tumble, turn-on or temperature plan. Throws accelcal::Error naming the run for a
/// plan or station file that does not parse.
std::optional<StaticTestSection> static_test_section(const store::Store& db,
                                                     const store::RunRecord& run,
                                                     const calibration::Plan& plan);

/// A stored run's readings as the analysis of a record reads them.
std::vector<analysis::RecordReading> record_readings(const std::vector<store::Reading>& readings);

}  // namespace accelcal::campaign
