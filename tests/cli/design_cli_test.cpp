// `accelcal design` (issue 23): the seed's station reaching U(K1) <= 40 ppm and U(K0) <= 50 µg
// with its simulated coverage, a target below the resistor's limit refused, K3 and Kip given
// positions that identify them, and the chosen plan run on the sim-server meeting its prediction.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

const nlohmann::json* prediction(const nlohmann::json& design, const std::string& name) {
  for (const auto& p : design["predictions"]) {
    if (p["coefficient"] == name) return &p;
  }
  return nullptr;
}

TEST(CliDesign, SeedStationGetsADesignItsCoverageAndItsPlan) {
  const std::string plan = temp_path("designed-plan.toml");
  std::filesystem::remove(plan);
  const auto r = run_accelcal({"design", source_path("examples/design/seed-k1-k0.toml"), "--json",
                               "--verify", "400", "--write-plan", plan});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = json_of(r);
  ASSERT_TRUE(j["usable"].get<bool>());
  const auto& d = j["design"];
  EXPECT_GT(d["station_time_s"].get<double>(), 0.0);
  for (const char* name : {"K1", "K0"}) {
    const auto* p = prediction(d, name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_TRUE((*p)["met"].get<bool>()) << name;
  }
  EXPECT_LE((*prediction(d, "K1"))["expanded_ppm"].get<double>(), 40.0);
  // 400 campaigns (as DesignVerify.SeedDesignCoversAsPredicted, which says why not 200): the
  // coverage of the 95 % U in 0.93 to 0.97, with its binomial u.
  const auto& v = j["verification"];
  EXPECT_EQ(v["campaigns"], 400);
  for (const auto& c : v["coefficients"]) {
    EXPECT_GE(c["coverage"].get<double>(), 0.93) << c["coefficient"];
    EXPECT_LE(c["coverage"].get<double>(), 0.97) << c["coefficient"];
    const double cov = c["coverage"].get<double>();
    EXPECT_NEAR(c["coverage_std_uncertainty"].get<double>(), std::sqrt(cov * (1 - cov) / 400),
                1e-12);
  }
  const std::string text = read_file(plan);
  EXPECT_NE(text.find("[sequence]"), std::string::npos);
  EXPECT_NE(text.find("runs = " + std::to_string(d["runs"].get<int>())), std::string::npos);
  // The tables say the same for people.
  const auto t = run_accelcal({"design", source_path("examples/design/seed-k1-k0.toml")});
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.out.find("The cheapest design that meets every target"), std::string::npos);
  EXPECT_NE(t.out.find("U against station time"), std::string::npos);
}

TEST(CliDesign, TargetBelowTheResistorsLimitIsRefused) {
  const auto r = run_accelcal({"design", source_path("examples/design/below-resistor-limit.toml")});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(
      r.out.find("U(K1) is bounded below by R: measured with Keysight 34401A, ohm4w 1 kOhm, 1y"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("(69.3 ppm)"), std::string::npos) << r.out;
  const auto j = json_of(
      run_accelcal({"design", source_path("examples/design/below-resistor-limit.toml"), "--json"}));
  EXPECT_FALSE(j["usable"].get<bool>());
  EXPECT_TRUE(j["design"].is_null());
  ASSERT_EQ(j["unreachable"].size(), 1u);
}

TEST(CliDesign, FourPointsCannotGiveK3AndKipAndTheDesignsPositionsDo) {
  const auto r = run_accelcal({"design", source_path("examples/design/k3-kip.toml"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = json_of(r);
  bool said = false;
  for (const auto& n : j["notes"]) {
    said = said || n.get<std::string>().starts_with("four-point: K3, Kip not identified");
  }
  EXPECT_TRUE(said) << j["notes"];
  const auto& terms = j["design"]["fitted_terms"];
  EXPECT_NE(std::find(terms.begin(), terms.end(), "K3"), terms.end());
  EXPECT_NE(std::find(terms.begin(), terms.end(), "Kip"), terms.end());
}

TEST(CliDesign, BadSpecSaysWhereAndExitsTwo) {
  const std::string spec = temp_path("bad-design.toml");
  std::ofstream(spec) << "plan = \"" << source_path("examples/yu-xiong-2018/plan.toml")
                      << "\"\n[unit]\nk1_mA_per_g = 0.2\n[targets]\nK1 = \"-5 ppm\"\n";
  const auto r = run_accelcal({"design", spec});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad-design.toml:5:6 (field 'targets.K1'): a target uncertainty must be "
                       "positive"),
            std::string::npos)
      << r.err;
}

// The chosen plan, unchanged, through `accelcal run` on the sim-server (its DMM set as the plan
// says: the 100 mV range at 1 NPLC; the clock 1000 times fast): the run's stated U of the mean
// is the design's prediction (scaled by the simulated unit's K1, 0.199835 against the spec's
// 0.2 mA/g; within 2 %: the readings' own scatter enters the run's budget), meets the targets,
// and covers the simulator's true K1 and K0.
TEST(CliDesign, ChosenPlanRunsOnTheSimServerAndMeetsItsPrediction) {
  const std::string plan = temp_path("designed-run-plan.toml");
  std::filesystem::remove(plan);
  const auto d = run_accelcal(
      {"design", source_path("examples/design/seed-k1-k0.toml"), "--json", "--write-plan", plan});
  ASSERT_EQ(d.status, 0) << d.err;
  const auto design = json_of(d)["design"];
  ASSERT_EQ(design["settings"]["dmm_range"], "100 mV");
  ASSERT_EQ(design["settings"]["nplc"], 1.0);
  SimStation s("001", "designed", {},
               {{"range_V = 1\n", "range_V = 0.1\n"},
                {"nplc = 10\n", "nplc = 1\n"},
                {"time_scale = 100 ", "time_scale = 1000 "}});
  ASSERT_TRUE(s.server);
  const std::string db = temp_path("designed.db");
  std::filesystem::remove(db);
  const auto r = run_accelcal({"run", plan, "--station", s.station_file, "--db", db, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["status"], "complete");
  const std::map<std::string, std::pair<std::string, double>> truth{
      {"K1", {"k1_mA_per_g", 0.199835}}, {"K0", {"k0_ug", -260.0}}};
  for (const auto& [name, key_value] : truth) {
    const auto& [key, true_value] = key_value;
    const nlohmann::json* summary = nullptr;
    for (const auto& q : j["fit"]["summaries"]) {
      if (q["quantity"] == key) summary = &q;
    }
    ASSERT_NE(summary, nullptr) << key;
    const double stated = (*summary)["mean_uncertainty"]["expanded_uncertainty"].get<double>();
    const auto* p = prediction(design, name);
    const double scale = name == "K1" ? 0.199835 / 0.2 : 1.0;
    const double predicted = (*p)["expanded_uncertainty"].get<double>() * scale;
    EXPECT_NEAR(stated, predicted, 0.02 * predicted) << name;
    EXPECT_LE(stated, (*p)["target"].get<double>()) << name;
    EXPECT_LE(std::abs((*summary)["mean"].get<double>() - true_value), stated) << name;
  }
}

}  // namespace
}  // namespace accelcal::testing
