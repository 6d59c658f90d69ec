#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/uncertainty/coverage.hpp"
#include "accelcal/uncertainty/input.hpp"

namespace accelcal::uncertainty {
namespace {

// [JCGM100] Table G.2 gives t_p(nu) to two decimals (three for some entries); the tolerance is
// half a unit in the last printed digit.
TEST(CoverageFactor, ReproducesGumTableG2) {
  EXPECT_NEAR(coverage_factor(0.95, kInfiniteDof, true), 1.960, 0.0005);
  EXPECT_NEAR(coverage_factor(0.99, kInfiniteDof, true), 2.576, 0.0005);
  EXPECT_NEAR(coverage_factor(0.6827, kInfiniteDof, true), 1.000, 0.0005);
  EXPECT_NEAR(coverage_factor(0.95, 1, true), 12.71, 0.005);
  EXPECT_NEAR(coverage_factor(0.95, 10, true), 2.23, 0.005);
  EXPECT_NEAR(coverage_factor(0.99, 16, true), 2.92, 0.005);
  EXPECT_NEAR(coverage_factor(0.9545, 20, true), 2.13, 0.005);
  EXPECT_NEAR(coverage_factor(0.6827, 5, true), 1.11, 0.005);
}

TEST(CoverageFactor, TruncatesOrNot) {
  EXPECT_DOUBLE_EQ(coverage_factor(0.99, 16.7, true), coverage_factor(0.99, 16, true));
  const double fractional = coverage_factor(0.99, 16.7, false);
  EXPECT_LT(fractional, coverage_factor(0.99, 16, false));
  EXPECT_GT(fractional, coverage_factor(0.99, 17, false));
  EXPECT_DOUBLE_EQ(coverage_factor(0.95, 0.4, true), coverage_factor(0.95, 1, true));
}

TEST(CoverageFactor, RejectsImpossibleArguments) {
  EXPECT_THROW(coverage_factor(1.0, 10, true), Error);
  EXPECT_THROW(coverage_factor(0.0, 10, true), Error);
  EXPECT_THROW(coverage_factor(std::nan(""), 10, true), Error);
  EXPECT_THROW(coverage_factor(0.95, 0.0, true), Error);
}

// [JCGM100] H.1.6 contributions 25, 9.7 (nu 25.6), 2.9 (50), 16.6 (2) nm with u_c = 31.7 nm:
// 31.7^4 / (25^4/18 + 9.7^4/25.6 + 2.9^4/50 + 16.6^4/2) = 1.00980e6 / 60015 = 16.83 (by hand),
// which the GUM truncates to 16.
TEST(WelchSatterthwaite, GumEndGaugeFigures) {
  const std::vector<double> u{25, 9.7, 2.9, 16.6};
  const std::vector<double> nu{18, 25.6, 50, 2};
  EXPECT_NEAR(welch_satterthwaite(31.7, u, nu), 16.83, 0.01);
}

TEST(WelchSatterthwaite, InfiniteWhenNothingIsFinite) {
  const std::vector<double> u{1, 2};
  const std::vector<double> nu{kInfiniteDof, kInfiniteDof};
  EXPECT_TRUE(std::isinf(welch_satterthwaite(std::sqrt(5.0), u, nu)));
  // One finite term alone: nu_eff = nu * (u_c / u_i)^4.
  const std::vector<double> nu2{4, kInfiniteDof};
  EXPECT_NEAR(welch_satterthwaite(std::sqrt(5.0), u, nu2), 4 * 25.0, 1e-12);
}

// [JCGM100] H.1.3.2: the comparator's three components (5.8 nm, nu 24; 3.9 nm, nu 5; 6.7 nm,
// nu 8) combine to u(d) = 9.7 nm; the GUM's nu(d) = 25.6 is eq. (G.2b) with the rounded 9.7 nm.
// Unrounded, u(d) = sqrt(93.74) = 9.682 nm and nu(d) = 9.682^4 / 345.3 = 25.45 (by hand).
TEST(Input, CombinesComponentsWithTheirDof) {
  Input d;
  d.components = {normal_component(5.8, 24), normal_component(3.9, 5), normal_component(6.7, 8)};
  EXPECT_NEAR(d.std_uncertainty(), 9.7, 0.05);
  EXPECT_NEAR(d.dof(), 25.45, 0.01);
  const std::vector<double> u{5.8, 3.9, 6.7};
  const std::vector<double> nu{24, 5, 8};
  EXPECT_NEAR(welch_satterthwaite(9.7, u, nu), 25.6, 0.05);
}

TEST(Input, TypeBDivisors) {
  EXPECT_DOUBLE_EQ(rectangular_component(1.1e-5).std_uncertainty, 1.1e-5 / std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(triangular_component(6.0).std_uncertainty, 6.0 / std::sqrt(6.0));
  EXPECT_DOUBLE_EQ(arcsine_component(0.5).std_uncertainty, 0.5 / std::sqrt(2.0));
  // beta = 0 is triangular, beta = 1 rectangular.
  EXPECT_DOUBLE_EQ(trapezoidal_component(2.0, 0.0).std_uncertainty, 2.0 / std::sqrt(6.0));
  EXPECT_NEAR(trapezoidal_component(2.0, 1.0).std_uncertainty, 2.0 / std::sqrt(3.0), 1e-15);
  EXPECT_DOUBLE_EQ(normal_from_expanded(0.1, 2.0).std_uncertainty, 0.05);
  EXPECT_DOUBLE_EQ(student_t_component(0.3, 9).std_uncertainty, 0.3);
  EXPECT_TRUE(std::isinf(rectangular_component(1.0).dof));
}

TEST(Input, TypeAFromObservations) {
  const std::vector<double> obs{10.1, 10.3, 9.9, 10.2, 10.0};
  const auto a = type_a_component(obs);
  EXPECT_DOUBLE_EQ(a.mean, 10.1);
  EXPECT_NEAR(a.component.std_uncertainty, std::sqrt(0.1 / 4.0) / std::sqrt(5.0), 1e-15);
  EXPECT_DOUBLE_EQ(a.component.dof, 4.0);
  EXPECT_THROW(type_a_component(std::vector<double>{1.0}), Error);
}

TEST(Input, RejectsBadParameters) {
  EXPECT_THROW(rectangular_component(-0.1), Error);
  EXPECT_THROW(rectangular_component(std::nan("")), Error);
  EXPECT_THROW(normal_component(1.0, 0.0), Error);
  EXPECT_THROW(normal_from_expanded(1.0, 0.0), Error);
  EXPECT_THROW(trapezoidal_component(1.0, 1.5), Error);
  EXPECT_THROW(student_t_component(1.0, kInfiniteDof), Error);
}

}  // namespace
}  // namespace accelcal::uncertainty
