// Results out to the tools labs use (issue 17): `budget --csv`, and `--xlsx` on every command
// with tables, read back (the workbook by openpyxl, which shares no code with the writer) and
// compared with the same command's JSON.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "csv_rows.hpp"
#include "run_command.hpp"

namespace accelcal::testing {
namespace {

using Json = nlohmann::json;
using ::testing::HasSubstr;

const std::string kTable1 = source_path("examples/yu-xiong-2018/table1.csv");
const std::string kPlan = source_path("examples/yu-xiong-2018/plan.toml");

std::vector<std::string> with(std::vector<std::string> args, std::vector<std::string> more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

Json json_of(const std::vector<std::string>& args) {
  const auto r = run_accelcal(with(args, {"--json"}));
  EXPECT_EQ(r.status, 0) << r.err;
  return Json::parse(r.out);
}

// A workbook the program wrote, as tests/cli/excel/read_xlsx.py reads it (Debian's python3,
// whose python3-openpyxl scripts/install-deps installs).
Json read_workbook(const std::vector<std::string>& args, const std::string& name) {
  const std::string file = temp_path(name);
  std::filesystem::remove(file);
  const auto r = run_accelcal(with(args, {"--xlsx", file}));
  EXPECT_EQ(r.status, 0) << r.err;
  const auto read =
      run_program("/usr/bin/python3", {source_path("tests/cli/excel/read_xlsx.py"), file});
  EXPECT_EQ(read.status, 0) << read.err;
  return read.status == 0 ? Json::parse(read.out) : Json::array();
}

// A worksheet's rows as header -> cell maps.
std::vector<std::map<std::string, Json>> sheet_rows(const Json& sheet) {
  std::vector<std::map<std::string, Json>> rows;
  for (const auto& r : sheet["rows"]) {
    std::map<std::string, Json> m;
    for (std::size_t i = 0; i < r.size(); ++i) m[sheet["header"][i].get<std::string>()] = r[i];
    rows.push_back(m);
  }
  return rows;
}

// libxlsxwriter stores a number with 16 significant digits (its "%.16G"): at most half a unit
// of the 16th digit from the double, 5e-16 relative, and the reading back rounds once more.
void expect_number(const Json& cell, double expected, const std::string& what) {
  ASSERT_TRUE(cell.is_number()) << what << ": " << cell.dump();
  EXPECT_NEAR(cell.get<double>(), expected, 1e-15 * std::abs(expected)) << what;
}

TEST(CliBudget, CsvRowsEqualTheJson) {
  const std::vector<std::string> args{"budget", kPlan, "--data", kTable1};
  const Json json = json_of(args);
  const auto r = run_accelcal(with(args, {"--csv"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(r.out);
  // Four coefficients at nominal readings, then four for each of Table 1's runs.
  ASSERT_EQ(rows.size(), 4 * (1 + json["runs"].size()));
  std::size_t i = 0;
  auto expect_outputs = [&](const Json& outputs, const std::string& unit, const std::string& run) {
    for (const auto& o : outputs) {
      const auto& row = rows.at(i++);
      EXPECT_EQ(row.at("unit"), unit);
      EXPECT_EQ(row.at("run"), run);
      EXPECT_EQ(row.at("coefficient"), o["name"].get<std::string>());
      EXPECT_EQ(row.at("value_unit"), o["unit"].get<std::string>());
      for (const char* key :
           {"value", "std_uncertainty", "coverage_factor", "expanded_uncertainty"})
        EXPECT_EQ(std::stod(row.at(key)), o[key].get<double>()) << key;
      EXPECT_EQ(std::stod(row.at("interval_low")), o["interval"][0].get<double>());
      EXPECT_EQ(std::stod(row.at("interval_high")), o["interval"][1].get<double>());
      if (o["dof_eff"].is_number()) {
        EXPECT_EQ(std::stod(row.at("dof_eff")), o["dof_eff"].get<double>());
      } else {
        EXPECT_EQ(row.at("dof_eff"), "");  // infinite: empty, as the JSON's null
      }
    }
  };
  expect_outputs(json["proper_budget"]["outputs"], "", "");
  for (const auto& run : json["runs"])
    expect_outputs(run["budget"]["outputs"], run["unit"].get<std::string>(),
                   std::to_string(run["run"].get<long>()));
  EXPECT_EQ(rows[0].at("coefficient"), "K1");
  EXPECT_EQ(rows[0].at("value_unit"), "mA/g");
}

TEST(CliTables, FitWorkbookEqualsTheJson) {
  const std::vector<std::string> args{"fit", kTable1, "--plan", kPlan};
  const Json json = json_of(args);
  const Json book = read_workbook(args, "fit.xlsx");
  ASSERT_EQ(book.size(), 1u);
  EXPECT_EQ(book[0]["name"], "fit");
  EXPECT_TRUE(book[0]["header_bold"]);
  EXPECT_EQ(book[0]["frozen"], "A2");  // the header row stays in view
  const auto rows = sheet_rows(book[0]);
  ASSERT_EQ(rows.size(), 4 * json["fits"].size());
  std::size_t i = 0;
  for (const auto& f : json["fits"]) {
    for (const char* key : {"k1_mA_per_g", "k0_ug", "k2_ug_per_g2", "delta_o_urad"}) {
      const auto& r = rows[i++];
      EXPECT_EQ(r.at("unit"), f["unit"]);
      EXPECT_EQ(r.at("key"), key);
      expect_number(r.at("run"), f["run"].get<double>(), "run");
      expect_number(r.at("value"), f[key].get<double>(), key);
      expect_number(r.at("std_uncertainty"), f["std_uncertainty"][key].get<double>(), key);
      expect_number(r.at("expanded_uncertainty"), f["expanded_uncertainty"][key].get<double>(),
                    key);
    }
  }
  EXPECT_EQ(rows[0].at("value_unit"), "mA/g");
}

TEST(CliTables, BudgetWorkbookHasTheResultsTheComponentsAndTheRepeatability) {
  const std::vector<std::string> args{"budget", kPlan, "--data", kTable1};
  const Json json = json_of(args);
  const Json book = read_workbook(args, "budget.xlsx");
  ASSERT_EQ(book.size(), 3u);
  EXPECT_EQ(book[0]["name"], "budget");
  EXPECT_EQ(book[1]["name"], "components");
  EXPECT_EQ(book[2]["name"], "repeatability");
  EXPECT_THAT(book[0]["header"].dump(), HasSubstr("\"temperature (°C)\""));
  const auto results = sheet_rows(book[0]);
  const Json& nominal = json["proper_budget"]["outputs"];
  ASSERT_EQ(results.size(), 4 * (1 + json["runs"].size()));
  for (std::size_t k = 0; k < nominal.size(); ++k) {
    EXPECT_TRUE(results[k].at("unit").is_null());  // the nominal readings belong to no unit
    expect_number(results[k].at("value"), nominal[k]["value"].get<double>(), "value");
    expect_number(results[k].at("expanded_uncertainty"),
                  nominal[k]["expanded_uncertainty"].get<double>(), "U");
  }
  const Json& last = json["runs"].back()["budget"]["outputs"];
  const auto& last_row = results[results.size() - last.size()];
  expect_number(last_row.at("std_uncertainty"), last[0]["std_uncertainty"].get<double>(), "u");
  // The components: one row per budget row of the nominal budget, its share in percent.
  const auto components = sheet_rows(book[1]);
  const Json& budget = json["proper_budget"]["budget"];
  ASSERT_EQ(components.size(), budget.size());
  for (std::size_t k = 0; k < budget.size(); ++k) {
    EXPECT_EQ(components[k].at("coefficient"), budget[k]["output"]);
    EXPECT_EQ(components[k].at("input"), budget[k]["input"]);
    expect_number(components[k].at("contribution"), budget[k]["contribution"].get<double>(),
                  "contribution");
    expect_number(components[k].at("share (%)"), budget[k]["percent"].get<double>(), "percent");
  }
  const auto spread = sheet_rows(book[2]);
  ASSERT_EQ(spread.size(), json["repeatability"].size());
  expect_number(spread[0].at("p_value"), json["repeatability"][0]["p_value"].get<double>(), "p");
  EXPECT_EQ(spread[0].at("verdict"), json["repeatability"][0]["verdict_text"]);
}

TEST(CliTables, AllanCurvefitAndTempcoWorkbooksEqualTheJson) {
  const std::vector<std::string> allan{
      "allan", source_path("examples/allan/static-100hz.f64"), "--rate-hz", "100", "--unit", "V"};
  const Json aj = json_of(allan)["points"];
  const Json ab = read_workbook(allan, "allan.xlsx");
  ASSERT_EQ(ab.size(), 1u);
  EXPECT_EQ(ab[0]["header"][0], "tau (s)");
  EXPECT_EQ(ab[0]["header"][1], "deviation (V)");  // the record's unit, in the header row
  const auto ar = sheet_rows(ab[0]);
  ASSERT_EQ(ar.size(), aj.size());
  for (std::size_t k = 0; k < ar.size(); ++k) {
    expect_number(ar[k].at("tau (s)"), aj[k]["tau_s"].get<double>(), "tau");
    expect_number(ar[k].at("deviation (V)"), aj[k]["deviation"].get<double>(), "deviation");
    expect_number(ar[k].at("edf"), aj[k]["edf"].get<double>(), "edf");
  }
  const std::vector<std::string> curvefit{
      "curvefit", source_path("tests/reference/data/nist-strd/wampler1.csv"),
      "--x",      "x",
      "--y",      "y",
      "--degree", "5"};
  const Json cj = json_of(curvefit)["coefficients"];
  const auto cr = sheet_rows(read_workbook(curvefit, "curvefit.xlsx")[0]);
  ASSERT_EQ(cr.size(), cj.size());
  for (std::size_t k = 0; k < cr.size(); ++k) {
    EXPECT_EQ(cr[k].at("coefficient"), cj[k]["name"]);
    expect_number(cr[k].at("value"), cj[k]["value"].get<double>(), "B");
  }
  const std::vector<std::string> tempco{
      "tempco",           source_path("examples/long-form/sn3003-temperature.csv"),
      "--resistance-ohm", "500",
      "--degree",         "2"};
  const Json tj = json_of(tempco)["units"][0];
  const auto tr = sheet_rows(read_workbook(tempco, "tempco.xlsx")[0]);
  ASSERT_EQ(tr.size(), 2u);
  expect_number(tr[0].at("value"), tj["k1_mA_per_g"]["value_at_reference"].get<double>(), "K1");
  expect_number(tr[1].at("slope_per_C"), tj["bias_tc_ug_per_C"].get<double>(), "bias TC");
  expect_number(tr[0].at("reference (°C)"), 25.0, "reference");
}

// A workbook is an output like any other: never over an input, an existing one only with
// --force, and nothing half-written left where it failed.
TEST(CliTables, WorkbookIsWrittenWholeOrRefused) {
  const std::string file = temp_path("exists.xlsx");
  std::filesystem::remove(file);
  const std::vector<std::string> fit{"fit", kTable1, "--resistance-ohm", "500"};
  ASSERT_EQ(run_accelcal(with(fit, {"--xlsx", file})).status, 0);
  const auto again = run_accelcal(with(fit, {"--xlsx", file}));
  EXPECT_EQ(again.status, 2);
  EXPECT_THAT(again.err, HasSubstr("exists already: give --force"));
  EXPECT_EQ(run_accelcal(with(fit, {"--xlsx", file, "--force"})).status, 0);
  const auto over_input = run_accelcal(with(fit, {"--xlsx", kTable1, "--force"}));
  EXPECT_EQ(over_input.status, 2);
  EXPECT_THAT(over_input.err, HasSubstr("table1.csv"));
  const auto no_dir = run_accelcal(with(fit, {"--xlsx", temp_path("no/such/dir/f.xlsx")}));
  EXPECT_EQ(no_dir.status, 2);
  EXPECT_THAT(no_dir.err, HasSubstr("f.xlsx"));
}

}  // namespace
}  // namespace accelcal::testing
