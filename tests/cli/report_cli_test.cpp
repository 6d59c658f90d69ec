// `accelcal report`: the report of a data file under a plan, of stored runs on both database
// back ends, with an Allan record; its numbers the JSON's; bad input refused. Each report is
// checked as a file by tests/report/check_report.py (well-formed, self-contained, charts with
// data, numbers equal to the embedded document's).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "accelcal/store/store.hpp"
#include "postgresql_db.hpp"
#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;
using Json = nlohmann::json;

const std::string kTable = "examples/yu-xiong-2018/table1.csv";
const std::string kPlan = "examples/yu-xiong-2018/plan.toml";

CommandResult check_report(const std::string& html, const std::string& charts) {
  return run_program(
      "python3", {source_path("tests/report/check_report.py"), html, "--expect-charts", charts});
}

Json parse(const CommandResult& r) {
  try {
    return Json::parse(r.out);
  } catch (const std::exception&) {
    ADD_FAILURE() << "not JSON: " << r.out.substr(0, 400) << "\nstderr: " << r.err;
    return {};
  }
}

// One source: the report's fit and budget are what `fit --plan` and `budget --data` print.
TEST(CliReport, NumbersAreTheFitAndBudgetCommands) {
  const std::string html = temp_path("seed-report.html");
  const auto r = run_accelcal({"report", "--data", source_path(kTable), "--plan",
                               source_path(kPlan), "--html", html, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Json doc = parse(r);
  const Json fit =
      parse(run_accelcal({"fit", source_path(kTable), "--plan", source_path(kPlan), "--json"}));
  const Json budget =
      parse(run_accelcal({"budget", source_path(kPlan), "--data", source_path(kTable), "--json"}));
  ASSERT_EQ(doc["fit"]["fits"].size(), fit["fits"].size());
  for (std::size_t i = 0; i < fit["fits"].size(); ++i) {
    for (const char* key : {"k1_mA_per_g", "k0_ug", "k2_ug_per_g2", "delta_o_urad"}) {
      EXPECT_EQ(doc["fit"]["fits"][i][key], fit["fits"][i][key]) << key << " run " << i;
      EXPECT_EQ(doc["fit"]["fits"][i]["std_uncertainty"][key],
                fit["fits"][i]["std_uncertainty"][key]);
    }
  }
  EXPECT_EQ(doc["budget"]["runs"], budget["runs"]);
  EXPECT_EQ(doc["budget"]["repeatability"], budget["repeatability"]);
  EXPECT_EQ(doc["budget"]["monte_carlo"]["trials"], 200000);
  const auto checked =
      check_report(html, "chart-pareto,chart-residuals,chart-run-001,chart-run-002,chart-mc");
  EXPECT_EQ(checked.status, 0) << checked.out << checked.err;
  std::cout << checked.out;
}

// A unit far from the plan's nominal output (SN1042: 1.2 mA/g, the plan's nominal unit 0.2 mA/g):
// the unit's U is its runs' own, about 2.0e-4 mA/g at k = 1.96 (worked by hand in
// tests/unit/analysis_test.cpp), not the 3.3e-5 mA/g of the plan's nominal readings, and the
// mean of its runs has a U of its own; the report shows both and its Monte Carlo is of this unit.
TEST(CliReport, UnitFarFromTheNominalHasItsOwnU) {
  const std::string html = temp_path("sn1042-report.html");
  const auto r =
      run_accelcal({"report", "--data", source_path("examples/long-form/sn1042.csv"), "--plan",
                    source_path(kPlan), "--html", html, "--json", "--mc", "20000"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Json doc = parse(r);
  const Json* k1 = nullptr;
  for (const auto& s : doc["fit"]["summaries"])
    if (s["quantity"] == "k1_mA_per_g") k1 = &s;
  ASSERT_NE(k1, nullptr);
  // 2.0e-4 to the two digits the hand figures give (1.96 x 1.019e-4 = 1.997e-4).
  EXPECT_NEAR((*k1)["one_run"]["expanded_uncertainty"].get<double>(), 2.0e-4, 0.05e-4);
  EXPECT_NEAR((*k1)["one_run"]["coverage_factor"].get<double>(), 1.96, 0.005);
  const auto& mean = (*k1)["mean_uncertainty"];
  ASSERT_TRUE(mean.is_object());
  // The mean keeps the systematic part, 1.96 x 1.2 x 1.26e-4 / sqrt(3) = 1.71e-4 mA/g by hand
  // (R's calibration and the DMM's gain), so it lies between that and one run's U.
  EXPECT_GT(mean["expanded_uncertainty"].get<double>(), 1.70e-4);
  EXPECT_LT(mean["expanded_uncertainty"].get<double>(),
            (*k1)["one_run"]["expanded_uncertainty"].get<double>());
  EXPECT_FALSE(doc["fit"]["warnings"].empty());
  // The histogram is of this unit: centred on 1.2 mA/g, not on the plan's 0.2 mA/g.
  const auto& mc = doc["budget"]["unit_monte_carlo"];
  EXPECT_EQ(mc["unit"], "SN1042");
  // Within 1e-4 mA/g: the trials' mean scatters by u / sqrt(20000) = 7e-7 mA/g about K1.
  EXPECT_NEAR(mc["monte_carlo"]["outputs"][0]["mean"].get<double>(), 1.2, 1e-4);
  // The document's station budget and its Monte Carlo are of this unit too: before, both were at
  // the plan's nominal 0.2 mA/g unit (U 3.3e-5 mA/g), beside this unit's own U.
  const auto& proper = doc["budget"]["proper_budget"];
  EXPECT_EQ(proper["evaluated_at"], "the mean readings of unit SN1042 (3 runs, 23.2 °C)");
  EXPECT_NEAR(proper["outputs"][0]["value"].get<double>(), 1.2, 1e-5);
  EXPECT_NEAR(proper["outputs"][0]["expanded_uncertainty"].get<double>(), 2.0e-4, 0.05e-4);
  EXPECT_NEAR(doc["budget"]["monte_carlo"]["outputs"][0]["mean"].get<double>(), 1.2, 1e-4);
  // The HTML shows these numbers (the checker compares every shown one with the document).
  std::ifstream in(html);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("data-key=\"U_run_k1_mA_per_g\">0.00020</span>"));
  EXPECT_THAT(text, ::testing::Not(HasSubstr("0.000033 mA/g")));
  const auto checked = check_report(html, "chart-pareto,chart-mc,chart-run-SN1042");
  EXPECT_EQ(checked.status, 0) << checked.out << checked.err;
}

// A temperature campaign (examples/long-form/sn3003-temperature.csv: 3, 3 and 2 runs at 20, 40
// and 60 degC) is reported per set point: a results row and a run chart each, never one mean.
TEST(CliReport, TemperatureCampaignPerSetPoint) {
  const std::string html = temp_path("sn3003-report.html");
  const auto r =
      run_accelcal({"report", "--data", source_path("examples/long-form/sn3003-temperature.csv"),
                    "--plan", source_path(kPlan), "--html", html, "--json", "--mc", "10000"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Json doc = parse(r);
  std::map<long, std::size_t> runs_at;
  for (const auto& s : doc["fit"]["summaries"]) {
    if (s["quantity"] == "k1_mA_per_g")
      runs_at[std::lround(s["temperature_C"].get<double>())] = s["runs"].size();
  }
  EXPECT_EQ(runs_at, (std::map<long, std::size_t>{{20, 3}, {40, 3}, {60, 2}}));
  const auto checked =
      check_report(html, "chart-run-SN3003-20-0C,chart-run-SN3003-40-0C,chart-run-SN3003-60-0C");
  EXPECT_EQ(checked.status, 0) << checked.out << checked.err;
}

// The checker itself: a report with an external image or a broken tag fails it.
TEST(CliReport, TheCheckerRefusesWhatIsNotSelfContained) {
  const std::string html = temp_path("seed-report-for-tampering.html");
  ASSERT_EQ(run_accelcal({"report", "--data", source_path(kTable), "--plan", source_path(kPlan),
                          "--html", html})
                .status,
            0);
  std::ifstream in(html);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("</header>");
  ASSERT_NE(at, std::string::npos);
  for (const std::string& injected :
       {std::string("<img src=\"http://example.com/logo.png\"/>"),
        std::string("<style>body { background: url(https://example.com/a.png); }</style>"),
        std::string("<p>unclosed")}) {
    const std::string bad = temp_path("tampered.html");
    std::ofstream(bad) << text.substr(0, at) << injected << text.substr(at);
    const auto r = check_report(bad, "chart-mc");
    EXPECT_EQ(r.status, 1) << injected << "\n" << r.out;
  }
}

// A stored run's report, from SQLite and from PostgreSQL: the same document either way.
void stored_run_report(const std::string& db, const std::string& tag) {
  const auto imported =
      run_accelcal({"db", "import", source_path("examples/long-form/sn1042.csv"), "--db", db});
  ASSERT_EQ(imported.status, 0) << imported.err;
  // An imported run has no plan of its own: the report asks for one.
  const auto no_plan = run_accelcal({"report", "1", "--db", db, "--html", temp_path("np.html")});
  EXPECT_EQ(no_plan.status, 2);
  EXPECT_THAT(no_plan.err, HasSubstr("has no plan stored with it"));
  const std::string html = temp_path(tag + "-run-report.html");
  const auto r = run_accelcal(
      {"report", "1", "--db", db, "--plan", source_path(kPlan), "--html", html, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Json doc = parse(r);
  EXPECT_EQ(doc["identification"]["run_id"], 1);
  EXPECT_THAT(doc["report"]["source"].get<std::string>(), HasSubstr("run 1 in"));
  EXPECT_EQ(doc["fit"]["fits"].size(), 3u);
  const auto checked = check_report(html, "chart-pareto,chart-residuals,chart-run-SN1042,chart-mc");
  EXPECT_EQ(checked.status, 0) << checked.out << checked.err;
}

TEST(CliReport, StoredRunOnSqlite) {
  stored_run_report(temp_path("report.db"), "sqlite");
}

TEST(CliReport, StoredRunOnPostgresql) {
  ACCELCAL_NEED_POSTGRESQL();
  stored_run_report(fresh_postgresql_database("cli_report"), "postgresql");
}

// A static record adds the Allan chart with its noise-term lines.
TEST(CliReport, WithAnAllanRecord) {
  const std::string record = temp_path("static.csv");
  {
    std::ofstream out(record);
    out << "output_V\n";
    std::mt19937_64 rng(7);
    std::normal_distribution<double> white(0.0, 1e-6);
    double walk = 0.0;
    for (int i = 0; i < 40000; ++i) {
      walk += 2e-9 * white(rng) / 1e-6;
      out << 0.1 + white(rng) + walk << '\n';
    }
  }
  const std::string html = temp_path("allan-report.html");
  const auto r =
      run_accelcal({"report", "--data", source_path(kTable), "--plan", source_path(kPlan),
                    "--allan", record, "--allan-rate-hz", "10", "--html", html, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Json doc = parse(r);
  EXPECT_FALSE(doc["allan"]["points"].empty());
  EXPECT_FALSE(doc["allan"]["noise_terms"].empty());
  const auto checked = check_report(html, "chart-allan,chart-mc");
  EXPECT_EQ(checked.status, 0) << checked.out << checked.err;
}

TEST(CliReport, BadInputExitsTwoAndSaysWhatIsMissing) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  // A database with one run (run 9 is not in it).
  const std::string db = temp_path("one-run-report.db");
  ASSERT_EQ(run_accelcal({"db", "import", source_path("examples/long-form/sn1042.csv"), "--db", db})
                .status,
            0);
  const std::vector<Case> cases{
      {{"report", "--data", source_path(kTable), "--plan", source_path(kPlan)}, "--html OUT.html"},
      {{"report"}, "give --run N --db DB, or --data FILE --plan PLAN"},
      {{"report", "--data", source_path(kTable)}, "--plan"},
      {{"report", "9", "--db", db, "--html", temp_path("x.html")}, "no run 9 in the database"},
      {{"report", "--data", source_path(kTable), "--plan", source_path(kPlan), "--allan",
        source_path(kTable), "--html", temp_path("y.html")},
       "--allan-rate-hz"},
      {{"report", "--data", source_path(kTable), "--plan", source_path(kPlan), "--html",
        temp_path("no/such/dir/r.html")},
       "r.html: cannot write the file: No such file or directory"},
  };
  for (const auto& c : cases) {
    const auto r = run_accelcal(c.args);
    EXPECT_EQ(r.status, 2) << c.args.back() << "\n" << r.err;
    EXPECT_THAT(r.err + r.out, HasSubstr(c.message)) << c.args.back();
  }
}

// Issue 39: the report of a run that did not complete read like a calibration; it says so in
// its title, at its top and, printed, at the top of every page.
TEST(CliReport, ARunNotCompleteSaysSoOnEveryPage) {
  const std::string db = campaign_database("report-interrupted.db");
  store::Store(db).set_status(1, store::RunStatus::interrupted, "the head stopped answering");
  const std::string html = temp_path("report-interrupted.html");
  const auto r = run_accelcal({"report", "--run", "1", "--db", db, "--html", html, "--json"});
  ASSERT_NE(r.status, 2) << r.err;
  const auto doc = json_of(r);
  EXPECT_THAT(doc["report"]["title"].get<std::string>(),
              HasSubstr("PRELIMINARY, run interrupted: Calibration of accelerometer 001"));
  EXPECT_EQ(doc["report"]["run_status"], "interrupted");
  const std::string page = read_file(html);
  EXPECT_THAT(page, HasSubstr("@top-center { content: \"PRELIMINARY: run interrupted"));
  EXPECT_THAT(page, HasSubstr("this run is interrupted, not complete"));
  // A complete run's report has none of it.
  store::Store(db).set_status(1, store::RunStatus::complete, "");
  const auto c = run_accelcal({"report", "--run", "1", "--db", db, "--json"});
  EXPECT_FALSE(json_of(c)["report"].contains("run_status"));
}

}  // namespace
}  // namespace accelcal::testing
