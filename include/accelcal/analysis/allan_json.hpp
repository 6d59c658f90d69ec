// An Allan analysis as `accelcal allan --json` writes it (docs/json.md).
#pragma once

#include <nlohmann/json.hpp>

#include "accelcal/analysis/allan.hpp"

namespace accelcal::analysis {

/// The record of `accelcal allan --json` (docs/json.md).
nlohmann::ordered_json allan_json(const AllanFileOptions& r, const AllanFileResult& a);

}  // namespace accelcal::analysis
