#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "accelcal/core/dual.hpp"

namespace accelcal::ad {
namespace {

using D = Dual<double>;

D seed(double x) {
  return D(x, 1.0);
}

// Each elementary function against its derivative written out by hand.
TEST(Dual, ElementaryDerivatives) {
  const double x = 0.37;
  EXPECT_DOUBLE_EQ(sin(seed(x)).d, std::cos(x));
  EXPECT_DOUBLE_EQ(cos(seed(x)).d, -std::sin(x));
  EXPECT_DOUBLE_EQ(tan(seed(x)).d, 1.0 / (std::cos(x) * std::cos(x)));
  EXPECT_DOUBLE_EQ(asin(seed(x)).d, 1.0 / std::sqrt(1 - x * x));
  EXPECT_DOUBLE_EQ(acos(seed(x)).d, -1.0 / std::sqrt(1 - x * x));
  EXPECT_DOUBLE_EQ(atan(seed(x)).d, 1.0 / (1 + x * x));
  EXPECT_DOUBLE_EQ(exp(seed(x)).d, std::exp(x));
  EXPECT_DOUBLE_EQ(log(seed(x)).d, 1.0 / x);
  EXPECT_DOUBLE_EQ(log10(seed(x)).d, 1.0 / (x * std::numbers::ln10));
  EXPECT_DOUBLE_EQ(sqrt(seed(x)).d, 0.5 / std::sqrt(x));
  EXPECT_DOUBLE_EQ(abs(seed(-x)).d, -1.0);
  EXPECT_DOUBLE_EQ(pow(seed(x), 3.0).d, 3 * x * x);
  EXPECT_DOUBLE_EQ(pow(seed(-2.0), 2.0).d, -4.0);  // constant exponent: negative base is fine
  EXPECT_DOUBLE_EQ(pow(seed(x), D(2.5)).d, 2.5 * std::pow(x, 1.5));
  EXPECT_DOUBLE_EQ(pow(D(2.0), seed(x)).d, std::pow(2.0, x) * std::log(2.0));
}

TEST(Dual, QuotientAndAtan2) {
  const D y = seed(0.3);
  const D x(0.8);
  EXPECT_DOUBLE_EQ((y / x).d, 1.0 / 0.8);
  EXPECT_DOUBLE_EQ((1.0 / seed(4.0)).d, -1.0 / 16.0);
  EXPECT_DOUBLE_EQ(atan2(y, x).d, 0.8 / (0.64 + 0.09));
  EXPECT_DOUBLE_EQ(atan2(D(0.3), seed(0.8)).d, -0.3 / (0.64 + 0.09));
}

TEST(Dual, MinMaxFollowTheSelectedBranch) {
  EXPECT_DOUBLE_EQ(min(seed(1.0), D(2.0)).d, 1.0);
  EXPECT_DOUBLE_EQ(min(seed(3.0), D(2.0)).d, 0.0);
  EXPECT_DOUBLE_EQ(max(seed(3.0), D(2.0)).d, 1.0);
}

// Nested duals: f = x^3 y^2 has d3f/dx dy^2 = 6 x^2 and d2f/dx dy = 6 x^2 y.
TEST(Dual, NestedGivesMixedThirdDerivative) {
  using D3 = Dual<Dual<Dual<double>>>;
  const double x0 = 1.3;
  const double y0 = -0.7;
  // x seeded on the outer level, y on the two inner ones.
  const D3 x(Dual<Dual<double>>(Dual<double>(x0, 0.0), Dual<double>(0.0, 0.0)),
             Dual<Dual<double>>(Dual<double>(1.0, 0.0), Dual<double>(0.0, 0.0)));
  const D3 y(Dual<Dual<double>>(Dual<double>(y0, 1.0), Dual<double>(1.0, 0.0)),
             Dual<Dual<double>>(Dual<double>(0.0, 0.0), Dual<double>(0.0, 0.0)));
  const D3 f = x * x * x * y * y;
  EXPECT_DOUBLE_EQ(primal(f), x0 * x0 * x0 * y0 * y0);
  EXPECT_DOUBLE_EQ(f.d.d.v, 6 * x0 * x0 * y0);
  EXPECT_DOUBLE_EQ(f.d.d.d, 6 * x0 * x0);
}

}  // namespace
}  // namespace accelcal::ad
