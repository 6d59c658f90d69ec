#include <gtest/gtest.h>

#include <cmath>

#include <random>

#include "accelcal/core/error.hpp"
#include "accelcal/fit/four_point.hpp"
#include "tumble_simulation.hpp"

namespace accelcal::fit {
namespace {

using model::Coefficients;
using model::Mounting;

// Readings from the forward model at the four nominal positions.
FourPointOutputs simulate(const Coefficients& c, Mounting m, double theta0_rad, double g) {
  auto at = [&](double deg) { return testing::current_at(c, m, deg, theta0_rad, g); };
  return {at(0.0), at(90.0), at(180.0), at(270.0)};
}

FourPointOptions options_for(Mounting m, double theta0_rad, double g) {
  FourPointOptions o;
  o.mounting = m;
  o.level_angle_rad = theta0_rad;
  o.gravity_g = g;
  return o;
}

// Round trip: coefficients the four points identify (K0, K1, K2, one misalignment) are drawn at
// random, readings made by the forward model with theta0 != 0, and solved back. Tolerances are
// those of the acceptance criteria: 1e-12 relative on K1, 1e-12 rad, 1e-12 g, 1e-12 g/g^2;
// rounding in the forward model and the solution is at the 1e-16 level of the outputs.
TEST(FourPoint, RoundTripRecoversRandomCoefficients) {
  std::mt19937_64 rng(20181112);
  std::uniform_real_distribution<double> k1(0.5e-3, 2.0e-3);       // A/g
  std::uniform_real_distribution<double> k0(-5e-3, 5e-3);          // g
  std::uniform_real_distribution<double> k2(-1e-4, 1e-4);          // g/g^2
  std::uniform_real_distribution<double> delta(-2e-3, 2e-3);       // rad
  std::uniform_real_distribution<double> theta0(-1e-3, 1e-3);      // rad
  std::uniform_real_distribution<double> gravity(0.9970, 1.0030);  // g_n
  std::bernoulli_distribution sign(0.5);
  for (int i = 0; i < 1000; ++i) {
    Coefficients c;
    c.k1_A_per_g = sign(rng) ? k1(rng) : -k1(rng);
    c.k0_g = k0(rng);
    c.k2_g_per_g2 = k2(rng);
    const Mounting m =
        i % 2 == 0 ? Mounting::output_axis_along_head : Mounting::pendulous_axis_along_head;
    const double misalignment = delta(rng);
    (m == Mounting::output_axis_along_head ? c.delta_o_rad : c.delta_p_rad) = misalignment;
    const double t0 = theta0(rng);
    const double g = gravity(rng);
    SCOPED_TRACE("case " + std::to_string(i));

    const auto r = fit_four_point(simulate(c, m, t0, g), options_for(m, t0, g));
    ASSERT_TRUE(r.usable) << r.reason;
    EXPECT_NEAR(r.k1_A_per_g / c.k1_A_per_g, 1.0, 1e-12);
    EXPECT_NEAR(r.misalignment_rad, misalignment, 1e-12);
    EXPECT_NEAR(r.k0_g, c.k0_g, 1e-12);
    EXPECT_NEAR(r.k2_g_per_g2, c.k2_g_per_g2, 1e-12);
  }
}

// The seed's eq. (7) at theta0 = 0 is K1 = (E90 - E270) / (2 g R).
TEST(FourPoint, LevelBaseReducesToDifferenceOverTwoG) {
  const FourPointOutputs out{0.0601e-3 / 500, 99.9047e-3 / 500, -0.1018e-3 / 500,
                             -99.9304e-3 / 500};
  const auto r = fit_four_point(out, {});
  EXPECT_DOUBLE_EQ(r.k1_A_per_g, (out.at_90_A - out.at_270_A) / 2.0);
  // K0 = (E0 + E180) / (2 K1 R), delta_o = -(E0 - E180) / (2 g K1 R) at theta0 = 0.
  EXPECT_DOUBLE_EQ(r.k0_g, (out.at_0_A + out.at_180_A) / (2.0 * r.k1_A_per_g));
  EXPECT_DOUBLE_EQ(r.misalignment_rad, (out.at_180_A - out.at_0_A) / (2.0 * r.k1_A_per_g));
}

// docs/reference-values.md §2: K1 = 1.2 mA/g with K3 = 2 ug/g^3 gives 1.2000024 mA/g from four
// points. The folded K1 then divides the other three: each is reported as its value / (1 + K3 g^2).
// Kip = 20 ug/g^2 is present and must change nothing at theta0 = 0.
TEST(FourPoint, K3FoldsIntoK1AndKipIsUnseen) {
  Coefficients c = testing::standards_notes_case();
  const auto r = fit_four_point(simulate(c, Mounting::output_axis_along_head, 0.0, 1.0), {});
  const double fold = 1.0 + 2e-6;
  EXPECT_NEAR(r.k1_A_per_g, 1.2000024e-3, 1e-15);
  EXPECT_NEAR(r.k0_g, 50e-6 / fold, 1e-16);
  EXPECT_NEAR(r.k2_g_per_g2, 10e-6 / fold, 1e-16);
  EXPECT_NEAR(r.misalignment_rad, 100e-6 / fold, 1e-16);

  c.kip_g_per_g2 = 0.0;
  const auto without_kip =
      fit_four_point(simulate(c, Mounting::output_axis_along_head, 0.0, 1.0), {});
  EXPECT_NEAR(without_kip.k2_g_per_g2, r.k2_g_per_g2, 1e-18);
  EXPECT_NEAR(without_kip.k0_g, r.k0_g, 1e-18);
}

// At theta0 = 0, Kpp enters K0 as + Kpp g^2 and K2 as - Kpp, as the result's limitations say.
TEST(FourPoint, KppFoldsIntoK0AndK2) {
  Coefficients c;
  c.k1_A_per_g = 1.0e-3;
  c.k0_g = 50e-6;
  c.k2_g_per_g2 = 10e-6;
  c.kpp_g_per_g2 = 7e-6;
  const double g = 0.9993;
  const auto r = fit_four_point(simulate(c, Mounting::output_axis_along_head, 0.0, g),
                                options_for(Mounting::output_axis_along_head, 0.0, g));
  EXPECT_NEAR(r.k0_g, 50e-6 + 7e-6 * g * g, 1e-15);
  EXPECT_NEAR(r.k2_g_per_g2, 10e-6 - 7e-6, 1e-15);
  EXPECT_NEAR(r.k1_A_per_g, 1.0e-3, 1e-18);
  ASSERT_EQ(r.limitations.size(), 3u);
  EXPECT_NE(r.limitations[1].find("Kpp"), std::string::npos);
}

TEST(FourPoint, KoFoldsInPendulousMounting) {
  Coefficients c;
  c.k1_A_per_g = 1.0e-3;
  c.koo_g_per_g2 = 7e-6;
  c.kpp_g_per_g2 = 3e-6;  // a_p = 0 in this mounting: no effect
  const auto m = Mounting::pendulous_axis_along_head;
  const auto r = fit_four_point(simulate(c, m, 0.0, 1.0), options_for(m, 0.0, 1.0));
  EXPECT_NEAR(r.k0_g, 7e-6, 1e-15);
  EXPECT_NEAR(r.k2_g_per_g2, -7e-6, 1e-15);
  EXPECT_NE(r.limitations[1].find("Koo"), std::string::npos);
}

TEST(FourPoint, ZeroScaleFactorIsNotUsable) {
  const auto r = fit_four_point({1e-6, 1e-6, 1e-6, 1e-6}, {});
  EXPECT_FALSE(r.usable);
  EXPECT_NE(r.reason.find("K1 is zero"), std::string::npos);
}

TEST(FourPoint, RejectsNonFiniteOutputsAndBadOptions) {
  EXPECT_THROW(fit_four_point({std::nan(""), 1e-4, 0, -1e-4}, {}), Error);
  FourPointOptions o;
  o.level_angle_rad = 0.5;  // > pi/8
  EXPECT_THROW(fit_four_point({0, 1e-4, 0, -1e-4}, o), Error);
  o = {};
  o.gravity_g = 0.0;
  EXPECT_THROW(fit_four_point({0, 1e-4, 0, -1e-4}, o), Error);
  o = {};
  o.level_angle_rad = std::nan("");
  EXPECT_THROW(fit_four_point({0, 1e-4, 0, -1e-4}, o), Error);
  o = {};
  o.angle_tolerance_deg = -1.0;
  EXPECT_THROW(o.validate(), Error);
}

TEST(FourPointPosition, MatchesWithinToleranceModulo360) {
  EXPECT_EQ(four_point_position(0.0, 1e-3), 0);
  EXPECT_EQ(four_point_position(359.9995, 1e-3), 0);
  EXPECT_EQ(four_point_position(360.0, 1e-3), 0);
  EXPECT_EQ(four_point_position(90.0009, 1e-3), 1);
  EXPECT_EQ(four_point_position(-90.0, 1e-3), 3);
  EXPECT_EQ(four_point_position(540.0, 1e-3), 2);
  EXPECT_EQ(four_point_position(90.002, 1e-3), -1);
  EXPECT_EQ(four_point_position(45.0, 1e-3), -1);
  EXPECT_EQ(four_point_position(std::nan(""), 1e-3), -1);
}

}  // namespace
}  // namespace accelcal::fit
