// Turn-on to turn-on repeatability (analysis/turn_on.hpp) on tumbles made from the model with
// known answers: a bias that moves from turn-on to turn-on by stated amounts, readings that
// scatter by a stated standard deviation.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "accelcal/analysis/tumble_fit.hpp"
#include "accelcal/analysis/turn_on.hpp"
#include "accelcal/analysis/turn_on_json.hpp"
#include "accelcal/io/tumble_data.hpp"

namespace accelcal::analysis {
namespace {

constexpr double kR = 500.0;      // ohm
constexpr double kK1 = 0.2e-3;    // A/g
constexpr double kSample = 2e-6;  // V, each reading's scatter
constexpr int kSamples = 10;

// One four-point run (outputs in V) of a unit with bias k0_g and scale factor k1 (oa mounting,
// theta0 = 0, no K2 or misalignment): E = R K1 (K0 + sin(theta)).
io::TumbleRun tumble(long run, double k0_g, double k1) {
  io::TumbleRun r;
  r.unit = "001";
  r.run = run;
  for (double angle : {0.0, 90.0, 180.0, 270.0}) {
    io::PositionReading p;
    p.angle_deg = angle;
    p.mean_output = kR * k1 * (k0_g + std::sin(angle * M_PI / 180.0));
    p.s_output = kSample;
    p.samples = kSamples;
    r.positions.push_back(p);
  }
  return r;
}

// Runs of unit 001 whose bias is -250 ug moved by dk0_ug at each turn-on (K1 steady).
io::TumbleData turn_ons(const std::vector<double>& dk0_ug) {
  io::TumbleData data;
  data.output_unit = "V";
  for (std::size_t i = 0; i < dk0_ug.size(); ++i) {
    data.runs.push_back(tumble(static_cast<long>(i) + 1, (-250 + dk0_ug[i]) * 1e-6, kK1));
  }
  return data;
}

FitResult fitted(const io::TumbleData& data) {
  FitOptions s;
  s.resistance_ohm = kR;
  s.method = FitMethod::four_point;
  return fit_tumble_data(data, s);
}

TEST(TurnOn, SpreadAcrossTurnOnsLessTheInRunPart) {
  // K0 = -250 ug moved by -30, -10, +10, +30 ug at the four turn-ons: s = 25.82 ug (divisor 3,
  // sqrt(2000 / 3)); K1 moved by -40, 0, 0, +40 ppm: s = 32.66 ppm.
  const std::vector<double> dk0_ug{-30, -10, 10, 30};
  const std::vector<double> dk1_ppm{-40, 0, 0, 40};
  io::TumbleData data;
  data.output_unit = "V";
  for (int i = 0; i < 4; ++i) {
    data.runs.push_back(tumble(i + 1, (-250 + dk0_ug[i]) * 1e-6, kK1 * (1 + dk1_ppm[i] * 1e-6)));
  }
  const TurnOnRepeatability t = turn_on_repeatability(data, fitted(data), kR, 1.0);
  ASSERT_TRUE(t.usable) << t.reason;
  EXPECT_EQ(t.turn_ons, 4);
  ASSERT_EQ(t.quantities.size(), 2u);
  const TurnOnQuantity& k0 = t.quantities[0];
  const TurnOnQuantity& k1 = t.quantities[1];
  EXPECT_EQ(k0.key, "k0_ug");
  // The four-point closed form gives each K0 exactly (to rounding): their s is the moves' s.
  EXPECT_NEAR(k0.s_between, std::sqrt(2000.0 / 3.0), 1e-6);  // 1e-6 ug: the fit's rounding
  // In-run: a position mean scatters 2 uV / sqrt(10) = 0.632 uV, i.e. 1.265e-9 A; K0 is a sum of
  // two such means over 2 K1: sqrt(2) 1.265e-9 / (2 x 2e-4 A/g) = 4.47 ug (K1 within 40 ppm of
  // 2e-4, which moves this by less than 1e-4 of it).
  const double s_in_run_ug = std::sqrt(2.0) * kSample / std::sqrt(10.0) / kR / (2 * kK1) * 1e6;
  EXPECT_NEAR(k0.s_in_run, s_in_run_ug, 1e-3 * s_in_run_ug);
  EXPECT_NEAR(k0.sigma_turn_on, std::sqrt(k0.s_between * k0.s_between - k0.s_in_run * k0.s_in_run),
              1e-9);
  // 95 % chi-square interval of s with 3 dof: s sqrt(3 / 9.348) to s sqrt(3 / 0.2158)
  // (chi-square quantiles 0.975 and 0.025 of 3 dof, NIST/SEMATECH e-Handbook table 1.3.6.7.4).
  // The table's four digits carry 5e-5 relative of the quantile: 0.01 ug and 0.05 ug cover
  // what that moves the two ends (about 15 ug and 96 ug here).
  const double lo = k0.s_between * std::sqrt(3.0 / 9.348),
               hi = k0.s_between * std::sqrt(3.0 / 0.2158);
  EXPECT_NEAR(k0.sigma_lower, std::sqrt(lo * lo - s_in_run_ug * s_in_run_ug), 0.01);
  EXPECT_NEAR(k0.sigma_upper, std::sqrt(hi * hi - s_in_run_ug * s_in_run_ug), 0.05);
  EXPECT_EQ(k1.key, "k1_mA_per_g");
  EXPECT_NEAR(k1.s_between / k1.mean * 1e6, std::sqrt(3200.0 / 3.0), 1e-3);
  ASSERT_TRUE(k1.sigma_turn_on_ppm);
  // K1 = (I90 - I270) / 2g: sqrt(2) 1.265e-9 A / 2 = 0.894 nA/g in-run, 4.5 ppm of K1.
  EXPECT_NEAR(k1.s_in_run, std::sqrt(2.0) * kSample / std::sqrt(10.0) / kR / 2 * 1e3, 1e-12);
}

TEST(TurnOn, ASpreadTheReadingsExplainIsNoTurnOnSpread) {
  // Moves of -1, 0, +1, 0, 0 ug (s = 0.71 ug) beside an in-run part of 4.47 ug: the turn-on sigma
  // is 0, not the square root of a negative number; the interval's upper end, s sqrt(4 / 0.4844)
  // = 2.03 ug (chi-square quantile 0.025 of 4 dof), is below the in-run part as well.
  const io::TumbleData data = turn_ons({-1, 0, 1, 0, 0});
  const TurnOnRepeatability t = turn_on_repeatability(data, fitted(data), kR, 1.0);
  ASSERT_TRUE(t.usable);
  const TurnOnQuantity& k0 = t.quantities[0];
  EXPECT_NEAR(k0.s_between, std::sqrt(0.5), 1e-6);
  EXPECT_GT(k0.s_in_run, k0.s_between);
  EXPECT_EQ(k0.sigma_turn_on, 0.0);
  EXPECT_EQ(k0.sigma_lower, 0.0);
  EXPECT_EQ(k0.sigma_upper, 0.0);
}

TEST(TurnOn, TooFewTurnOnsSaySo) {
  const io::TumbleData data = turn_ons({0, 10});
  const TurnOnRepeatability t = turn_on_repeatability(data, fitted(data), kR, 1.0);
  EXPECT_FALSE(t.usable);
  EXPECT_NE(t.reason.find("at least 3"), std::string::npos) << t.reason;
  EXPECT_FALSE(turn_on_json(t)["usable"].get<bool>());
}

}  // namespace
}  // namespace accelcal::analysis
