// The station's instruments, connected as its station file says: the DMM and the head, and the
// level, thermometer, chamber and the unit's power supply when the station has them, each on a link
// of its own; on a simulated station whose clock moves by commands, that clock too (on the
// head's controller, as the simulator serves it).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/instruments/positioner.hpp"
#include "accelcal/instruments/scpi_client.hpp"
#include "accelcal/instruments/sensors.hpp"
#include "accelcal/instruments/transport.hpp"
#include "accelcal/instruments/voltmeter.hpp"
#include "accelcal/station/sequencer.hpp"
#include "accelcal/station/station_file.hpp"

namespace accelcal::station {

class StationLinks {
 public:
  /// Called with each transient fault a link rides through (`client` names the instrument).
  using RetryObserver =
      std::function<void(const std::string& client, const instruments::InstrumentError&)>;

  /// Opens every link (throws InstrumentError if one cannot be); the DMM's link has room for
  /// replies of `samples` readings.
  StationLinks(const StationFile& st, int samples, RetryObserver on_retry = {});
  StationLinks(const StationLinks&) = delete;
  StationLinks& operator=(const StationLinks&) = delete;

  instruments::ScpiDmm& dmm() { return *dmm_; }
  instruments::AsciiPositioner& head() { return *head_; }
  /// The optional instruments, for run_sequence.
  const Environment& environment() const { return env_; }

 private:
  std::unique_ptr<instruments::ScpiClient> client(const LinkSpec& spec, const std::string& name,
                                                  std::size_t max_reply);

  RetryObserver on_retry_;
  std::vector<std::unique_ptr<instruments::Transport>> links_;  // outlive their clients
  std::unique_ptr<instruments::ScpiClient> dmm_client_, head_client_, level_client_,
      thermometer_client_, chamber_client_, supply_client_, clock_client_;
  std::optional<instruments::ScpiDmm> dmm_;
  std::optional<instruments::AsciiPositioner> head_;
  std::optional<instruments::Level> level_;
  std::optional<instruments::Thermometer> thermometer_;
  std::optional<instruments::Chamber> chamber_;
  std::optional<instruments::ScpiSupply> supply_;
  std::optional<instruments::SimulatedClock> clock_;
  Environment env_;
};

}  // namespace accelcal::station
