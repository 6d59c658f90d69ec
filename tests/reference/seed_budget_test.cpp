// [YuXiong2018] §3: the K1 budget as published, and its sensitivities against the closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "accelcal/core/error.hpp"
#include "accelcal/fit/four_point.hpp"
#include "accelcal/seed/published_budget.hpp"
#include "accelcal/uncertainty/type_b.hpp"

namespace accelcal::seed {
namespace {

using uncertainty::rectangular_std_uncertainty;
using uncertainty::root_sum_of_squares;

// The standard uncertainties as printed: eqs. (8), (10), (12), (16).
PublishedK1Inputs as_printed() {
  PublishedK1Inputs in;
  in.u_level_angle_rad = 2.9e-6;
  in.u_output_V = 6.4e-6;
  in.u_indexing_angle_rad = 2.8e-5;
  in.u_resistance_ohm = 0.04;
  return in;
}

// §3.5: u_c(K1) = 2.6e-8 A/g. From the printed u(x) eq. (18) gives 2.66e-8 A/g, which the paper
// states with two digits as 2.6e-8 (truncated); the test requires exactly that truncation, and
// each term's contribution as it follows from eqs. (11), (15), (17).
TEST(SeedBudget, Eq18AsPublished) {
  const auto b = published_k1_budget(as_printed());
  ASSERT_EQ(b.terms.size(), 4u);
  EXPECT_EQ(b.terms[0].contribution_A_per_g, 0.0);              // theta0: zero at theta0 = 0
  EXPECT_NEAR(b.terms[1].contribution_A_per_g, 6.4e-9, 1e-21);  // 6.4e-6 V / (2 * 500 ohm)
  EXPECT_NEAR(b.terms[2].contribution_A_per_g, 2.8e-9, 1e-21);  // 0.2 V / (4 * 500) * 2.8e-5
  EXPECT_NEAR(b.terms[3].contribution_A_per_g, 1.6e-8, 1e-20);  // 0.2 / (2 * 500^2) * 0.04
  EXPECT_NEAR(b.u_c_A_per_g,
              std::sqrt(4 * 6.4e-9 * 6.4e-9 + 4 * 2.8e-9 * 2.8e-9 + 2 * 1.6e-8 * 1.6e-8), 1e-22);
  EXPECT_EQ(std::floor(b.u_c_A_per_g * 1e9) / 10.0, 2.6);  // 2.66e-8 truncated: 2.6e-8
  // U = k u_c with u_c stated as the paper does (two digits, truncated): 5.2e-5 mA/g.
  const double stated_u_c = std::floor(b.u_c_A_per_g * 1e9) / 10.0 * 1e-8;
  EXPECT_NEAR(b.coverage_factor * stated_u_c * 1e3, 5.2e-5, 1e-18);
  EXPECT_DOUBLE_EQ(b.expanded_A_per_g, 2.0 * b.u_c_A_per_g);
}

// §3: the printed standard uncertainties follow from the bounds with a / sqrt(3).
TEST(SeedBudget, StandardUncertaintiesFromBounds) {
  EXPECT_NEAR(rectangular_std_uncertainty(5e-6), 2.9e-6, 0.05e-6);    // eq. (8)
  EXPECT_NEAR(rectangular_std_uncertainty(1.1e-5), 6.4e-6, 0.05e-6);  // eq. (10)
  const double u_theta_arcsec =
      root_sum_of_squares(rectangular_std_uncertainty(10.0), rectangular_std_uncertainty(0.36));
  EXPECT_NEAR(u_theta_arcsec, 5.8, 0.05);  // eq. (12)
  EXPECT_NEAR(u_theta_arcsec * std::numbers::pi / 648000.0, 2.8e-5, 0.05e-5);
  const double u_r =
      root_sum_of_squares(rectangular_std_uncertainty(0.06), rectangular_std_uncertainty(0.0375));
  EXPECT_NEAR(u_r, 0.04, 0.005);  // eq. (16): 0.0408 printed as 0.04
  EXPECT_THROW(rectangular_std_uncertainty(-1.0), Error);
}

// The sensitivities of eqs. (9), (11), (17) against central finite differences of the closed
// form (eq. 7), level and tilted. Eq. (9) is dK1/dtheta0 and eq. (17) dK1/dR exactly; eq. (11)
// lumps the readings: it equals dK1/dE90 + dK1/dE180. Steps near the cube root of machine
// epsilon times each variable's scale leave a truncation error far below the 1e-7 required.
TEST(SeedBudget, SensitivitiesAgreeWithFiniteDifferences) {
  for (double theta0 : {0.0, 2e-3}) {
    SCOPED_TRACE(theta0);
    PublishedK1Inputs in = as_printed();
    in.level_angle_rad = theta0;
    in.e0_V = 0.06e-3;
    in.e180_V = -0.10e-3;
    const auto b = published_k1_budget(in);

    struct Point {
      double e0, e90, e180, e270, r, t0;
    };
    auto k1 = [](const Point& p) {
      fit::FourPointOptions o;
      o.level_angle_rad = p.t0;
      return fit::fit_four_point({p.e0 / p.r, p.e90 / p.r, p.e180 / p.r, p.e270 / p.r}, o)
          .k1_A_per_g;
    };
    const Point x{in.e0_V, in.e90_V, in.e180_V, in.e270_V, in.resistance_ohm, theta0};
    auto central = [&](double Point::*field, double h) {
      Point up = x;
      Point down = x;
      up.*field += h;
      down.*field -= h;
      return (k1(up) - k1(down)) / (2 * h);
    };
    const double d_e90 = central(&Point::e90, 1e-6);
    const double d_e180 = central(&Point::e180, 1e-6);
    const double d_r = central(&Point::r, 1e-3);
    const double d_t0 = central(&Point::t0, 1e-6);

    EXPECT_NEAR(b.terms[0].sensitivity, d_t0, 1e-7 * std::abs(d_t0));
    EXPECT_NEAR(b.terms[1].sensitivity, d_e90 + d_e180, 1e-7 * std::abs(d_e90));
    EXPECT_NEAR(b.terms[3].sensitivity, d_r, 1e-7 * std::abs(d_r));
  }
}

}  // namespace
}  // namespace accelcal::seed
