#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "accelcal/core/check.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/units.hpp"

namespace accelcal {
namespace {

TEST(Error, FormatsLocationBeforeMessage) {
  const Error e("'abc' is not a number", SourceLocation{"runs.csv", 12, 7, "E90_mV"});
  EXPECT_STREQ(e.what(), "runs.csv:12:7 (field 'E90_mV'): 'abc' is not a number");
  EXPECT_EQ(e.message(), "'abc' is not a number");
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.where()->line, 12u);
}

TEST(Error, LeavesOutUnknownParts) {
  EXPECT_EQ(to_string(SourceLocation{"a.csv", 0, 0, ""}), "a.csv");
  EXPECT_EQ(to_string(SourceLocation{"a.csv", 3, 0, ""}), "a.csv:3");
  EXPECT_STREQ(Error("plain").what(), "plain");
}

TEST(Check, RejectsNaNEverywhere) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(check::finite(nan, "x"), Error);
  EXPECT_THROW(check::positive(nan, "x"), Error);
  EXPECT_THROW(check::non_negative(nan, "x"), Error);
  EXPECT_THROW(check::in_range(nan, -1, 1, "x"), Error);
}

TEST(Check, Boundaries) {
  EXPECT_THROW(check::positive(0.0, "R"), Error);
  EXPECT_NO_THROW(check::positive(1e-300, "R"));
  EXPECT_THROW(check::positive(std::numeric_limits<double>::infinity(), "R"), Error);
  EXPECT_NO_THROW(check::non_negative(0.0, "u"));
  EXPECT_THROW(check::non_negative(-1e-300, "u"), Error);
  EXPECT_NO_THROW(check::in_range(1.0, -1, 1, "x"));
  EXPECT_THROW(check::in_range(1.0000001, -1, 1, "x"), Error);
}

TEST(Check, MessageNamesTheValue) {
  try {
    check::positive(-5.0, "--resistance-ohm");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--resistance-ohm"), std::string::npos);
  }
}

TEST(Units, AnglesRoundTrip) {
  EXPECT_DOUBLE_EQ(units::deg_to_rad(180.0), constants::pi);
  // 1 arcsec = pi / 648000 rad = 4.8481368e-6 rad (definition of the arcsecond).
  EXPECT_NEAR(units::arcsec_to_rad(1.0), 4.84813681109536e-6, 1e-19);
  EXPECT_DOUBLE_EQ(units::rad_to_arcsec(units::arcsec_to_rad(5.8)), 5.8);
  EXPECT_DOUBLE_EQ(units::rad_to_urad(2.8e-5), 28.0);
}

TEST(Units, AccelerationAndScaleFactor) {
  EXPECT_DOUBLE_EQ(units::g_to_m_per_s2(1.0), 9.80665);
  EXPECT_DOUBLE_EQ(units::g_to_ug(50e-6), 50.0);
  EXPECT_DOUBLE_EQ(units::A_per_g_to_mA_per_g(1.998e-4), 0.1998);
  EXPECT_DOUBLE_EQ(units::mA_per_g_to_A_per_g(units::A_per_g_to_mA_per_g(1.2e-3)), 1.2e-3);
}

TEST(Units, ElectricalSymbols) {
  auto mv = units::parse_electrical_unit("mV");
  ASSERT_TRUE(mv);
  EXPECT_EQ(mv->kind, units::OutputKind::voltage);
  EXPECT_DOUBLE_EQ(mv->to_si, 1e-3);
  auto ma = units::parse_electrical_unit("mA");
  ASSERT_TRUE(ma);
  EXPECT_EQ(ma->kind, units::OutputKind::current);
  EXPECT_FALSE(units::parse_electrical_unit("mv"));  // SI symbols are case-sensitive
  EXPECT_FALSE(units::parse_electrical_unit("kV"));
  EXPECT_FALSE(units::parse_electrical_unit(""));
}

}  // namespace
}  // namespace accelcal
