// A unit's history as `accelcal history --json` writes it (docs/history.md).
#pragma once

#include <nlohmann/json.hpp>

#include "accelcal/history/unit_history.hpp"

namespace accelcal::history {

/// As `accelcal history --json` writes it (docs/history.md).
nlohmann::ordered_json history_json(const UnitHistory& h, const HistoryOptions& options);

}  // namespace accelcal::history
