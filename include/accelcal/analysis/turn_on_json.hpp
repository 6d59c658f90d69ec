// The turn-on repeatability as JSON (docs/json.md, "turn_on_repeatability") and the report's
// section of it.
#pragma once

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/calibration.hpp"
#include "accelcal/analysis/turn_on.hpp"
#include "accelcal/calibration/plan.hpp"
#include "accelcal/io/tumble_data.hpp"

namespace accelcal::analysis {

/// As `accelcal run --json` writes it under "turn_on_repeatability" (docs/json.md).
Json turn_on_json(const TurnOnRepeatability& t);

/// The turn-on section of a run analysed under `plan` (R and g as the fit used them): null
/// unless the plan is a turn-on test ([turn_on]).
Json turn_on_section(const io::TumbleData& data, const CalibrationResult& analysis,
                     const calibration::Plan& plan);

}  // namespace accelcal::analysis
