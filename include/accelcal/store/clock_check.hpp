// What a run's readings' times say of the station's clock: readings stamped before the ones
// stored before them (the clock moved back, between an interruption and its resume, say), and
// readings dated after now (the clock is ahead). A report shows these and a certificate is not
// issued over them without a stated deviation (issue 39).
#pragma once

#include <string>
#include <vector>

#include "accelcal/store/store.hpp"

namespace accelcal::store {

/// Readings may be this far ahead of now before the clock is called ahead: a station PC's
/// clock and the issuing PC's differ by seconds, not minutes.
inline constexpr int kClockAheadToleranceMinutes = 5;

/// Each place where the readings' times go backwards, and a last reading dated after `now_utc`
/// (ISO 8601), in words; empty when the times are in order and not ahead.
std::vector<std::string> clock_findings(const std::vector<Reading>& readings,
                                        const std::string& now_utc);

/// The finding for `next`, stamped before `latest`, the latest time stored before it.
std::string clock_moved_back(const Reading& next, const std::string& latest);

}  // namespace accelcal::store
