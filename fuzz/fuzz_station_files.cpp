// libFuzzer target: station files, their [simulator] table, and the plan's [sequence] table
// (and its expansion).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "accelcal/calibration/sequence.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/simulator/station_sim_file.hpp"
#include "accelcal/station/station_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)accelcal::station::parse_station_file(text, "fuzz-station.toml");
  } catch (const accelcal::Error&) {
  }
  try {
    (void)accelcal::simulator::parse_station_sim(text, "fuzz-station.toml");
  } catch (const accelcal::Error&) {
  }
  try {
    const auto s = accelcal::calibration::parse_sequence(text, "fuzz-plan.toml");
    const double steps = static_cast<double>(s.positions_deg.size()) * s.runs *
                         static_cast<double>(std::max<std::size_t>(1, s.temperatures_C.size()));
    if (steps < 1e5) (void)accelcal::calibration::expand(s);
  } catch (const accelcal::Error&) {
  }
  return 0;
}
