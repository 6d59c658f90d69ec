// The time a run is sequenced on, in station seconds: the host's steady clock at the station's
// time scale, or the simulated station's own clock where that moves only by commands
// ([simulator] clock = "commands"). Each wait then moves the station's clock by exactly the
// time waited, so that what the station does between two commands is a function of the plan
// and not of how long the host took to send them.
#pragma once

#include <chrono>

#include "accelcal/instruments/sensors.hpp"
#include "accelcal/station/sequencer.hpp"
#include "accelcal/station/station_file.hpp"

namespace accelcal::station {

class Timeline {
 public:
  /// `clock` may be null: the host's clock at station.clock_scale.
  Timeline(const StationFile& station, instruments::SimulatedClock* clock,
           const SequencerHooks& hooks);

  /// Station seconds since an origin of the clock's own.
  double now_s();
  /// Lets `station_s` pass: sleeps station_s / clock_scale on the host, waking at once for a
  /// stop and calling the heartbeat meanwhile; a simulated clock is moved on by the time
  /// waited (all of it unless stopped).
  void wait_s(double station_s);
  /// Lets the station's time pass until `t_s` (now_s's scale), as wait_s does; nothing when it
  /// has passed. A simulated clock is moved to `t_s` itself, not to a sum of waits.
  void wait_until_s(double t_s);
  bool stopping() const;

 private:
  double host_s() const;
  /// Sleeps `station_s` on the host at the time scale, waking for a stop; returns the station
  /// seconds slept.
  double sleep_s(double station_s);

  double scale_;
  instruments::SimulatedClock* clock_;
  const SequencerHooks& hooks_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace accelcal::station
