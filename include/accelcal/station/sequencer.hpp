// The automatic sequencer: moves the head to each step's angle, waits for it to settle, reads
// the DMM, and commits the readings of the step before moving on. A fault the links cannot
// recover from within their retry bounds, or a stop request (Ctrl-C), ends the run cleanly:
// marked interrupted, with the reason, resumable from the next step.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "accelcal/calibration/sequence.hpp"
#include "accelcal/instruments/positioner.hpp"
#include "accelcal/instruments/sensors.hpp"
#include "accelcal/instruments/voltmeter.hpp"
#include "accelcal/station/station_file.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::station {

struct Progress {
  long done = 0;  ///< steps with their readings stored
  long total = 0;
  long repeat = 0;
  double angle_deg = 0.0;
  double elapsed_s = 0.0;  ///< since this start or resume
  /// The steps at their pace since this start or resume (soaks apart), and each soak still to
  /// come at the mean of the soaks so far (the plan's soak_s before the first).
  double eta_s = 0.0;
};

/// A chamber soak as it goes: the chamber's reading against the set point, and how long it
/// must still hold within the tolerance (station seconds).
struct SoakProgress {
  double set_C = 0.0;
  double temperature_C = 0.0;
  double distance_C = 0.0;  ///< temperature − set point
  double held_s = 0.0;      ///< within the tolerance so far
  double soak_s = 0.0;      ///< to hold in all
  double elapsed_s = 0.0;   ///< since the set point was given
};

struct SequencerHooks {
  std::function<void(const Progress&)> progress;  ///< after each step; may be empty
  std::function<void(const SoakProgress&)> soak;  ///< at each chamber reading of a soak
  const std::atomic<bool>* stop = nullptr;        ///< set: finish the step, then stop
  /// Called while waiting and after each step (e.g. to renew the run's lease); may throw
  /// accelcal::Error, which stops the run. May be empty.
  std::function<void()> heartbeat;
  /// The time readings are stamped with (utc::format); empty: the host's UTC clock.
  std::function<std::string()> clock;
};

/// The station's optional instruments: a chamber for plans with temperatures, a level read at
/// the start of each run, a thermometer read at every step, a simulated station's clock.
struct Environment {
  instruments::Chamber* chamber = nullptr;
  instruments::Level* level = nullptr;
  instruments::Thermometer* thermometer = nullptr;  ///< preferred to the chamber's reading
  instruments::PowerSupply* supply = nullptr;       ///< the unit's power (StationFile::supply)
  /// A simulated station's clock that moves by commands ([simulator] clock = "commands"): the
  /// run's waits pass on it. Null: the host's clock at StationFile::clock_scale.
  instruments::SimulatedClock* clock = nullptr;
};

struct RunResult {
  store::RunStatus status = store::RunStatus::running;
  std::string reason;
  long steps_done = 0;
  long steps_total = 0;
};

/// Runs (or resumes) run `run_id` from its first step without readings. Before the first step
/// at each chamber set point the chamber is set and soaked (within soak_tolerance_C for soak_s);
/// throws accelcal::Error if the plan has set points and `env` no chamber.
RunResult run_sequence(store::Store& db, long run_id, instruments::Voltmeter& dmm,
                       instruments::Positioner& head, const calibration::Sequence& sequence,
                       const StationFile& station, const SequencerHooks& hooks,
                       Environment env = {});

}  // namespace accelcal::station
