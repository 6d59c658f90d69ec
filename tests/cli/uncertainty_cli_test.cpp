// `accelcal uncertainty` as a user meets it: every example, the options, and bad model files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

nlohmann::json run_json(const std::vector<std::string>& args) {
  const auto r = run_accelcal(args);
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

std::string example(const std::string& name) {
  return source_path("examples/" + name);
}

// Each example file through the program, its headline result checked against its source
// (values and tolerances as in tests/reference/gum_examples_test.cpp).
TEST(CliUncertainty, GumH1Example) {
  const auto j = run_json({"uncertainty", example("uncertainty/gum-h1-end-gauge.toml"), "--json"});
  const auto& o = j["outputs"][0];
  EXPECT_EQ(o["name"], "l");
  EXPECT_EQ(o["unit"], "mm");
  EXPECT_NEAR(o["value"].get<double>(), 50.000838, 5e-7);
  EXPECT_NEAR(o["std_uncertainty"].get<double>(), 32e-6, 0.5e-6);
  EXPECT_NEAR(o["coverage_factor"].get<double>(), 2.92, 0.005);
  EXPECT_EQ(o["coverage_probability"], 0.99);
  EXPECT_EQ(o["interval"].size(), 2u);
  EXPECT_NEAR(o["expanded_uncertainty"].get<double>(), 93e-6, 1.46e-6);
  // Budget: one row per component; d has three.
  int d_rows = 0;
  for (const auto& row : j["budget"]) d_rows += row["input"] == "d" ? 1 : 0;
  EXPECT_EQ(d_rows, 3);
  const auto& first = j["budget"][0];
  for (const char* key : {"output", "input", "component", "value", "std_uncertainty", "dof",
                          "sensitivity", "contribution", "percent"}) {
    EXPECT_TRUE(first.contains(key)) << key;
  }
}

TEST(CliUncertainty, GumH1SecondOrderFromTheCommandLine) {
  const auto j = run_json(
      {"uncertainty", example("uncertainty/gum-h1-end-gauge.toml"), "--order", "2", "--json"});
  EXPECT_NEAR(j["outputs"][0]["std_uncertainty"].get<double>(), 34e-6, 0.5e-6);
  EXPECT_EQ(j["method"]["order"], 2);
}

TEST(CliUncertainty, MassExampleWarnsAboutSecondOrderTerms) {
  const auto r = run_accelcal({"uncertainty", example("uncertainty/jcgm101-9.3-mass.toml")});
  ASSERT_EQ(r.status, 0) << r.err;
  // [JCGM101] 9.3 states u = 0.0539 mg and [1.1285, 1.3395] mg; stated per [JCGM100] 7.2.6,
  // U = 1.96 x 0.0539 = 0.106 is 0.11 mg and the result 1.23 mg, [1.12, 1.34] mg (the JSON keeps
  // every digit: GumExamples checks the published figures there).
  EXPECT_THAT(r.out, HasSubstr("1.23  0.054      ∞  1.96  0.11  [1.12, 1.34]  mg"));
  EXPECT_THAT(r.out, HasSubstr("second-order terms change u_c of delta_m by 39.2 %"));
  const auto j = run_json(
      {"uncertainty", example("uncertainty/jcgm101-9.3-mass.toml"), "--order", "2", "--json"});
  EXPECT_NEAR(j["outputs"][0]["std_uncertainty"].get<double>(), 0.0750, 0.00005);
}

TEST(CliUncertainty, AdditiveExamples) {
  for (const char* f : {"uncertainty/jcgm101-9.2-additive-normal.toml",
                        "uncertainty/jcgm101-9.2-additive-rectangular.toml"}) {
    const auto j = run_json({"uncertainty", example(f), "--json"});
    EXPECT_NEAR(j["outputs"][0]["std_uncertainty"].get<double>(), 2.0, 0.005) << f;
    EXPECT_NEAR(j["outputs"][0]["interval"][1].get<double>(), 3.92, 0.005) << f;
    EXPECT_TRUE(j["outputs"][0]["dof_eff"].is_null());  // infinite
  }
}

TEST(CliUncertainty, SeedExamples) {
  auto j = run_json({"uncertainty", example("yu-xiong-2018/k1-published.toml"), "--json"});
  EXPECT_NEAR(j["outputs"][0]["std_uncertainty"].get<double>(), 2.66e-8, 0.005e-8);
  EXPECT_EQ(j["outputs"][0]["coverage_factor"], 2.0);
  j = run_json({"uncertainty", example("yu-xiong-2018/k1-proper.toml"), "--json"});
  EXPECT_NEAR(j["outputs"][0]["std_uncertainty"].get<double>(), 1.8646e-8, 0.00005e-8);
}

TEST(CliUncertainty, CoverageOptions) {
  const std::string f = example("uncertainty/gum-h1-end-gauge.toml");
  auto j = run_json({"uncertainty", f, "--k", "2", "--json"});
  EXPECT_EQ(j["outputs"][0]["coverage_factor"], 2.0);
  EXPECT_TRUE(j["outputs"][0]["coverage_probability"].is_null());
  j = run_json({"uncertainty", f, "--coverage", "0.95", "--json"});
  EXPECT_NEAR(j["outputs"][0]["coverage_factor"].get<double>(), 2.12, 0.005);  // t_0.975(16)
  j = run_json({"uncertainty", f, "--coverage", "0.99", "--fractional-dof", "--json"});
  EXPECT_LT(j["outputs"][0]["coverage_factor"].get<double>(), 2.92);
  EXPECT_EQ(j["method"]["truncate_dof"], false);
  j = run_json({"uncertainty", f, "--sort", "share", "--json"});
  EXPECT_EQ(j["budget"][0]["input"], "l_s");
  EXPECT_EQ(run_accelcal({"uncertainty", f, "--k", "2", "--coverage", "0.9"}).status, 2);
  EXPECT_EQ(run_accelcal({"uncertainty", f, "--order", "3"}).status, 2);
  EXPECT_EQ(run_accelcal({"uncertainty", f, "--coverage", "1.5"}).status, 2);
}

// [JCGM100] H.2 from its model file: the current in mA, R, X and Z in ohm, one group of
// simultaneous observations with nu = 4 (tests/reference checks the published figures).
TEST(CliUncertainty, GumH2CorrelatedGroup) {
  const auto j =
      run_json({"uncertainty", example("uncertainty/gum-h2-resistance-reactance.toml"), "--json"});
  ASSERT_EQ(j["outputs"].size(), 3u);
  EXPECT_EQ(j["outputs"][0]["dof_method"], "correlated_groups");
  EXPECT_NEAR(j["outputs"][0]["dof_eff"].get<double>(), 4.0, 1e-9);
  EXPECT_NEAR(j["outputs"][0]["value"].get<double>(), 127.732, 0.0005);
  const auto r =
      run_accelcal({"uncertainty", example("uncertainty/gum-h2-resistance-reactance.toml")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("R       127.73  0.071      4  2.78  0.20  [127.53, 127.93]  ohm"));
  EXPECT_THAT(r.out, HasSubstr("the correlated inputs V, I, phi count as one group with nu = 4"));
}

TEST(CliUncertainty, TablesForPeople) {
  const auto r = run_accelcal({"uncertainty", example("uncertainty/gum-h1-end-gauge.toml")});
  ASSERT_EQ(r.status, 0);
  EXPECT_THAT(r.out, HasSubstr("Results"));
  EXPECT_THAT(r.out, HasSubstr("Budget of l (mm)"));
  EXPECT_THAT(r.out, HasSubstr("comparator, systematic effects"));
  // [JCGM100] 7.2.6: U to two significant digits (92.5 nm unrounded here, the GUM's 93 nm being
  // 2.92 x 32 nm), the estimate and the interval's ends to its place: 50.000838 mm, not the
  // 50.0008380 with digits past U's shown before.
  EXPECT_THAT(r.out, HasSubstr("l       50.000838  0.000032   16.8  2.92  0.000092  [50.000746, "
                               "50.000930]  mm"));
  EXPECT_THAT(r.out, Not(HasSubstr("50.0008380")));
  // The budget keeps four significant digits, trailing zeros too, to be re-calculated.
  EXPECT_THAT(r.out, HasSubstr("2.500e-05"));
  EXPECT_THAT(r.out, HasSubstr("-0.0005750"));
}

struct BadModel {
  const char* file;
  const char* where;
  const char* what;
};

void PrintTo(const BadModel& c, std::ostream* os) {
  *os << c.file;
}

class CliBadModel : public ::testing::TestWithParam<BadModel> {};

TEST_P(CliBadModel, ExitsTwoAndNamesTheCulprit) {
  const auto& c = GetParam();
  const auto r = run_accelcal({"uncertainty", source_path("tests/cli/bad/uncertainty/") + c.file});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, StartsWith("accelcal: error: "));
  EXPECT_THAT(r.err, HasSubstr(std::string("/") + c.where));
  EXPECT_THAT(r.err, HasSubstr(c.what));
  EXPECT_TRUE(r.out.empty());
}

std::string bad_model_name(const ::testing::TestParamInfo<BadModel>& info) {
  std::string n = info.param.file;
  return n.substr(0, n.find('.'));
}

INSTANTIATE_TEST_SUITE_P(
    Classes, CliBadModel,
    ::testing::Values(
        BadModel{"not_positive_definite.toml", "not_positive_definite.toml:15:1",
                 "not positive semi-definite (smallest eigenvalue -0.8): the correlations among a, "
                 "b, c contradict each other"},
        BadModel{"unknown_function.toml", "unknown_function.toml:4:42 (field 'output.K1.equation')",
                 "unknown function 'coss'"},
        BadModel{"undefined_input.toml", "undefined_input.toml:4:20 (field 'output.K1.equation')",
                 "undefined name 'E271' in the equation of output 'K1'"},
        BadModel{"output_cycle.toml", "output_cycle.toml:3:13",
                 "the outputs refer to each other in a cycle: K1 -> K0 -> K1"},
        BadModel{"negative_half_width.toml",
                 "negative_half_width.toml:8:14 (field 'input.a.half_width')",
                 "'half_width' must be >= 0, got -0.06"},
        BadModel{"syntax_error.toml", "syntax_error.toml:3:", "TOML syntax"},
        BadModel{"unknown_key.toml", "unknown_key.toml:7:1 (field 'input.a.std_uncertanty')",
                 "unknown key 'std_uncertanty' in input.a"},
        BadModel{"parse_error_column.toml", "parse_error_column.toml:3:23",
                 "missing ')' to close the '(' at column 5 (column 11 of the equation)"}),
    bad_model_name);

TEST(CliUncertainty, MissingFile) {
  const auto r = run_accelcal({"uncertainty", "no/such/model.toml"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("no/such/model.toml: cannot open file for reading"));
}

}  // namespace
}  // namespace accelcal::testing

namespace accelcal::testing {
namespace {

TEST(CliMonteCarlo, JsonCarriesTheMonteCarloResults) {
  const auto j = run_json({"uncertainty", example("uncertainty/jcgm101-9.3-mass.toml"), "--mc",
                           "200000", "--seed", "3", "--json"});
  const auto& mc = j["monte_carlo"];
  EXPECT_EQ(mc["trials"], 200000);
  EXPECT_EQ(mc["seed"], 3);
  const auto& o = mc["outputs"][0];
  for (const char* key : {"mean", "std_uncertainty", "interval_symmetric", "interval_shortest",
                          "histogram", "validation"}) {
    EXPECT_TRUE(o.contains(key)) << key;
  }
  EXPECT_NEAR(o["std_uncertainty"].get<double>(), 0.0754, 0.001);
  std::uint64_t total = 0;
  for (const auto& c : o["histogram"]["counts"]) total += c.get<std::uint64_t>();
  EXPECT_EQ(total, 200000u);
  EXPECT_EQ(o["validation"]["passed"], false);
}

TEST(CliMonteCarlo, SameSeedSameJsonOnOneOrTwoThreads) {
  const std::string f = example("yu-xiong-2018/k1-proper.toml");
  auto one =
      run_json({"uncertainty", f, "--mc", "300000", "--seed", "9", "--threads", "1", "--json"});
  auto two =
      run_json({"uncertainty", f, "--mc", "300000", "--seed", "9", "--threads", "2", "--json"});
  one["monte_carlo"].erase("threads");
  two["monte_carlo"].erase("threads");
  EXPECT_EQ(one["monte_carlo"], two["monte_carlo"]);
}

// Adaptive Monte Carlo stops on every example and says how many trials it took; the validation
// verdict is printed.
TEST(CliMonteCarlo, AdaptiveOnEveryExample) {
  for (const char* f : {"uncertainty/gum-h1-end-gauge.toml", "uncertainty/jcgm101-9.3-mass.toml",
                        "uncertainty/jcgm101-9.2-additive-normal.toml",
                        "uncertainty/jcgm101-9.2-additive-rectangular.toml",
                        "yu-xiong-2018/k1-proper.toml", "yu-xiong-2018/k1-published.toml"}) {
    SCOPED_TRACE(f);
    const auto r = run_accelcal({"uncertainty", example(f), "--mc-adaptive"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, ::testing::ContainsRegex("Monte Carlo \\(JCGM 101\\): [0-9]+ trials in "
                                                "[0-9]+ adaptive batches of 10000"));
    EXPECT_THAT(r.out, HasSubstr("Validation of the GUM framework (JCGM 101 §8)"));
    EXPECT_THAT(r.out,
                ::testing::ContainsRegex("the GUM uncertainty framework is (not )?validated"));
    const auto j = run_json({"uncertainty", example(f), "--mc-adaptive", "--json"});
    EXPECT_TRUE(j["monte_carlo"]["converged"].get<bool>());
    EXPECT_EQ(j["monte_carlo"]["trials"].get<std::uint64_t>() % 10000, 0u);
  }
}

TEST(CliMonteCarlo, BadOptionsAndUndefinedModels) {
  const std::string f = example("uncertainty/jcgm101-9.3-mass.toml");
  EXPECT_EQ(run_accelcal({"uncertainty", f, "--mc", "1000", "--mc-adaptive"}).status, 2);
  EXPECT_EQ(run_accelcal({"uncertainty", f, "--mc", "1"}).status, 2);
  EXPECT_EQ(run_accelcal({"uncertainty", f, "--mc", "abc"}).status, 2);
  EXPECT_EQ(run_accelcal({"uncertainty", f, "--mc-adaptive", "--digits", "9"}).status, 2);
  const auto few = run_accelcal({"uncertainty", f, "--mc", "10"});
  EXPECT_EQ(few.status, 2);
  EXPECT_THAT(few.err, HasSubstr("too few for a 0.95 coverage interval"));
  const auto r = run_accelcal({"uncertainty",
                               source_path("tests/cli/bad/uncertainty/undefined_for_draws.toml"),
                               "--mc", "10000"});
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("not usable"));
  EXPECT_THAT(r.out, HasSubstr("not a finite number"));
}

}  // namespace
}  // namespace accelcal::testing
