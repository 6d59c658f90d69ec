// The static tests' results as JSON (docs/json.md: "warm_up", "bias_stability", "threshold").
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/static_tests.hpp"

namespace accelcal::analysis {

/// As `accelcal run --json` writes them under "warm_up", "bias_stability" and "threshold"
/// (docs/json.md); `late` counts the readings taken more than half an interval late.
Json warm_up_json(const std::string& unit, const std::vector<WarmUpResult>& runs, long late,
                  const calibration::Sequence::WarmUp& spec);
Json bias_stability_json(const std::string& unit, const std::vector<BiasStabilityResult>& runs,
                         long late, const calibration::Sequence::BiasStability& spec);
Json threshold_json(const std::string& unit, const std::vector<ThresholdResult>& runs,
                    const calibration::Sequence::Threshold& spec);

/// A turn-on repeatability document (docs/json.md, "turn_on_repeatability") as text.
void print_turn_on(std::ostream& out, const Json& t);
/// A warm-up, bias stability or threshold document, named by its key, as text: what
/// `accelcal run` prints at the end of a static test.
void print_static_test(std::ostream& out, const std::string& key, const Json& doc);

}  // namespace accelcal::analysis
