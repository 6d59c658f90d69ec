#include <gtest/gtest.h>

#include <cmath>

#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/stats/summary.hpp"

namespace accelcal::stats {
namespace {

// 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sum of squared deviations 32, so s = sqrt(32/7) and the
// population figure is sqrt(32/8) = 2 (worked by hand).
TEST(Summary, ExperimentalStandardDeviationDividesByNMinusOne) {
  const std::vector<double> v{2, 4, 4, 4, 5, 5, 7, 9};
  const Summary s = summarize(v);
  EXPECT_EQ(s.n, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  ASSERT_TRUE(s.s);
  EXPECT_DOUBLE_EQ(*s.s, std::sqrt(32.0 / 7.0));
  EXPECT_DOUBLE_EQ(*s.s_mean, std::sqrt(32.0 / 7.0) / std::sqrt(8.0));
  EXPECT_DOUBLE_EQ(s.min, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 9.0);
  EXPECT_DOUBLE_EQ(s.range, 7.0);
  EXPECT_EQ(s.dof(), 7u);
  EXPECT_DOUBLE_EQ(population_std_deviation(v), 2.0);
}

// A large common offset must not eat the spread (the naive sum-of-squares formula loses all
// digits here): values 1e9 + {4, 7, 13, 16} have s = sqrt(90/3) exactly.
TEST(Summary, StableUnderLargeOffset) {
  const std::vector<double> v{1e9 + 4, 1e9 + 7, 1e9 + 13, 1e9 + 16};
  const Summary s = summarize(v);
  EXPECT_DOUBLE_EQ(s.mean, 1e9 + 10);
  EXPECT_NEAR(*s.s, std::sqrt(30.0), 1e-12);
}

TEST(Summary, SingleValueHasNoSpread) {
  const std::vector<double> v{0.199835};
  const Summary s = summarize(v);
  EXPECT_EQ(s.n, 1u);
  EXPECT_FALSE(s.s);
  EXPECT_FALSE(s.s_mean);
  EXPECT_DOUBLE_EQ(s.range, 0.0);
}

TEST(Summary, RejectsEmptyAndNonFinite) {
  EXPECT_THROW(summarize(std::vector<double>{}), Error);
  EXPECT_THROW(summarize(std::vector<double>{1.0, std::nan("")}), Error);
  EXPECT_THROW(population_std_deviation(std::vector<double>{}), Error);
}

}  // namespace
}  // namespace accelcal::stats
