// How long a running campaign still needs, from what the database records of it: the pace of
// its steps since it started or last resumed, soaks apart, and each soak still ahead at the
// mean length of the soaks done.
#pragma once

#include <optional>
#include <vector>

#include "accelcal/calibration/sequence.hpp"
#include "accelcal/core/utc.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::live {

/// A chamber soak: from its set point to "soaked" (open while the chamber still soaks).
struct TimedSoak {
  utc::Instant start;
  std::optional<utc::Instant> end;
};

/// The soaks the sequencer's "chamber" events record, in order.
std::vector<TimedSoak> soaks_of(const std::vector<store::Event>& events);

/// Where the pace is measured from: the run's start, or its last resume (the sequencer's event
/// "from step K of N": K − 1 steps were done then).
struct PaceStart {
  utc::Instant at;
  long steps_done = 0;
};
PaceStart pace_start(utc::Instant started, const std::vector<store::Event>& events);

/// Seconds still needed at `now` by a run of `steps` with `done` of them stored: the remaining
/// steps at the pace since `from` (the soaks' time taken out), each soak still ahead at the mean
/// of the completed ones, the soak under way by what that mean leaves of it. Empty while no
/// step has been timed since `from`, or a soak is ahead and none has completed; 0 when done.
std::optional<double> remaining_s(const std::vector<calibration::Step>& steps, long done,
                                  const PaceStart& from, const std::vector<TimedSoak>& soaks,
                                  utc::Instant now);

}  // namespace accelcal::live
