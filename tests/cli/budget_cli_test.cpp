// `accelcal budget` on the seed paper's station.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;

const std::string kPlan = source_path("examples/yu-xiong-2018/plan.toml");
const std::string kData = source_path("examples/yu-xiong-2018/table1.csv");

TEST(CliBudget, SeedStationJson) {
  const auto r = run_accelcal({"budget", kPlan, "--data", kData, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // The published arithmetic: u_c = 2.66e-8 A/g, stated 2.6e-8 A/g; U = 5.2e-5 mA/g (k = 2).
  const auto& pub = j["published_budget"]["outputs"][0];
  EXPECT_EQ(pub["unit"], "mA/g");
  EXPECT_NEAR(pub["std_uncertainty"].get<double>(), 2.66e-5, 0.005e-5);
  EXPECT_NEAR(pub["stated_std_uncertainty"].get<double>(), 2.6e-5, 1e-12);
  EXPECT_NEAR(pub["stated_expanded_uncertainty"].get<double>(), 5.2e-5, 1e-12);
  // The proper budget has the record shape of `accelcal uncertainty --json`.
  const auto& proper = j["proper_budget"];
  for (const char* key : {"outputs", "budget", "output_correlation", "method"}) {
    EXPECT_TRUE(proper.contains(key)) << key;
  }
  const auto& k1 = proper["outputs"][0];
  EXPECT_EQ(k1["name"], "K1");
  EXPECT_EQ(k1["unit"], "mA/g");
  for (const char* key : {"value", "std_uncertainty", "dof_eff", "coverage_factor",
                          "expanded_uncertainty", "interval"}) {
    EXPECT_TRUE(k1.contains(key)) << key;
  }
  // u_c(K1) by hand: R's DMM part 0.06/sqrt(3) ohm and temperature part 0.0375/sqrt(3) ohm at
  // 4e-4 (mA/g)/ohm, the DMM gain 4e-5/sqrt(3) at 0.2 mA/g: sqrt(1.386e-5^2 + 8.66e-6^2 +
  // 4.62e-6^2) = 1.70e-5 mA/g.
  EXPECT_NEAR(k1["std_uncertainty"].get<double>(), 1.70e-5, 0.005e-5);
  EXPECT_EQ(proper["output_correlation"]["outputs"].size(), 4u);
  ASSERT_EQ(j["runs"].size(), 16u);
  EXPECT_NEAR(j["runs"][0]["budget"]["outputs"][0]["value"].get<double>(), 0.1998351, 1e-10);
  // Per unit and coefficient: predicted and observed spread with the chi-square p-value.
  int k1_rows = 0;
  for (const auto& s : j["repeatability"]) {
    for (const char* key :
         {"unit", "coefficient", "observed_s", "predicted_sd", "p_value", "verdict"}) {
      EXPECT_TRUE(s.contains(key)) << key;
    }
    if (s["coefficient"] != "K1") continue;
    ++k1_rows;
    EXPECT_NEAR(s["predicted_sd"].get<double>(), 8.66e-6, 0.01e-6);
    const std::string expected = s["unit"] == "002" ? "consistent" : "less_than_predicted";
    EXPECT_EQ(s["verdict"], expected) << s["unit"];
  }
  EXPECT_EQ(k1_rows, 2);
}

TEST(CliBudget, TablesAndMonteCarlo) {
  const auto r = run_accelcal({"budget", kPlan, "--data", kData, "--mc", "50000"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("The published arithmetic (Yu & Xiong 2018 eq. 18)"));
  EXPECT_THAT(r.out, HasSubstr("Budget of K1 (mA/g)"));
  EXPECT_THAT(r.out, HasSubstr("Run-to-run spread against the random components alone"));
  EXPECT_THAT(r.out, HasSubstr("Monte Carlo (JCGM 101): 50000 trials"));
  const auto j = nlohmann::json::parse(
      run_accelcal({"budget", kPlan, "--data", kData, "--mc", "20000", "--json"}).out);
  EXPECT_EQ(j["runs"][3]["monte_carlo"]["trials"], 20000);
  EXPECT_NEAR(j["runs"][3]["monte_carlo"]["outputs"][0]["std_uncertainty"].get<double>(), 1.70e-5,
              0.05e-5);  // within 3 % at 2e4 trials
  const auto nominal = run_accelcal({"budget", kPlan});
  EXPECT_EQ(nominal.status, 0) << nominal.err;
}

TEST(CliBudget, BadPlans) {
  auto r = run_accelcal({"budget", source_path("tests/cli/bad/plan/unknown_instrument.toml")});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown_instrument.toml:1:1 (field 'dmm')"));
  EXPECT_THAT(r.err, HasSubstr("no catalogue entry 'fluke-8846a'"));
  r = run_accelcal({"budget", source_path("tests/cli/bad/plan/missing_resistor.toml")});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("missing 'resistor' in the file"));
  r = run_accelcal({"budget", kPlan, "--data", source_path("tests/cli/bad/nan.csv")});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("nan.csv:2:22"));
}

}  // namespace
}  // namespace accelcal::testing
