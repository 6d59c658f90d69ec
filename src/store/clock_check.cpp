#include "accelcal/store/clock_check.hpp"

#include <algorithm>
#include <chrono>

#include "accelcal/core/utc.hpp"

namespace accelcal::store {

std::string clock_moved_back(const Reading& next, const std::string& latest) {
  return "the readings' times go backwards at step " + std::to_string(next.step) + " sample " +
         std::to_string(next.sample) + " (" + next.time_utc + " after " + latest +
         "): the station's clock moved back";
}

std::vector<std::string> clock_findings(const std::vector<Reading>& readings,
                                        const std::string& now_utc) {
  std::vector<std::string> out;
  std::string latest;
  for (const auto& r : readings) {
    if (!latest.empty() && r.time_utc < latest) out.push_back(clock_moved_back(r, latest));
    latest = std::max(latest, r.time_utc);
  }
  const auto now = utc::parse(now_utc);
  const auto last = utc::parse(latest);
  if (now && last && *last > *now + std::chrono::minutes(kClockAheadToleranceMinutes)) {
    out.push_back("the last reading is dated " + latest + ", after the time of issue " +
                  utc::format(*now) + ": the station's clock is ahead");
  }
  return out;
}

}  // namespace accelcal::store
