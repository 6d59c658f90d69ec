// [YuXiong2018] Table 1 and §4, recomputed from the data file shipped in examples/.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "accelcal/fit/four_point.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/stats/summary.hpp"

namespace accelcal {
namespace {

constexpr double kR_ohm = 500.0;  // §3.4, RX70 nominal

io::TumbleData table1() {
  return io::read_tumble_csv_file(std::string(ACCELCAL_SOURCE_DIR) +
                                  "/examples/yu-xiong-2018/table1.csv");
}

fit::FourPointOutputs currents(const io::TumbleRun& run) {
  return {run.positions[0].mean_output / kR_ohm, run.positions[1].mean_output / kR_ohm,
          run.positions[2].mean_output / kR_ohm, run.positions[3].mean_output / kR_ohm};
}

double paper_k1_mA_per_g(const io::TumbleRun& run) {
  return run.references.at(0).value_si * 1e3;
}

TEST(SeedTable1, HasTwoUnitsOfEightRuns) {
  const auto d = table1();
  ASSERT_EQ(d.runs.size(), 16u);
  EXPECT_EQ(d.runs.front().unit, "001");
  EXPECT_EQ(d.runs.back().unit, "002");
  EXPECT_EQ(d.output_unit, "mV");
}

// Seed digest §7.3: eq. (7) applied to the printed outputs differs from the printed K1 by up to
// about 1e-5 mA/g. The largest difference in the data is 1.73e-5 mA/g (unit 002, run 1), so the
// bound is 2e-5 mA/g; a unit error (mV/g vs mA/g) or a factor-of-two slip would be 1e-1.
TEST(SeedTable1, K1MatchesThePapersColumnWithinItsRounding) {
  double largest = 0.0;
  for (const auto& run : table1().runs) {
    const auto r = fit::fit_four_point(currents(run), {});
    const double k1_mA_per_g = r.k1_A_per_g * 1e3;
    largest = std::max(largest, std::abs(k1_mA_per_g - paper_k1_mA_per_g(run)));
  }
  EXPECT_LT(largest, 2e-5);
  EXPECT_GT(largest, 1e-5);  // the paper's column is not eq. (7) of its outputs
}

// Seed digest §7.3: the R that would reconcile each row lies between about 499.97 and 500.04 ohm.
TEST(SeedTable1, ReconcilingResistanceRange) {
  double lo = 1e9;
  double hi = 0.0;
  for (const auto& run : table1().runs) {
    const double e90_minus_e270_V = run.positions[1].mean_output - run.positions[3].mean_output;
    const double r_ohm = e90_minus_e270_V / (2.0 * paper_k1_mA_per_g(run) * 1e-3);
    lo = std::min(lo, r_ohm);
    hi = std::max(hi, r_ohm);
  }
  EXPECT_NEAR(lo, 499.97, 0.01);
  EXPECT_NEAR(hi, 500.04, 0.01);
}

// §4: max - min of K1 is 1.0e-5 (001) and 1.2e-5 mA/g (002), and the standard deviations
// 3.0e-6 and 4.3e-6 mA/g. Those figures come from the paper's own K1 column with the population
// formula (seed digest §7.4); the experimental s (n - 1) of the same column is larger.
TEST(SeedTable1, PapersRepeatabilityFiguresUseThePopulationFormula) {
  std::map<std::string, std::vector<double>> column;
  for (const auto& run : table1().runs) column[run.unit].push_back(paper_k1_mA_per_g(run));
  const auto s1 = stats::summarize(column["001"]);
  const auto s2 = stats::summarize(column["002"]);
  // Published to two significant digits: half a unit in the last digit.
  EXPECT_NEAR(s1.range, 1.0e-5, 0.05e-5);
  EXPECT_NEAR(s2.range, 1.2e-5, 0.05e-5);
  EXPECT_NEAR(stats::population_std_deviation(column["001"]), 3.0e-6, 0.05e-6);
  EXPECT_NEAR(stats::population_std_deviation(column["002"]), 4.3e-6, 0.05e-6);
  EXPECT_GT(std::abs(*s1.s - 3.0e-6), 0.2e-6);  // s (n - 1) = 3.25e-6: not the published figure
  EXPECT_GT(std::abs(*s2.s - 4.3e-6), 0.2e-6);
}

}  // namespace
}  // namespace accelcal
