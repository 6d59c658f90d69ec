// The simulated station's own settings, from the [simulator] table of a station file
// (docs/station-file.md): the unit's truth and aging, the head, the DMM, gravity and clock.
// Read by sim-server; the station reads only the table's clock and port.
#pragma once

#include <string>

#include "accelcal/simulator/station_sim.hpp"

namespace accelcal::simulator {

/// From a station file's text (`file` names it in messages). Throws accelcal::Error naming the
/// file, line and key, or saying the file has no [simulator] table.
StationSimOptions parse_station_sim(const std::string& text, const std::string& file);
/// The same from a file.
StationSimOptions read_station_sim(const std::string& path);

}  // namespace accelcal::simulator
