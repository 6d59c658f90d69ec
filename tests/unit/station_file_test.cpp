// The station file's verification settings: the head's position tolerance and the re-commanded
// moves, with their defaults and their bounds.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "accelcal/core/error.hpp"
#include "accelcal/simulator/station_sim_file.hpp"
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

// A unit that ages (issue 19): its coefficients of reference_date drifted to the station's
// date; the station's clock starts at that date.
// The station's site gravity (issue 38), and the simulated station at it unless told otherwise:
// by latitude and height (GRS80 normal gravity at 31.2 deg, 10 m is 9.794167534556 m/s^2), in
// m/s^2 or in g_n.
TEST(StationFile, SiteGravityAndTheSimulatorsGravity) {
  const std::string site =
      "[site]\nsite = \"hall 2\"\nvalue_m_s2 = 9.7941\nstd_uncertainty_m_s2 = 1e-7\n"
      "source = \"survey\"\n";
  const std::string unit = "[simulator.unit]\nk1_mA_per_g = 0.2\n";
  const std::string at_site_text = station_text("") + site + "[simulator]\n" + unit;
  const auto at_site = station::parse_station_file(at_site_text, "s.toml");
  ASSERT_TRUE(at_site.site_gravity);
  EXPECT_EQ(at_site.site_gravity->site, "hall 2");
  EXPECT_TRUE(at_site.simulated);
  EXPECT_DOUBLE_EQ(simulator::parse_station_sim(at_site_text, "s.toml").gravity_g,
                   9.7941 / 9.80665);
  const std::string by_latitude_text =
      station_text("") + "[simulator]\nlatitude_deg = 31.2\nheight_m = 10\n" + unit;
  EXPECT_FALSE(station::parse_station_file(by_latitude_text, "s.toml").site_gravity);
  const auto by_latitude = simulator::parse_station_sim(by_latitude_text, "s.toml");
  EXPECT_NEAR(by_latitude.gravity_g * 9.80665, 9.794167534556, 1e-9);
  const auto in_m_s2 = simulator::parse_station_sim(
      station_text("") + "[simulator]\ngravity_m_s2 = \"979000 mGal\"\n" + unit, "s.toml");
  EXPECT_NEAR(in_m_s2.gravity_g, 9.79 / 9.80665, 1e-12);
  EXPECT_DOUBLE_EQ(
      simulator::parse_station_sim(station_text("") + "[simulator]\n" + unit, "s.toml").gravity_g,
      1.0);
  for (const auto& [extra, message] :
       {std::pair<std::string, std::string>{"gravity_m_s2 = 9.5\n",
                                            "field 'simulator.gravity_m_s2'): 9.5 m/s^2 is not "
                                            "gravity on the Earth's surface"},
        {"gravity_g = 1\nlatitude_deg = 30\n", "give the simulated station's gravity one way"},
        {"height_m = 10\n", "height_m goes with latitude_deg"}}) {
    try {
      simulator::parse_station_sim(station_text("") + "[simulator]\n" + extra + unit, "s.toml");
      ADD_FAILURE() << extra;
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr(message)) << extra;
    }
  }
}

TEST(StationFile, SimulatedUnitAgesToTheStationsDate) {
  const std::string sim =
      "[simulator]\ndate = 2026-03-01T09:00:00Z\n[simulator.unit]\nk1_mA_per_g = 0.2\n"
      "k0_ug = -100\nreference_date = 2022-03-01\nk1_drift_ppm_per_year = 20\n"
      "k0_drift_ug_per_year = 30\n";
  EXPECT_EQ(station::parse_station_file(station_text("") + sim, "s.toml").clock_start_utc,
            "2026-03-01T09:00:00.000Z");
  const auto s = simulator::parse_station_sim(station_text("") + sim, "s.toml");
  // 2022-03-01 to 2026-03-01T09:00Z: (1461 days + 9 h) / 365.25 days = 4.001027 years.
  const double years = (1461.0 + 9.0 / 24.0) / 365.25;
  EXPECT_NEAR(s.unit.coefficients.k1_A_per_g, 0.2e-3 * (1.0 + 20e-6 * years), 1e-15);
  EXPECT_NEAR(s.unit.coefficients.k0_g, (-100.0 + 30.0 * years) * 1e-6, 1e-12);
  for (const auto& [extra, message] :
       {std::pair<std::string, std::string>{"k1_drift_ppm_per_year = 20\n",
                                            "needs the date its coefficients hold"},
        {"reference_date = 2027-01-01\n", "a unit ages forward only"},
        {"reference_date = \"1 March 2022\"\n", "must be a date such as 2024-03-01"}}) {
    try {
      simulator::parse_station_sim(station_text("") +
                                       "[simulator]\ndate = 2026-03-01\n[simulator.unit]\n"
                                       "k1_mA_per_g = 0.2\n" +
                                       extra,
                                   "s.toml");
      ADD_FAILURE() << extra;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

// The walk is one path: aged to two dates, the later one extends the earlier (the walk's
// variance grows as the time: over 4 years at 5 ppm/sqrt(year), about 10 ppm).
TEST(SimulatorAging, OneUnitOneWalk) {
  simulator::UnitSim u;
  u.coefficients.k1_A_per_g = 0.2e-3;
  simulator::AgingSim a;
  a.k1_walk_ppm_per_sqrt_year = 5.0;
  a.seed = 7;
  const double k1_2y = simulator::aged(u, a, 2.0).coefficients.k1_A_per_g;
  const double k1_2y_again = simulator::aged(u, a, 2.0).coefficients.k1_A_per_g;
  EXPECT_EQ(k1_2y, k1_2y_again);
  EXPECT_NE(k1_2y, u.coefficients.k1_A_per_g);
  EXPECT_EQ(simulator::aged(u, a, 0.0).coefficients.k1_A_per_g, u.coefficients.k1_A_per_g);
  // Over 200 seeds the 4-year walk's spread is 5 sqrt(4) = 10 ppm, within 20 %.
  double ss = 0.0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    a.seed = seed;
    const double ppm = (simulator::aged(u, a, 4.0).coefficients.k1_A_per_g / 0.2e-3 - 1.0) * 1e6;
    ss += ppm * ppm;
  }
  EXPECT_NEAR(std::sqrt(ss / 200.0), 10.0, 2.0);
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
