// Temperature curves as `accelcal tempco --json` and the report's temperature section write
// them (docs/json.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/tempco.hpp"
#include "accelcal/core/gravity.hpp"

namespace accelcal::analysis {

/// The report's temperature section (docs/report.md): tempco_json of the units at two or more
/// set points, with each usable run's temperature, K1 and K0 in run order (the rising and
/// falling parts of a campaign), at the reference `reference_C`. Null when no unit has runs
/// at two set points, or a run has no temperature.
Json temperature_section(const io::TumbleData& data, const FitResult& fits, double reference_C);

/// `accelcal tempco --json` (docs/json.md), with the gravity its coefficients are per where
/// given (gravity_json).
Json tempco_json(const std::string& file, const TempcoOptions& options,
                 const std::vector<UnitCurves>& units,
                 const std::optional<gravity::SiteGravity>& gravity = std::nullopt);

}  // namespace accelcal::analysis
