// The accelcal program as a user meets it: exit status, messages, JSON.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "csv_rows.hpp"
#include "run_command.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kTable1 = source_path("examples/yu-xiong-2018/table1.csv");

std::string bad(const std::string& name) {
  return source_path("tests/cli/bad/" + name);
}

// The wide-form rows of Table 1, read here independently of the program's own reader.
struct Row {
  std::string unit;
  int run;
  double e0, e90, e180, e270;
};

std::vector<Row> read_table1_by_hand() {
  std::ifstream in(kTable1);
  std::string line;
  std::getline(in, line);  // header
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> c;
    while (std::getline(ss, cell, ',')) c.push_back(cell);
    rows.push_back({c[0], std::stoi(c[1]), std::stod(c[2]), std::stod(c[3]), std::stod(c[4]),
                    std::stod(c[5])});
  }
  return rows;
}

TEST(CliFit, JsonK1IsDifferenceOverTwoR) {
  const auto r = run_accelcal({"fit", kTable1, "--resistance-ohm", "500", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto rows = read_table1_by_hand();
  ASSERT_EQ(j["fits"].size(), rows.size());
  std::map<std::string, std::vector<double>> k1_by_unit;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& f = j["fits"][i];
    EXPECT_EQ(f["unit"], rows[i].unit);
    EXPECT_EQ(f["run"], rows[i].run);
    EXPECT_EQ(f["method"], "four_point");
    // Acceptance: K1 = (E90 - E270) / (2R) from the printed outputs, mV / ohm = mA.
    const double expected_mA_per_g = (rows[i].e90 - rows[i].e270) / (2.0 * 500.0);
    EXPECT_NEAR(f["k1_mA_per_g"].get<double>() / expected_mA_per_g, 1.0, 1e-9);
    for (const char* key : {"k0_ug", "k2_ug_per_g2", "delta_o_urad"}) {
      EXPECT_TRUE(f[key].is_number()) << key;
    }
    k1_by_unit[rows[i].unit].push_back(expected_mA_per_g);
  }
  // Per unit: the experimental s with divisor n - 1, computed here by hand.
  int checked = 0;
  for (const auto& s : j["summaries"]) {
    if (s["quantity"] != "k1_mA_per_g") continue;
    const auto& v = k1_by_unit[s["unit"].get<std::string>()];
    double mean = 0;
    for (double x : v) mean += x / v.size();
    double ss = 0;
    for (double x : v) ss += (x - mean) * (x - mean);
    EXPECT_EQ(s["n"], v.size());
    EXPECT_NEAR(s["s"].get<double>(), std::sqrt(ss / (v.size() - 1)), 1e-6 * s["s"].get<double>());
    EXPECT_NEAR(s["s_mean"].get<double>(), s["s"].get<double>() / std::sqrt(v.size()), 1e-18);
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

// A value typed with its unit (issue 17: `--resistance-ohm 500Ω` was "Could not convert"): the
// unit is read by UDUNITS-2 and the value converted to the option's; another quantity's unit or
// an unknown one is refused naming the option's unit.
TEST(CliFit, OptionValuesWithTheirUnits) {
  const std::string table = source_path("examples/yu-xiong-2018/table1.csv");
  for (const char* r : {"500", "500Ω", "500 ohm", "0.5 kOhm", "500000 mohm"}) {
    SCOPED_TRACE(r);
    const auto res = run_accelcal({"fit", table, "--resistance-ohm", r, "--json"});
    ASSERT_EQ(res.status, 0) << res.err;
    EXPECT_DOUBLE_EQ(nlohmann::json::parse(res.out)["input"]["resistance_ohm"].get<double>(),
                     500.0);
  }
  const auto angle = run_accelcal(
      {"fit", table, "--resistance-ohm", "500", "--level-angle-rad", "20 urad", "--json"});
  ASSERT_EQ(angle.status, 0) << angle.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(angle.out)["input"]["level_angle_rad"].get<double>(),
                   2e-5);
  const auto mv = run_accelcal({"fit", table, "--resistance-ohm", "500 mV"});
  EXPECT_EQ(mv.status, 2);
  EXPECT_THAT(mv.err, HasSubstr("'500 mV' is in mV, which does not measure what ohm does"));
  const auto typo = run_accelcal({"fit", table, "--resistance-ohm", "500 Ohmz"});
  EXPECT_EQ(typo.status, 2);
  EXPECT_THAT(typo.err, HasSubstr("'Ohmz' in '500 Ohmz' is not a unit: give the number in ohm"));
}

// A mistyped command names the nearest one (issue 17: `accelcal fitt` said "A subcommand is
// required"), and every command.
TEST(Cli, MistypedCommandSuggestsTheNearest) {
  const auto r = run_accelcal({"fitt", "x.csv"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("accelcal: error: 'fitt' is not a command: did you mean 'fit'?"));
  EXPECT_THAT(r.err, HasSubstr("commands: fit, uncertainty, budget"));
  const auto far = run_accelcal({"calibrate"});
  EXPECT_EQ(far.status, 2);
  EXPECT_THAT(far.err, HasSubstr("'calibrate' is not a command\n"));
}

// Only the command named is built (issue 22: building every command's options was 1 ms of each
// run's start-up): each one named is found with its options, the program's help lists all of
// them, and --version builds none.
TEST(Cli, EachCommandIsBuiltWhenNamed) {
  const auto help = run_accelcal({"--help"});
  EXPECT_EQ(help.status, 0) << help.err;
  for (const char* name :
       {"fit", "uncertainty", "budget", "curvefit", "tempco", "allan", "demo", "run", "sim-server",
        "db", "report", "certificate", "history", "serve", "design", "dcc"}) {
    const auto r = run_accelcal({name, "--help"});
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_THAT(r.out, HasSubstr(std::string(" ") + name + " [OPTIONS]")) << name;
    EXPECT_THAT(help.out, HasSubstr(std::string("  ") + name + " ")) << name;
  }
  const auto version = run_accelcal({"--version"});
  EXPECT_EQ(version.status, 0) << version.err;
  EXPECT_THAT(version.out, HasSubstr("accelcal 0."));
}

// The reference column's difference is headed by its quantity and label, in the quantity's
// unit: "K1 − paper (mA/g)", not "− K1_paper_mA_per_g".
TEST(CliFit, ReferenceDifferenceHeading) {
  const auto r = run_accelcal(
      {"fit", source_path("examples/yu-xiong-2018/table1.csv"), "--resistance-ohm", "500"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("δo (µrad)  K1 − paper (mA/g)"));
}

// --csv (issue 17, for spreadsheets and LIMS): one row per run and coefficient with value, u, U,
// k and unit, read back equal to the JSON's numbers, every digit.
TEST(CliFit, CsvRowsEqualTheJson) {
  const std::vector<std::string> base{"fit", source_path("examples/yu-xiong-2018/table1.csv"),
                                      "--plan", source_path("examples/yu-xiong-2018/plan.toml")};
  auto with = [&](const char* flag) {
    std::vector<std::string> args = base;
    args.push_back(flag);
    const auto r = run_accelcal(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return r.out;
  };
  const auto json = nlohmann::json::parse(with("--json"));
  const auto rows = csv_rows(with("--csv"));
  ASSERT_EQ(rows.size(), 4 * json["fits"].size());
  std::size_t i = 0;
  for (const auto& f : json["fits"]) {
    for (const char* key : {"k1_mA_per_g", "k0_ug", "k2_ug_per_g2", "delta_o_urad"}) {
      const auto& r = rows[i++];
      EXPECT_EQ(r.at("unit"), f["unit"].get<std::string>());
      EXPECT_EQ(r.at("key"), key);
      EXPECT_EQ(std::stod(r.at("value")), f[key].get<double>()) << key;
      EXPECT_EQ(std::stod(r.at("std_uncertainty")), f["std_uncertainty"][key].get<double>()) << key;
      EXPECT_EQ(std::stod(r.at("expanded_uncertainty")),
                f["expanded_uncertainty"][key].get<double>())
          << key;
      EXPECT_EQ(std::stod(r.at("coverage_factor")), f["coverage_factor"][key].get<double>());
    }
  }
  EXPECT_EQ(rows[0].at("value_unit"), "mA/g");
  EXPECT_EQ(rows[0].at("coefficient"), "K1");
  EXPECT_EQ(run_accelcal({"fit", base[1], "--resistance-ohm", "500", "--csv", "--json"}).status, 2);
  // curvefit --csv: one row per coefficient, equal to the JSON's (NIST StRD Wampler1, degree 5).
  const std::string w1 = source_path("tests/reference/data/nist-strd/wampler1.csv");
  const std::vector<std::string> cf{"curvefit", w1, "--x", "x", "--y", "y", "--degree", "5"};
  auto cf_with = [&](const char* flag) {
    std::vector<std::string> args = cf;
    args.push_back(flag);
    return run_accelcal(args).out;
  };
  const auto cj = nlohmann::json::parse(cf_with("--json"))["coefficients"];
  const auto cc = csv_rows(cf_with("--csv"));
  ASSERT_EQ(cc.size(), cj.size());
  for (std::size_t k = 0; k < cc.size(); ++k) {
    EXPECT_EQ(cc[k].at("coefficient"), cj[k]["name"].get<std::string>());
    EXPECT_EQ(std::stod(cc[k].at("value")), cj[k]["value"].get<double>());
    EXPECT_EQ(std::stod(cc[k].at("std_uncertainty")), cj[k]["std_uncertainty"].get<double>());
  }
  // tempco --csv: one row per unit and coefficient, equal to the JSON's (SN3003, degree 2).
  const std::vector<std::string> tc{
      "tempco",           source_path("examples/long-form/sn3003-temperature.csv"),
      "--resistance-ohm", "500",
      "--degree",         "2"};
  auto tc_with = [&](const char* flag) {
    std::vector<std::string> args = tc;
    args.push_back(flag);
    return run_accelcal(args).out;
  };
  const auto tj = nlohmann::json::parse(tc_with("--json"))["units"][0];
  const auto tr = csv_rows(tc_with("--csv"));
  ASSERT_EQ(tr.size(), 2u);
  EXPECT_EQ(std::stod(tr[0].at("value")), tj["k1_mA_per_g"]["value_at_reference"].get<double>());
  EXPECT_EQ(std::stod(tr[0].at("slope_per_C")), tj["scale_factor_tc_ppm_per_C"].get<double>());
  EXPECT_EQ(std::stod(tr[1].at("slope_per_C")), tj["bias_tc_ug_per_C"].get<double>());
  EXPECT_EQ(std::stod(tr[1].at("slope_std_uncertainty")),
            tj["bias_tc_std_uncertainty"].get<double>());
  EXPECT_EQ(tr[0].at("slope_unit"), "ppm/degC");
  // allan --csv: one row per tau, equal to the JSON's points.
  const std::string f64 = source_path("examples/allan/static-100hz.f64");
  const auto aj = nlohmann::json::parse(
      run_accelcal({"allan", f64, "--rate-hz", "100", "--json"}).out)["points"];
  const auto ac = csv_rows(run_accelcal({"allan", f64, "--rate-hz", "100", "--csv"}).out);
  ASSERT_EQ(ac.size(), aj.size());
  for (std::size_t k = 0; k < ac.size(); ++k) {
    EXPECT_EQ(std::stod(ac[k].at("deviation")), aj[k]["deviation"].get<double>());
    EXPECT_EQ(std::stod(ac[k].at("ci_high")), aj[k]["ci_high"].get<double>());
  }
}

// Files whose labels lie (issue 17) no longer pass without a word: Table 1 with its E0 column
// labelled in V among mV gives K0 of 0.28 g, and all outputs labelled uV (they are mV) give a
// K1 1000 times below the plan's nominal. Both warn, naming what to check.
TEST(CliFit, LabelsThatLieAreWarned) {
  std::ifstream in(source_path("examples/yu-xiong-2018/table1.csv"));
  const std::string table((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string one_in_v = temp_path("one-column-in-V.csv");
  std::ofstream(one_in_v) << std::regex_replace(table, std::regex("unit,run,E0_mV"),
                                                "unit,run,E0_V");
  const auto r = run_accelcal({"fit", one_in_v, "--resistance-ohm", "500"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("column 'E0_V' is in V where the other outputs are in mV"));
  EXPECT_THAT(r.out, HasSubstr("warning: unit 001: |K0| = 2.842e+05 µg is above 0.1 g"));
  const std::string all_uv = temp_path("all-in-uV.csv");
  std::ofstream(all_uv) << std::regex_replace(table, std::regex("_mV"), "_uV");
  const auto u =
      run_accelcal({"fit", all_uv, "--plan", source_path("examples/yu-xiong-2018/plan.toml")});
  EXPECT_EQ(u.status, 0) << u.err;
  EXPECT_THAT(u.out, HasSubstr("K1 is 0.000999 times the plan's nominal: unless the unit is of "
                               "another model than the plan's, check the output columns' unit"));
}

TEST(CliFit, JsonShowsReferenceDifference) {
  const auto r = run_accelcal({"fit", kTable1, "--resistance-ohm", "500", "--json"});
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& ref = j["fits"][0]["references"][0];
  EXPECT_EQ(ref["column"], "K1_paper_mA_per_g");
  EXPECT_EQ(ref["quantity"], "k1_mA_per_g");
  EXPECT_DOUBLE_EQ(ref["value"].get<double>(), 0.199843);
  // Row 1: (99.9047 + 99.9304) / 1000 - 0.199843 = -7.9e-6 mA/g.
  EXPECT_NEAR(ref["difference"].get<double>(), -7.9e-6, 1e-12);
  EXPECT_EQ(j["input"]["resistance_ohm"], 500.0);
}

TEST(CliFit, TablesForPeople) {
  const auto r = run_accelcal({"fit", kTable1, "--resistance-ohm", "500"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("K1 (mA/g)"));
  EXPECT_THAT(r.out, HasSubstr("0.199835100"));  // unit 001 run 1: 199.8351 mV / 1000 ohm
  EXPECT_THAT(r.out, HasSubstr("Repeatability per unit"));
  EXPECT_THAT(r.out, HasSubstr("s (n−1)"));
}

TEST(CliFit, LongFormAndCurrentOutputs) {
  const std::string file = temp_path("long_current.csv");
  {
    std::ofstream out(file);
    out << "unit,run,angle_deg,output_mA\n"
        << "X1,1,0,0.0001\nX1,1,90,0.2\nX1,1,90,0.2002\nX1,1,180,-0.0001\nX1,1,-90,-0.2\n";
  }
  const auto r = run_accelcal({"fit", file, "--json"});  // currents: no resistor needed
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["fits"][0]["k1_mA_per_g"].get<double>(), (0.2001 + 0.2) / 2, 1e-15);
  EXPECT_TRUE(j["input"]["resistance_ohm"].is_null());
}

// examples/long-form/sn1042.csv is synthetic: K1 = 1.2 mA/g, K0 = 50 ug, K2 = 10 ug/g^2,
// delta_o = 100 urad, theta0 = 2.1e-5 rad, 0.5 uV noise on three samples per position. The noise
// of a position mean (0.29 uV) is 2.4e-7 relative to E90 - E270 and 0.24 ug, 0.24 urad on K0
// and delta_o; K2 sees four means over 2 K1 R = 1.2 V, about 0.5 ug/g^2. Bounds are 4 sigma.
TEST(CliFit, LongFormExampleRecoversItsCoefficients) {
  const auto r = run_accelcal({"fit", source_path("examples/long-form/sn1042.csv"),
                               "--resistance-ohm", "500", "--level-angle-rad", "2.1e-5", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["fits"].size(), 3u);
  for (const auto& f : j["fits"]) {
    EXPECT_NEAR(f["k1_mA_per_g"].get<double>(), 1.2, 1.2 * 1e-6);
    EXPECT_NEAR(f["k0_ug"].get<double>(), 50.0, 1.0);
    EXPECT_NEAR(f["k2_ug_per_g2"].get<double>(), 10.0, 2.0);
    EXPECT_NEAR(f["delta_o_urad"].get<double>(), 100.0, 1.0);
  }
}

TEST(CliFit, PendulousMountingReportsDeltaP) {
  const auto r =
      run_accelcal({"fit", kTable1, "--resistance-ohm", "500", "--mounting", "pa", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["fits"][0].contains("delta_p_urad"));
  EXPECT_FALSE(j["fits"][0].contains("delta_o_urad"));
}

TEST(CliFit, LocalGravityFromLatitude) {
  const auto r = run_accelcal({"fit", kTable1, "--resistance-ohm", "500", "--latitude-deg", "39.9",
                               "--height-m", "50", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double g = j["input"]["gravity_g"].get<double>();
  // Beijing's measured gravity is about 9.8015 m/s^2; normal gravity differs from it by the
  // local anomaly, well under 1e-3 m/s^2.
  EXPECT_NEAR(g * 9.80665, 9.8015, 1e-3);
  EXPECT_NEAR(j["fits"][0]["k1_mA_per_g"].get<double>() * g, 0.1998351, 1e-12);
}

// Every bad-input class: exit status 2 and a message with file, line, column and field.
struct BadCase {
  const char* file;
  const char* where;  // file:line[:column] and field, as the message must give them
  const char* what;
};

void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.file;
}

class CliBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliBadInput, ExitsTwoAndSaysWhere) {
  const BadCase& c = GetParam();
  const auto r = run_accelcal({"fit", bad(c.file), "--resistance-ohm", "500"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("accelcal: error: "));
  EXPECT_THAT(r.err, HasSubstr(std::string("/") + c.where));
  EXPECT_THAT(r.err, HasSubstr(c.what));
  EXPECT_TRUE(r.out.empty()) << "no partial results on bad input: " << r.out;
}

std::string case_name(const ::testing::TestParamInfo<BadCase>& info) {
  std::string name = info.param.file;
  name = name.substr(0, name.find('.'));
  return name;
}

INSTANTIATE_TEST_SUITE_P(
    Classes, CliBadInput,
    ::testing::Values(
        BadCase{"missing_column.csv", "missing_column.csv:1:1 (field 'E270_<unit>')",
                "missing column 'E270_<unit>'"},
        BadCase{"non_numeric.csv", "non_numeric.csv:3:14 (field 'E90_mV')",
                "'abc' is not a number"},
        BadCase{"nan.csv", "nan.csv:2:22 (field 'E180_mV')", "'NaN' is not a finite number"},
        BadCase{"huge_number.csv", "huge_number.csv:2:12 (field 'E90_mV')", "out of the range"},
        BadCase{"duplicate_angle.csv", "duplicate_angle.csv:4:7 (field 'angle_deg')",
                "duplicate angle: 90.0005 deg and 90 deg (line 3)"},
        BadCase{"missing_angle.csv", "missing_angle.csv:2:7 (field 'angle_deg')",
                "missing angle: unit 001 run 1 has no reading at 180 deg"},
        BadCase{"off_grid_angle.csv", "off_grid_angle.csv:3:7 (field 'angle_deg')",
                "angle 45 deg of unit 001 run 1 is not a four-point position"},
        BadCase{"empty.csv", "empty.csv:1:1", "file is empty"},
        BadCase{"header_only.csv", "header_only.csv:2:1", "no data rows"},
        BadCase{"duplicate_column.csv", "duplicate_column.csv:1:23 (field 'E90_mV')",
                "appears twice"},
        BadCase{"duplicate_run.csv", "duplicate_run.csv:3:5 (field 'run')",
                "unit 001 run 1 appears twice (first on line 2)"},
        BadCase{"unknown_unit.csv", "unknown_unit.csv:1:10 (field 'E0_mv')", "unknown unit"},
        BadCase{"wrong_field_count.csv", "wrong_field_count.csv:3",
                "row has 7 fields, the header has 6"}),
    case_name);

TEST(CliFit, ResistanceMustBePositive) {
  for (const char* r_ohm : {"0", "-500", "nan"}) {
    const auto r = run_accelcal({"fit", kTable1, "--resistance-ohm", r_ohm});
    EXPECT_EQ(r.status, 2) << r_ohm;
    EXPECT_THAT(r.err, HasSubstr("--resistance-ohm must be a finite number > 0")) << r.err;
  }
}

TEST(CliFit, VoltagesNeedAResistor) {
  const auto r = run_accelcal({"fit", kTable1});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("are voltages: give the sampling resistor with --resistance-ohm"));
}

TEST(CliFit, MissingFile) {
  const auto r = run_accelcal({"fit", "no/such/file.csv", "--resistance-ohm", "500"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("no/such/file.csv: cannot open file for reading"));
}

TEST(CliFit, LevelAngleOutOfDomain) {
  const auto r =
      run_accelcal({"fit", kTable1, "--resistance-ohm", "500", "--level-angle-rad", "1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("level_angle_rad must satisfy |theta0| < pi/8"));
}

TEST(CliUsage, BadOptionsExitTwo) {
  EXPECT_EQ(run_accelcal({"fit"}).status, 2);
  EXPECT_EQ(run_accelcal({"fit", kTable1, "--no-such-option"}).status, 2);
  EXPECT_EQ(run_accelcal({"fit", kTable1, "--resistance-ohm", "abc"}).status, 2);
  EXPECT_EQ(run_accelcal({"fit", kTable1, "--mounting", "sideways"}).status, 2);
  EXPECT_EQ(run_accelcal({}).status, 2);
  EXPECT_EQ(run_accelcal({"no-such-command"}).status, 2);
}

TEST(CliUsage, HelpHasAnExampleForEachCommand) {
  for (const char* cmd : {"fit", "uncertainty", "budget", "curvefit", "tempco", "allan", "demo"}) {
    const auto r = run_accelcal({cmd, "--help"});
    EXPECT_EQ(r.status, 0) << cmd;
    EXPECT_THAT(r.out, HasSubstr("Example:\n  accelcal " + std::string(cmd))) << cmd;
  }
  EXPECT_EQ(run_accelcal({"--help"}).status, 0);
}

TEST(CliDemo, ReproducesTheSeedPaper) {
  const auto r = run_accelcal({"demo"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Table 1 recomputed"));
  EXPECT_THAT(r.out, HasSubstr("0.199835100"));
  EXPECT_THAT(r.out, HasSubstr("-7.90e-06"));  // difference to the paper's K1, unit 001 run 1
  EXPECT_THAT(r.out, HasSubstr("as published"));
  // K1 in mA/g throughout (issue 17: A/g and mA/g were mixed); the paper's A/g figure named once.
  EXPECT_THAT(r.out, HasSubstr("2.66e-05 mA/g from the paper's rounded u(x)"));
  EXPECT_THAT(r.out, HasSubstr("published: 2.6e-05 mA/g"));
  EXPECT_THAT(r.out, HasSubstr("The paper states u_c in A/g, 2.6e-08 A/g"));
  EXPECT_THAT(r.out, HasSubstr("5.2e-05 mA/g"));
  EXPECT_THAT(r.out, HasSubstr("3.0e-06"));  // the paper's s for unit 001, shown beside ours
  EXPECT_THAT(r.out, HasSubstr("each quantity entered once"));
  // u_c and U to two significant digits ([JCGM100] 7.2.6): 1.86e-05 and 3.65e-05 before.
  EXPECT_THAT(r.out, HasSubstr("u_c(K1) = 0.000019 mA/g, U = 0.000037 mA/g"));
  EXPECT_THAT(r.out, HasSubstr("c·u(x) (mA/g)"));
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("The paper states u_c in A/g") != std::string::npos) continue;
    EXPECT_EQ(std::regex_search(line, std::regex("[^m]A/g")), false) << line;
  }
  EXPECT_THAT(r.out, HasSubstr("They differ because"));
  EXPECT_THAT(r.out, HasSubstr("6. The station's own budget"));
  EXPECT_THAT(r.out, HasSubstr("u_c(K1) = 0.000017 mA/g, U = 0.000033 mA/g"));
  EXPECT_THAT(r.out, HasSubstr("7. Run-to-run spread against the random effects alone"));
  EXPECT_THAT(r.out, HasSubstr("K1 of unit 002: predicted σ = 8.7e-06 mA/g"));
}

TEST(CliDemo, JsonCarriesFitsAndPublishedBudget) {
  const auto r = run_accelcal({"demo", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["fits"].size(), 16u);
  EXPECT_NEAR(j["published_budget"]["u_c_A_per_g"].get<double>(), 2.66e-8, 0.005e-8);
  EXPECT_EQ(j["published_budget"]["coverage_factor"], 2.0);
  EXPECT_NEAR(j["proper_budget"]["outputs"][0]["std_uncertainty"].get<double>(), 1.8646e-8,
              0.00005e-8);
  EXPECT_EQ(j["station_budget"]["repeatability"].size(), 8u);
  EXPECT_EQ(j["station_budget"]["monte_carlo"]["trials"], 200000);
}

TEST(CliDemo, ReadsTheExampleFileToo) {
  const auto embedded = run_accelcal({"demo", "--json"});
  const auto from_file = run_accelcal({"demo", "--data", kTable1, "--json"});
  ASSERT_EQ(from_file.status, 0) << from_file.err;
  auto a = nlohmann::json::parse(embedded.out);
  auto b = nlohmann::json::parse(from_file.out);
  EXPECT_EQ(a["fits"], b["fits"]);
}

}  // namespace
}  // namespace accelcal::testing
