// Rounding of stated results ([JCGM100] 7.2.6), against the GUM's own examples.
#include "accelcal/core/rounding.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "accelcal/core/error.hpp"

namespace accelcal::rounding {
namespace {

// [JCGM100] 7.2.6: y = 10.057 62 ohm with u_c = 27 mohm is stated as 10.058 ohm; u(x) =
// 28.05 kHz is rounded down to 28 kHz.
TEST(Rounding, GumExamples) {
  const RoundedResult r = round_result(10.05762, 0.027);
  EXPECT_EQ(r.value, "10.058");
  EXPECT_EQ(r.uncertainty, "0.027");
  EXPECT_EQ(round_result(0.0, 28.05).uncertainty, "28");
  // 10.47 to two digits is 10 by the nearest digit, 4.5 % less: within the 5 % allowed, so
  // not rounded up (the GUM leaves rounding 10.47 up to 11 to judgement).
  const RoundedUncertainty u = round_uncertainty(10.47);
  EXPECT_DOUBLE_EQ(u.value, 10.0);
  EXPECT_FALSE(u.rounded_up);
}

// [JCGM100] H.1: l = 50.000 838 mm, U99 = 93 nm; the engine's unrounded 50.0008380 mm and
// 9.25e-5 mm are stated as 50.000838 and 0.000093, the interval to the same place.
TEST(Rounding, EndGaugeOfH1) {
  const RoundedResult r = round_result(50.000838, 9.25e-5);
  EXPECT_EQ(r.value, "50.000838");
  EXPECT_EQ(r.uncertainty, "0.000093");
  EXPECT_EQ(r.low, "50.000745");
  EXPECT_EQ(r.high, "50.000931");
  EXPECT_EQ(r.rounded.last_place, -6);
}

// With one significant digit, rounding to the nearest can understate by up to a third: then
// the digit is rounded up. 0.14 -> 0.1 would be 29 % less, so 0.2; 0.104 -> 0.1 is 3.8 %.
TEST(Rounding, RoundsUpWhereTheNearestUnderstatesByMoreThanFivePercent) {
  const Options one{1, 0.05};
  EXPECT_DOUBLE_EQ(round_uncertainty(0.14, one).value, 0.2);
  EXPECT_TRUE(round_uncertainty(0.14, one).rounded_up);
  EXPECT_DOUBLE_EQ(round_uncertainty(0.104, one).value, 0.1);
  EXPECT_FALSE(round_uncertainty(0.104, one).rounded_up);
}

// 9.96 to two digits is 10: the last digit kept moves one place up, and so does the value's.
TEST(Rounding, CarryIntoTheNextDecade) {
  const RoundedResult r = round_result(123.456, 9.96);
  EXPECT_EQ(r.uncertainty, "10");
  EXPECT_EQ(r.value, "123");
  EXPECT_EQ(r.rounded.last_place, 0);
  EXPECT_EQ(round_result(1234.5, 996.0).uncertainty, "1000");
  EXPECT_EQ(round_result(1234.5, 996.0).value, "1200");
}

// Trailing zeros are significant and kept: u = 0.069979 is 0.070 (not 0.07), k = 2.9036 is
// 2.90 to three digits.
TEST(Rounding, KeepsSignificantTrailingZeros) {
  EXPECT_EQ(round_result(1.0, 0.069979).uncertainty, "0.070");
  EXPECT_EQ(significant(2.9036, 3), "2.90");
  EXPECT_EQ(significant(0.069979, 3), "0.0700");
}

// Values far from 1 go to scientific notation with one exponent for value and uncertainty.
TEST(Rounding, ScientificWhereFixedIsTooLong) {
  const RoundedResult r = round_result(1.234567e-12, 3.4e-15);
  EXPECT_EQ(r.value, "1.2346e-12");
  EXPECT_EQ(r.uncertainty, "3.4e-15");
  const RoundedResult k1 = round_result(0.00129847, 2.0e-7);
  EXPECT_EQ(k1.value, "0.00129847");
  EXPECT_EQ(k1.uncertainty, "0.00000020");
}

// A value that rounds to zero from below reads 0, not -0 (K0 of a simulated ideal unit).
TEST(Rounding, NoNegativeZero) {
  EXPECT_EQ(round_result(-1e-9, 88.0).value, "0");
  EXPECT_EQ(round_result(-1e-9, 0.0020).value, "0.0000");
  EXPECT_EQ(round_result(-1e-9, 88.0).low, "-88");
}

// A p-value the tail computation no longer resolves is a bound (2.74e-306 was printed).
TEST(Rounding, PValues) {
  EXPECT_EQ(p_value(0.911), "0.911");
  EXPECT_EQ(p_value(0.00218, 2), "0.0022");
  EXPECT_EQ(p_value(2.74e-306), "< 1e-300");
  EXPECT_EQ(p_value(0.0), "< 1e-300");
  EXPECT_EQ(p_value(std::nan("")), "—");
}

TEST(Rounding, BadInput) {
  EXPECT_THROW(round_uncertainty(0.0), Error);
  EXPECT_THROW(round_uncertainty(-1.0), Error);
  EXPECT_THROW(round_uncertainty(1.0, Options{3, 0.05}), Error);
  const RoundedResult r = round_result(1.5, 0.0);
  EXPECT_EQ(r.uncertainty, "—");
  EXPECT_EQ(r.value, "1.500000");
}

}  // namespace
}  // namespace accelcal::rounding
