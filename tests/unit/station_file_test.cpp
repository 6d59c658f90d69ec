// The station file's verification settings: the head's position tolerance and the re-commanded
// moves, with their defaults and their bounds.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "accelcal/core/error.hpp"
#include "accelcal/station/plan_check.hpp"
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

namespace accelcal {
namespace {

// The DMM as the station sets it up against what the plan's budget assumed (plan_check.hpp).
TEST(PlanCheck, DmmRangeAndNplcAgainstThePlansBudget) {
  const auto s = station::parse_station_file(station_text(""), "s.toml");  // 1 V, 10 NPLC
  auto plan = [](const std::string& dmm) { return "[dmm]\nfunction = \"dcv\"\n" + dmm; };
  EXPECT_TRUE(station::dmm_departures(s, plan("range = \"1 V\"\nnplc = 10\n"), "p.toml").empty());
  EXPECT_TRUE(station::dmm_departures(s, plan("range = \"1000 mV\"\n"), "p.toml").empty());
  EXPECT_TRUE(station::dmm_departures(s, "title = \"no dmm\"\n", "p.toml").empty());
  EXPECT_TRUE(
      station::dmm_departures(s, "[dmm]\nfunction = \"ohm4w\"\nrange = \"1 kOhm\"\n", "p.toml")
          .empty());
  const auto both = station::dmm_departures(s, plan("range = \"100 mV\"\nnplc = 1\n"), "p.toml");
  ASSERT_EQ(both.size(), 2u);
  EXPECT_THAT(both[0], ::testing::HasSubstr("its 1 V range (s.toml [dmm] range_V)"));
  EXPECT_THAT(both[0], ::testing::HasSubstr("the 100 mV range (p.toml [dmm] range)"));
  EXPECT_THAT(both[0], ::testing::HasSubstr("set range_V = 0.1 in the station file"));
  EXPECT_THAT(both[1], ::testing::HasSubstr("over 10 power-line cycles"));
  try {
    station::dmm_departures(s, plan("range = \"1 kOhm\"\n"), "p.toml");
    FAIL() << "a range in ohm was taken for a voltage";
  } catch (const Error& e) {
    ASSERT_TRUE(e.where());
    EXPECT_EQ(e.where()->line, 3u);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("kOhm"));
  }
}

}  // namespace
}  // namespace accelcal
