// JCGM 100:2008 Annex H.3, the calibration of a thermometer: the line b(t) = y1 + y2 (t - t0)
// fitted to Table H.6 (tests/reference/data/gum-h3-thermometer.csv) with t0 = 20 °C, the
// coefficients' correlation and the predicted correction at 30 °C with its uncertainty from the
// full covariance. Tolerances are half a unit of the last digit the GUM prints.
#include <gtest/gtest.h>

#include <string>

#include "accelcal/analysis/curvefit.hpp"

namespace accelcal::analysis {
namespace {

TEST(GumH3, ThermometerLineCorrelationAndPrediction) {
  ColumnFitOptions r;
  r.file = std::string(ACCELCAL_SOURCE_DIR) + "/tests/reference/data/gum-h3-thermometer.csv";
  r.x = "t_C";
  r.y = "b_C";
  r.x0 = 20.0;
  r.at = {30.0};
  const ColumnFit cf = fit_columns(r);
  ASSERT_TRUE(cf.fit.usable) << cf.fit.reason;
  // H.3.3: y1 = -0.1712 °C, s(y1) = 0.0029 °C; y2 = 0.00218, s(y2) = 0.00067; s = 0.0035 °C.
  EXPECT_NEAR(cf.fit.coefficients[0], -0.1712, 0.00005);
  EXPECT_NEAR(cf.fit.std_uncertainty[0], 0.0029, 0.00005);
  EXPECT_NEAR(cf.fit.coefficients[1], 0.00218, 0.000005);
  EXPECT_NEAR(cf.fit.std_uncertainty[1], 0.00067, 0.000005);
  EXPECT_NEAR(cf.fit.residual_std, 0.0035, 0.00005);
  // H.3.3: r(y1, y2) = -0.930.
  EXPECT_NEAR(cf.correlation(0, 1), -0.930, 0.0005);
  EXPECT_NEAR(cf.correlation(1, 0), -0.930, 0.0005);
  // H.3.4: b(30 °C) = -0.1494 °C with u = 0.0041 °C.
  ASSERT_EQ(cf.predictions.size(), 1u);
  EXPECT_EQ(cf.predictions[0].x, 30.0);
  EXPECT_NEAR(cf.predictions[0].value, -0.1494, 0.00005);
  EXPECT_NEAR(cf.predictions[0].std_uncertainty, 0.0041, 0.00005);
  // A new observation there scatters by s besides: sqrt(0.00414^2 + 0.00350^2) = 0.0054.
  ASSERT_TRUE(cf.predictions[0].new_observation_std_uncertainty);
  EXPECT_NEAR(*cf.predictions[0].new_observation_std_uncertainty, 0.0054, 0.00005);
}

}  // namespace
}  // namespace accelcal::analysis
