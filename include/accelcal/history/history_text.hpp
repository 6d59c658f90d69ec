// A unit's history as text for a terminal: what `accelcal history` prints (its JSON:
// accelcal/history/history_json.hpp; its page: history::history_html).
#pragma once

#include <ostream>

#include "accelcal/history/unit_history.hpp"

namespace accelcal::history {

/// The calibrations' span and notes, each coefficient's points with the change at each step
/// and its E_n, its drift, stability, control chart and interval, and the recommended next
/// calibration.
void print_history(std::ostream& out, const UnitHistory& history, const HistoryOptions& options);

}  // namespace accelcal::history
