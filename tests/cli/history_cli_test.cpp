// A unit's history through the whole station (issue 19): a simulated unit that ages, calibrated
// once a year by `run` on the simulated station with its clock at each date, then `history`.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// The example campaign (two runs) of unit 001 on its simulated station at `date`: a unit whose
// coefficients of 2022-03-01 drift by 20 ppm/year (K1) and 30 µg/year (K0); each date's noise
// from a seed of its own.
void calibrate_at(const std::string& db, const std::string& date, int seed,
                  const std::string& chamber_C = "23") {
  std::string plan = read_file(source_path("examples/station/campaign-001.toml"));
  replace_all(plan, "runs = 8", "runs = 2");
  const std::string plan_file = temp_path("history-plan.toml");
  std::ofstream(plan_file, std::ios::trunc) << plan;
  SimStation s("001", "history-" + date, {},
               {{"[simulator]\n", "[simulator]\ndate = " + date + "T09:00:00Z\n"},
                {"seed = 1\n", "seed = " + std::to_string(seed) + "\n"},
                {"chamber_C = 23\n", "chamber_C = " + chamber_C + "\n"},
                {"[simulator.unit]\n",
                 "[simulator.unit]\nreference_date = 2022-03-01\nk1_drift_ppm_per_year = 20\n"
                 "k0_drift_ug_per_year = 30\n"}});
  ASSERT_TRUE(s.server);
  const auto r = run_accelcal({"run", plan_file, "--station", s.station_file, "--db", db});
  ASSERT_EQ(r.status, 0) << r.err;
}

const nlohmann::json& coefficient(const nlohmann::json& h, const std::string& name) {
  for (const auto& c : h["coefficients"]) {
    if (c["quantity"] == name) return c;
  }
  static const nlohmann::json none;
  ADD_FAILURE() << "no " << name << " in the history";
  return none;
}

// Done-when of issue 19: five dates over four years recover both drifts within twice their
// stated standard uncertainty, with each step's E_n and a recommended date.
TEST(CliHistory, FiveYearlyCalibrationsOfAnAgingUnit) {
  const std::string db = temp_path("history-five.db");
  fs::remove(db);
  int seed = 11;
  for (const char* date : {"2022-03-01", "2023-03-01", "2024-03-01", "2025-03-01", "2026-03-01"}) {
    calibrate_at(db, date, seed++);
  }
  const auto r = run_accelcal({"history", "001", "--db", db, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto h = nlohmann::json::parse(r.out);
  ASSERT_EQ(h["calibrations"].size(), 5u);
  EXPECT_EQ(h["calibrations"][0]["date_utc"].get<std::string>().substr(0, 10), "2022-03-01");
  EXPECT_EQ(h["calibrations"][4]["date_utc"].get<std::string>().substr(0, 10), "2026-03-01");
  const auto& k1 = coefficient(h, "K1");
  const auto& k0 = coefficient(h, "K0");
  ASSERT_TRUE(k1["drift"]["available"]);
  // K1's rate in ppm of its value per year; the simulated unit's 20 ppm/year.
  const double k1_value = k1["points"][0]["value"];
  const double k1_rate_ppm = k1["drift"]["rate_per_year"].get<double>() / k1_value * 1e6;
  const double k1_u_ppm = k1["drift"]["u_rate_per_year"].get<double>() / k1_value * 1e6;
  EXPECT_NEAR(k1_rate_ppm, 20.0, 2.0 * k1_u_ppm);
  EXPECT_NEAR(k0["drift"]["rate_per_year"].get<double>(), 30.0,
              2.0 * k0["drift"]["u_rate_per_year"].get<double>());
  std::cerr << "DEBUG k0 " << k0["drift"].dump() << "\nDEBUG k1 " << k1["drift"].dump()
            << "\nDEBUG bands " << k0["bands"].dump() << k0["interval"].dump()
            << k1["interval"].dump() << "\nDEBUG shared " << k0["points"][0]["shared"].dump()
            << "\nDEBUG steps " << k0["steps"].dump() << "\n";
  // Issue 45: the five calibrations share the station's DMM, resistor, level, grating and g;
  // with their covariance the K0 drift's u is about 0.55 ug/year and its Birge ratio about 0.8,
  // where counting the shared parts as independent gave 14 ug/year, a Birge ratio of 0.03 and
  // |t| = 2.1, and called each year's change of 30 ug consistent (E_n about 0.24).
  EXPECT_EQ(k0["drift"]["method"], "generalised least squares");
  EXPECT_GT(k0["drift"]["shared_sources"].get<int>(), 0);
  EXPECT_LT(k0["drift"]["u_rate_per_year"].get<double>(), 2.0);
  EXPECT_GT(k0["drift"]["birge_ratio"].get<double>(), 0.2);
  EXPECT_TRUE(k0["drift"]["significant"].get<bool>());
  for (const auto& s : k0["steps"]) EXPECT_GT(s["normalised_error"].get<double>(), 1.0) << s;
  ASSERT_EQ(k0["bands"].size(), 2u);
  EXPECT_LT(k0["bands"][0]["u_next_calibration"].get<double>(),
            k0["bands"][0]["u_line"].get<double>());
  for (const auto* c : {&k1, &k0}) {
    ASSERT_EQ((*c)["steps"].size(), 4u);
    for (const auto& s : (*c)["steps"]) EXPECT_TRUE(s["normalised_error"].is_number());
  }
  EXPECT_TRUE(h["next_calibration_utc"].is_string()) << h["next_calibration_basis"];
  EXPECT_GT(h["next_calibration_utc"].get<std::string>(), "2026-03-01");
  // The page: a chart per coefficient with data, nothing fetched, the JSON embedded.
  const std::string page = temp_path("history-001.html");
  fs::remove(page);
  ASSERT_EQ(run_accelcal({"history", "001", "--db", db, "--html", page}).status, 0);
  const std::string html = read_file(page);
  for (const char* id : {"chart-K1-23C", "chart-K0-23C"}) {
    EXPECT_THAT(html, HasSubstr(std::string("id=\"") + id + "\"")) << id;
  }
  for (auto a = html.find("//"); a != std::string::npos; a = html.find("//", a + 2)) {
    if (html.compare(a, 13, "//www.w3.org/") == 0 || html.compare(a, 3, "// ") == 0) continue;
    if (a > 0 && html[a - 1] == ':') ADD_FAILURE() << "an address: " << html.substr(a - 6, 40);
  }
  EXPECT_THAT(html, HasSubstr("next calibration " + h["next_calibration_utc"].get<std::string>()));
  const std::string open = "<script type=\"application/json\" id=\"accelcal-history-data\">";
  const auto at = html.find(open);
  ASSERT_NE(at, std::string::npos);
  const auto end = html.find("</script>", at);
  EXPECT_EQ(nlohmann::json::parse(html.substr(at + open.size(), end - at - open.size())), h);
  // The certificate of the latest calibration states the recommended date of the history as
  // it stands then; one of the second has none (two dates).
  const std::string lab = source_path("examples/lab/lab.toml");
  const auto latest =
      run_accelcal({"certificate", "issue", "--run", "5", "--db", db, "--lab", lab, "--json"});
  ASSERT_EQ(latest.status, 0) << latest.err;
  const auto shown = nlohmann::json::parse(
      run_accelcal({"certificate", "show", "--run", "5", "--db", db, "--json"}).out);
  EXPECT_EQ(shown["document"]["calibration"]["next_calibration_utc"], h["next_calibration_utc"]);
  ASSERT_EQ(run_accelcal({"certificate", "issue", "--run", "2", "--db", db, "--lab", lab}).status,
            0);
  const auto second = nlohmann::json::parse(
      run_accelcal({"certificate", "show", "--run", "2", "--db", db, "--json"}).out);
  EXPECT_TRUE(second["document"]["calibration"]["next_calibration_utc"].is_null());
  // The tables say the same.
  const auto text = run_accelcal({"history", "001", "--db", db});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("unit 001: 5 calibration(s) from 2022-03-01 to 2026-03-01"));
  EXPECT_THAT(text.out, HasSubstr("recommended next calibration: "));
}

// Two dates: the change and its E_n, and no interval, with the reason. The room was at 22.4 °C
// one year and 23.6 °C the next: one set point, one history (not two of one point each).
TEST(CliHistory, TwoDatesGiveTheChangeButNoInterval) {
  const std::string db = temp_path("history-two.db");
  fs::remove(db);
  calibrate_at(db, "2023-06-01", 31, "22.4");
  calibrate_at(db, "2024-06-01", 32, "23.6");
  const auto r = run_accelcal({"history", "001", "--db", db, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto h = nlohmann::json::parse(r.out);
  const auto& k1 = coefficient(h, "K1");
  int k1_histories = 0;
  for (const auto& c : h["coefficients"]) k1_histories += c["quantity"] == "K1" ? 1 : 0;
  EXPECT_EQ(k1_histories, 1);
  EXPECT_NEAR(k1["temperature_C"].get<double>(), 22.4, 0.15);
  ASSERT_EQ(k1["steps"].size(), 1u);
  EXPECT_TRUE(k1["steps"][0]["normalised_error"].is_number());
  EXPECT_FALSE(k1["drift"]["available"]);
  EXPECT_FALSE(k1["interval"]["available"]);
  EXPECT_THAT(k1["interval"]["reason"].get<std::string>(),
              HasSubstr("three or more calibration dates, this history has 2"));
  EXPECT_TRUE(h["next_calibration_utc"].is_null());
  const auto unknown = run_accelcal({"history", "SN-404", "--db", db});
  EXPECT_EQ(unknown.status, 2);
  EXPECT_THAT(unknown.err, HasSubstr("no complete run of unit 'SN-404'"));
}

// Imported runs join the history once they carry their plan and their date (db import --plan
// --date): the same file at three dates is a unit that did not change.
TEST(CliHistory, ImportedRunsWithTheirPlanAndDate) {
  const std::string db = temp_path("history-imported.db");
  fs::remove(db);
  const std::string csv = source_path("examples/long-form/sn1042.csv");
  const std::string plan = source_path("examples/yu-xiong-2018/plan.toml");
  for (const char* date : {"2021-01-15", "2022-01-14", "2023-01-16"}) {
    const auto r =
        run_accelcal({"db", "import", csv, "--db", db, "--plan", plan, "--date", date, "--again"});
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const auto r = run_accelcal({"history", "SN1042", "--db", db, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto h = nlohmann::json::parse(r.out);
  ASSERT_EQ(h["calibrations"].size(), 3u);
  EXPECT_EQ(h["calibrations"][1]["date_utc"], "2022-01-14T00:00:00.000Z");
  const auto& k1 = coefficient(h, "K1");
  ASSERT_TRUE(k1["drift"]["available"]);
  EXPECT_NEAR(k1["drift"]["rate_per_year"].get<double>(), 0.0, 1e-12);
  EXPECT_FALSE(k1["drift"]["significant"]);
  // The seed plan has no [limits]: no tolerance, no interval, and the history says why.
  EXPECT_TRUE(h["next_calibration_utc"].is_null());
  EXPECT_THAT(k1["interval"]["reason"].get<std::string>(), HasSubstr("no tolerance"));
  // Without its plan an import has no uncertainty, and is left out with a note.
  ASSERT_EQ(run_accelcal({"db", "import", csv, "--db", db, "--again"}).status, 0);
  const auto again =
      nlohmann::json::parse(run_accelcal({"history", "SN1042", "--db", db, "--json"}).out);
  EXPECT_EQ(again["calibrations"].size(), 3u);
  ASSERT_EQ(again["notes"].size(), 1u);
  EXPECT_THAT(again["notes"][0].get<std::string>(), HasSubstr("has no plan"));
  // A plan that does not read is refused before anything is stored.
  const auto bad = run_accelcal({"db", "import", csv, "--db", db, "--plan", csv, "--again"});
  EXPECT_EQ(bad.status, 2);
}

}  // namespace
}  // namespace accelcal::testing
