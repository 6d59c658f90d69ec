// The keys of a station file's [simulator] table that the station itself reads (the port, the
// clock, its date and time scale): one reader, so that the station and the simulator
// (simulator::parse_station_sim) read them alike. Internal to the library (not installed).
#pragma once

#include <string>

#include "accelcal/core/utc.hpp"
#include "toml_reader.hpp"
#include "toml_values.hpp"

namespace accelcal::detail {

struct SimulatorClockKeys {
  int port = 5025;         ///< the DMM's; the head's is the next
  bool commanded = false;  ///< clock = "commands": moved by the run's commands alone
  std::string start_utc;   ///< date, utc::format; empty: the host's clock
  double time_scale = 1.0;
};

inline SimulatorClockKeys read_simulator_clock_keys(const TomlReader& rd, const toml::table& t) {
  SimulatorClockKeys k;
  if (t.contains("port")) k.port = whole(rd, t, "port", "simulator", 0, 65534);
  if (t.contains("clock")) {
    const std::string c = rd.string(t, "clock", "simulator");
    if (c != "wall" && c != "commands") {
      rd.fail(*t.get("clock"), "simulator.clock",
              "'" + c +
                  "' is not a clock: \"commands\" (moved by the run's commands, "
                  "reproducible) or \"wall\" (with the wall clock at time_scale)");
    }
    k.commanded = c == "commands";
  }
  if (t.contains("date")) k.start_utc = utc::format(date_key(rd, t, "date", "simulator"));
  if (t.contains("time_scale")) k.time_scale = rd.positive(t, "time_scale", "simulator");
  return k;
}

}  // namespace accelcal::detail
