#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "accelcal/fit/temperature.hpp"

namespace accelcal::fit {
namespace {

// value = 2 + 0.5 (T - 25) + 0.01 (T - 25)^2 exactly: at 25 degC value 2 and slope 0.5.
TEST(TemperatureCurve, QuadraticByHand) {
  const std::vector<double> t{0, 10, 20, 30, 40, 50};
  std::vector<double> v;
  for (double x : t) v.push_back(2 + 0.5 * (x - 25) + 0.01 * (x - 25) * (x - 25));
  const auto c = temperature_curve(t, v, 2, 25.0);
  ASSERT_TRUE(c.usable) << c.reason;
  EXPECT_NEAR(c.value, 2.0, 1e-12);
  EXPECT_NEAR(c.slope_per_C, 0.5, 1e-12);
  EXPECT_NEAR(c.u_slope_per_C, 0.0, 1e-10);
}

TEST(TemperatureCurve, TooFewTemperatures) {
  const std::vector<double> t{20, 20, 40};
  const std::vector<double> v{1, 1.1, 2};
  const auto c = temperature_curve(t, v, 2, 25.0);
  EXPECT_FALSE(c.usable);
  EXPECT_NE(c.reason.find("needs at least 3 distinct temperatures, the data have 2"),
            std::string::npos);
}

// Runs at 20, 40, 60 (rising) then 40, 20 (falling), the falling ones 0.3 lower: hysteresis
// +0.3 found at a matching temperature.
TEST(ThermalHysteresis, RisingAgainstFalling) {
  const std::vector<double> t{20, 40, 60, 40.2, 20.1};
  const std::vector<double> v{1.0, 2.0, 3.0, 1.7, 0.7};
  const auto h = thermal_hysteresis(t, v);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->difference, 0.3, 1e-12);
  EXPECT_FALSE(thermal_hysteresis(std::vector<double>{20, 40, 60}, std::vector<double>{1, 2, 3}));
}

}  // namespace
}  // namespace accelcal::fit
