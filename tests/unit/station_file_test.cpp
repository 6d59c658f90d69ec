// The station file's verification settings: the head's position tolerance and the re-commanded
// moves, with their defaults and their bounds.
#include <gtest/gtest.h>

#include <string>

#include "accelcal/core/error.hpp"
#include "accelcal/station/station_file.hpp"

namespace accelcal {
namespace {

std::string station_text(const std::string& positioner_extra) {
  return "title = \"t\"\n[dmm]\ntcp = \"127.0.0.1:5025\"\n[positioner]\ntcp = "
         "\"127.0.0.1:5026\"\n" +
         positioner_extra;
}

TEST(StationFile, PositionToleranceDefaultsToTheHeadsResolution) {
  EXPECT_DOUBLE_EQ(station::parse_station_file(station_text(""), "s.toml").position_tolerance_deg,
                   1e-3);  // angle_decimals = 4: ten counts of 0.0001 deg
  EXPECT_DOUBLE_EQ(station::parse_station_file(station_text("angle_decimals = 5\n"), "s.toml")
                       .position_tolerance_deg,
                   1e-4);
  // A head commanded in whole degrees is still held to 0.01 deg.
  EXPECT_DOUBLE_EQ(station::parse_station_file(station_text("angle_decimals = 0\n"), "s.toml")
                       .position_tolerance_deg,
                   0.01);
  const auto s = station::parse_station_file(
      station_text("position_tolerance_deg = 0.005\nmove_retries = 4\n"), "s.toml");
  EXPECT_DOUBLE_EQ(s.position_tolerance_deg, 0.005);
  EXPECT_EQ(s.move_retries, 4);
  EXPECT_EQ(station::parse_station_file(station_text(""), "s.toml").move_retries, 2);
}

TEST(StationFile, PositionSettingsOutOfBoundsAreRefusedByKey) {
  for (const auto& [extra, message] :
       {std::pair<std::string, std::string>{"position_tolerance_deg = 1.5\n",
                                            "position_tolerance_deg must be below 1 deg"},
        {"position_tolerance_deg = -1\n", "'position_tolerance_deg' must be > 0"},
        {"move_retries = 11\n", "move_retries must be a whole number in 0..10"}}) {
    try {
      station::parse_station_file(station_text(extra), "s.toml");
      ADD_FAILURE() << extra;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("s.toml:6"), std::string::npos) << e.what();
    }
  }
}

// The station's identity for its lease: its DMM's and head's addresses.
TEST(StationFile, StationKeyNamesItsInstruments) {
  EXPECT_EQ(station::station_key(station::parse_station_file(station_text(""), "s.toml")),
            "dmm tcp 127.0.0.1:5025, head tcp 127.0.0.1:5026");
}

}  // namespace
}  // namespace accelcal
