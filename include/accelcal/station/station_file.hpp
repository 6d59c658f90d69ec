// The station file (docs/station-file.md): how to reach the DMM and the dividing head, the
// head's protocol, the DMM's settings, and, for `accelcal sim-server`, the simulated station.
#pragma once

#include <optional>
#include <string>

#include "accelcal/core/gravity.hpp"
#include "accelcal/instruments/positioner.hpp"
#include "accelcal/instruments/power_supply.hpp"
#include "accelcal/instruments/scpi_client.hpp"
#include "accelcal/instruments/sensors.hpp"
#include "accelcal/instruments/transport.hpp"
#include "accelcal/instruments/voltmeter.hpp"

namespace accelcal::station {

struct LinkSpec {
  std::optional<instruments::TcpOptions> tcp;
  std::optional<instruments::SerialOptions> serial;
  instruments::LinkOptions link;
};

/// A link and one queried value: the level (scale to rad) or a thermometer (to degC).
struct LevelSpec {
  LinkSpec link;
  instruments::ValueQuery tilt;  ///< the value; for a thermometer, the temperature
};

struct ChamberSpec {
  LinkSpec link;
  std::string set_command = "TEMP:SET {value}";
  instruments::ValueQuery temperature;  ///< scale converts the reply to degC
  double soak_tolerance_C = 0.1;        ///< soaked: within this of the set point ...
  double soak_s = 600.0;                ///< ... for this long (station clock)
  double soak_timeout_s = 14400.0;
};

/// The unit's power supply: switched on, at its setting, when a run starts and off on every way
/// it ends.
struct SupplySpec {
  LinkSpec link;
  instruments::SupplySettings settings;
  double stabilise_s = 0.0;  ///< wait after switching on before the first step (station clock)
};

struct StationFile {
  std::string file;
  std::string text;  ///< the file as read
  std::string title;
  /// The site's gravity ([site]): what the station's plans are per g_n with, where a plan states
  /// none of its own (calibration::apply_site_gravity).
  std::optional<gravity::SiteGravity> site_gravity;
  LinkSpec dmm_link;
  instruments::VoltmeterSettings dmm;  ///< samples come from the plan's sequence
  LinkSpec head_link;
  instruments::PositionerProtocol head;
  double settle_timeout_s = 120.0;  ///< longest wait for the head to report settled
  double poll_interval_s = 0.05;
  /// Largest difference between the head's reported angle and the planned one (deg, modulo a
  /// turn); default ten counts of the last commanded decimal (0.001 deg with 4 decimals), at
  /// most 0.01 deg.
  double position_tolerance_deg = 1e-3;
  int move_retries = 2;            ///< re-commanded moves before a position mismatch stops the run
  std::optional<LevelSpec> level;  ///< read at the start of each run, when given
  /// A thermometer on the unit, read at every step (else the chamber's own reading is kept).
  std::optional<LevelSpec> thermometer;
  std::optional<ChamberSpec> chamber;  ///< needed by plans with temperatures_C
  std::optional<SupplySpec> supply;    ///< the unit's power, when the station switches it
  /// How many times faster than real time the station's clock runs: 1 for instruments, the
  /// simulated station's time_scale for it. The sequencer's settle and soak waits divide by it.
  double clock_scale = 1.0;
  /// Where the station's clock starts (UTC, utc::format): the simulated station's [simulator]
  /// date, so that a history of yearly calibrations can be rehearsed; empty: the host's clock.
  /// Readings are stamped start + elapsed × clock_scale.
  std::string clock_start_utc;
  /// A simulated station ([simulator]): its own settings are the simulator's
  /// (simulator::parse_station_sim, read by sim-server); the station reads the clock and port.
  bool simulated = false;
  /// [simulator] clock = "commands": the station's clock moves by the run's commands alone.
  bool commanded_clock = false;
  int simulator_port = 5025;  ///< the DMM's; the head's is the next
};

/// The station's identity for its lease: the addresses of its DMM and head (two station files
/// that reach the same instruments are one station).
std::string station_key(const StationFile& s);

/// Reads a station file. Throws accelcal::Error naming the file, line and key.
StationFile read_station_file(const std::string& path);
/// The same from text (`file` names it in messages): a run resumes from the text it stored.
StationFile parse_station_file(const std::string& text, const std::string& file);

/// Opens the link; replies longer than `max_reply_bytes` are refused as garbled.
std::unique_ptr<instruments::Transport> open_link(
    const LinkSpec& spec, std::size_t max_reply_bytes = instruments::kMaxReplyBytes);
/// The reply bound of a DMM link that returns `samples` readings per READ?: room for each
/// reading as a 34401A writes it (+9.99047000E-02, and its comma), or the default if larger.
std::size_t dmm_reply_bytes(int samples);

}  // namespace accelcal::station
