// The static tests' results as JSON (docs/json.md: "warm_up", "bias_stability", "threshold").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/static_tests.hpp"

namespace accelcal::analysis {

/// As `accelcal run --json` writes them under "warm_up", "bias_stability" and "threshold"
/// (docs/json.md); `late` counts the readings taken more than half an interval late.
Json warm_up_json(const std::string& unit, const std::vector<WarmUpResult>& runs, long late,
                  const station::Sequence::WarmUp& spec);
Json bias_stability_json(const std::string& unit, const std::vector<BiasStabilityResult>& runs,
                         long late, const station::Sequence::BiasStability& spec);
Json threshold_json(const std::string& unit, const std::vector<ThresholdResult>& runs,
                    const station::Sequence::Threshold& spec);

/// A stored run's static test as its plan names it: {key, document}, key one of warm_up,
/// bias_stability, threshold; empty for a tumble, turn-on or temperature plan.
struct StaticTestSection {
  std::string key;
  Json document = nullptr;
};
std::optional<StaticTestSection> static_test_section(const store::Store& db,
                                                     const store::RunRecord& run,
                                                     const calibration::Plan& plan);

}  // namespace accelcal::analysis
