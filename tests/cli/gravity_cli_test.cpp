// What K1 is per (issue 38): a campaign at a site whose gravity is not g_n. The simulated
// station stands at latitude 31.2°, 10 m (Shanghai: GRS80 normal gravity 9.794168 m/s²,
// 0.998727 g_n), its unit's truth per g_n; the plan states the site's gravity computed from the
// same latitude and height. fit, report, certificate and DCC give K1 per g_n within U of the
// truth, the budget lists g; the same readings with the gravity assumed (taken as g_n) are
// per local g, 1 273 ppm off, marked so, and refused by certificate issue unless asked.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;

const std::string kLab = source_path("examples/lab/lab.toml");
const std::string kSchema = source_path("src/certificate/dcc-schema/dcc-3.1.2.xsd");

// The simulated unit's K1 (examples/station/simulated-001.toml), per g_n: what the station's
// readings are made of at any site. Each turn-on moves it by 30 ppm (1 sigma).
constexpr double kTrueK1_mA_per_g = 0.199835;
// GRS80 normal gravity at 31.2°, 10 m (Somigliana with [Moritz2000]'s constants and the
// second-order height series; computed independently in Python to 1e-12).
constexpr double kShanghai_m_s2 = 9.794167534556;

const char* kExampleGravity =
    "[gravity]                        # the site's gravity: K1 and the others are per g_n\n"
    "site = \"Example lab, Beijing (Haidian)\"\n"
    "value_m_s2 = 9.801486            # an example survey value: replace with your site's\n"
    "std_uncertainty_m_s2 = 2e-7      # 0.02 mGal\n"
    "source = \"example: relative gravimeter tie to a national gravity network station, report "
    "EX-2026-001\"\n";

const char* kExampleSite =
    "[site]                     # where the station stands: its gravity (the simulator's too)\n"
    "site = \"Example lab, Beijing (Haidian)\"\n"
    "value_m_s2 = 9.801486      # an example survey value: replace with your site's\n"
    "std_uncertainty_m_s2 = 2e-7\n"
    "source = \"example: relative gravimeter tie to a national gravity network station, report "
    "EX-2026-001\"\n";

// The example campaign of two runs with another [gravity] table.
std::string plan_with_gravity(const std::string& name, const std::string& gravity) {
  std::string plan = read_file(source_path("examples/station/campaign-001.toml"));
  replace_all(plan, "runs = 8", "runs = 2");
  EXPECT_NE(plan.find(kExampleGravity), std::string::npos);
  replace_all(plan, kExampleGravity, gravity);
  const std::string file = temp_path(name);
  std::ofstream(file) << plan;
  return file;
}

// A fit's K1 and its expanded uncertainty from the instruments (docs/json.md, fit).
struct K1 {
  double value = 0.0;
  double U = 0.0;
};
K1 k1_of(const nlohmann::json& fit) {
  return {fit.at("k1_mA_per_g").get<double>(),
          fit.at("expanded_uncertainty").at("k1_mA_per_g").get<double>()};
}

struct Shanghai : ::testing::Test {
  static void SetUpTestSuite() {
    db = temp_path("gravity-shanghai.db");
    std::remove(db.c_str());
    computed = plan_with_gravity("gravity-computed.toml",
                                 "[gravity]\nsite = \"Shanghai\"\nlatitude_deg = 31.2\n"
                                 "height_m = 10\n");
    assumed = plan_with_gravity("gravity-assumed.toml", "[gravity]\nassume_standard = true\n");
    // The station at Shanghai: no [site] of its own, the simulator told its latitude.
    SimStation s(
        "001", "gravity-shanghai", {},
        {{kExampleSite, ""},
         {"resistance_ohm = 500\n", "resistance_ohm = 500\nlatitude_deg = 31.2\nheight_m = 10\n"}});
    ASSERT_TRUE(s.server);
    const auto a = run_accelcal({"run", computed, "--station", s.station_file, "--db", db});
    ASSERT_EQ(a.status, 0) << a.err;  // run 1, two tumbles
    const auto b = run_accelcal({"run", assumed, "--station", s.station_file, "--db", db});
    ASSERT_EQ(b.status, 0) << b.err;  // run 2, two tumbles
  }
  static std::string db, computed, assumed;
};
std::string Shanghai::db, Shanghai::computed, Shanghai::assumed;

void report_states_the_gravity() {
  const std::string db = Shanghai::db;
  const std::string html = temp_path("gravity-report.html");
  const auto r = run_accelcal({"report", "--db", db, "--run", "1", "--html", html, "--force"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(read_file(html), HasSubstr("g = g_n = 9.80665 m/s²; local gravity 9.7941675"));
}

void certificate_and_dcc_per_g_n() {
  const std::string db = Shanghai::db;
  const std::string page = temp_path("gravity-1.html");
  const std::string dcc = temp_path("gravity-1.xml");
  const auto issued = run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab,
                                    "--html", page, "--dcc", dcc, "--force", "--json"});
  ASSERT_EQ(issued.status, 0) << issued.err;
  const auto record = json_of(issued);
  const auto shown =
      json_of(run_accelcal({"certificate", "show", record["number"], "--db", db, "--json"}));
  const auto& doc = shown["document"];
  EXPECT_EQ(doc["basis"]["gravity"]["per"], "g_n");
  const auto& k1 = doc["results"][0];
  ASSERT_EQ(k1["quantity"], "K1");
  EXPECT_LT(std::abs(k1["value"].get<double>() - kTrueK1_mA_per_g),
            k1["expanded_uncertainty"].get<double>());
  const std::string html = read_file(page);
  EXPECT_THAT(html, HasSubstr("g = g_n = 9.80665 m/s²; local gravity g_L = 9.7942 m/s² ± 0.0010 "
                              "m/s² (k = 2; Shanghai, normal gravity computed"));
  EXPECT_THAT(html, HasSubstr("I / K1 = K0 + a_i + K2 a_i² + δo a_p − δp a_o"));
  // The DCC: valid, local gravity as an influence condition with its U, K1 as on the page.
  const auto lint = run_program("xmllint", {"--noout", "--schema", kSchema, dcc});
  EXPECT_EQ(lint.status, 0) << lint.err;
  const std::string xml = read_file(dcc);
  EXPECT_THAT(xml, HasSubstr("refType=\"accelcal_localGravity\""));
  EXPECT_THAT(xml, HasSubstr("<si:unit>\\metre\\second\\tothe{-2}</si:unit>"));
  const auto read = json_of(run_accelcal({"dcc", "read", dcc, "--json"}));
  bool k1_found = false;
  for (const auto& q : read["results"]) {
    if (q["ref_type"] != "accelcal_K1") continue;
    k1_found = true;
    EXPECT_LT(std::abs(q["values"][1]["value"].get<double>() - kTrueK1_mA_per_g),
              q["values"][1]["expanded_uncertainty"].get<double>());
  }
  EXPECT_TRUE(k1_found);
}

void certificate_per_local_g_only_when_asked() {
  const std::string db = Shanghai::db;
  const auto refused =
      run_accelcal({"certificate", "issue", "--run", "2", "--db", db, "--lab", kLab, "--json"});
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr("per local g, not per g_n"));
  EXPECT_THAT(refused.err, HasSubstr("--per-local-g"));
  const std::string page = temp_path("gravity-2.html");
  const auto issued = run_accelcal({"certificate", "issue", "--run", "2", "--db", db, "--lab", kLab,
                                    "--per-local-g", "--html", page, "--force"});
  ASSERT_EQ(issued.status, 0) << issued.err;
  EXPECT_THAT(read_file(page), HasSubstr("the results are per local g, not per g_n"));
}

TEST_F(Shanghai, PerGnInFitReportCertificateAndDcc) {
  const auto r = run_accelcal({"fit", "--db", db, "--run", "1", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = json_of(r);
  const auto& g = j["input"]["gravity"];
  EXPECT_EQ(g["per"], "g_n");
  EXPECT_EQ(g["origin"], "computed");
  EXPECT_NEAR(g["value_m_s2"].get<double>(), kShanghai_m_s2, 1e-9);
  EXPECT_DOUBLE_EQ(g["std_uncertainty_m_s2"].get<double>(), 5e-4);  // 50 mGal, the default
  ASSERT_EQ(j["fits"].size(), 2u);
  for (const auto& f : j["fits"]) {
    const K1 k1 = k1_of(f);
    EXPECT_LT(std::abs(k1.value - kTrueK1_mA_per_g), k1.U) << "tumble " << f["run"];
  }
  report_states_the_gravity();
  certificate_and_dcc_per_g_n();
}

TEST_F(Shanghai, PerLocalGWhenAssumedAndCertifiedOnlyWhenAsked) {
  const auto r = run_accelcal({"fit", "--db", db, "--run", "2", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["input"]["gravity"]["per"], "local_g");
  EXPECT_EQ(j["input"]["gravity"]["origin"], "assumed");
  // Per local g the scale factor is smaller by g_L / g_n: 1 273 ppm, many times its U.
  for (const auto& f : j["fits"]) {
    const K1 k1 = k1_of(f);
    EXPECT_NEAR(k1.value / kTrueK1_mA_per_g, kShanghai_m_s2 / 9.80665, 2e-4);
    EXPECT_GT(std::abs(k1.value - kTrueK1_mA_per_g), 4.0 * k1.U);
  }
  const auto text = run_accelcal({"fit", "--db", db, "--run", "2"});
  EXPECT_THAT(text.out, HasSubstr("coefficients per g = local g (local gravity not measured)"));
  certificate_per_local_g_only_when_asked();
}

TEST(CliGravity, BudgetListsGWithItsUncertaintyAndShare) {
  const std::string computed =
      plan_with_gravity("gravity-budget.toml",
                        "[gravity]\nsite = \"Shanghai\"\nlatitude_deg = 31.2\nheight_m = 10\n");
  const auto r = run_accelcal({"budget", computed, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["plan"]["gravity"]["per"], "g_n");
  bool found = false;
  for (const auto& row : j["proper_budget"]["budget"]) {
    if (row["input"] != "g" || row["kind"] == "correlation") continue;
    found = true;
    EXPECT_NEAR(row["std_uncertainty"].get<double>(), 5e-4 / 9.80665, 1e-12);
    EXPECT_GT(row["percent"].get<double>(), 0.0) << row;
  }
  EXPECT_TRUE(found) << j["proper_budget"]["budget"].dump();
}

// One plan (issue 46): a setting given over a stored run's plan is the plan the uncertainty is
// evaluated with too. fit --resistance-ohm 600 gave K1 at 600 ohm with the u of K1 at the
// plan's 500 ohm (U unchanged while K1 fell by 1/1.2); now it is, to 2 %, the U of a plan of
// 600 ohm.
TEST_F(Shanghai, AnOverriddenResistorIsTheUncertaintysToo) {
  std::string text = read_file(computed);
  replace_all(text, "value_ohm = 500", "value_ohm = 600");
  const std::string plan600 = temp_path("plan-600-ohm.toml");
  std::ofstream(plan600) << text;
  const auto base = run_accelcal({"fit", "--db", db, "--run", "1", "--json"});
  const auto over =
      run_accelcal({"fit", "--db", db, "--run", "1", "--resistance-ohm", "600", "--json"});
  const auto as_plan = run_accelcal({"fit", "--db", db, "--run", "1", "--plan", plan600, "--json"});
  ASSERT_EQ(base.status, 0) << base.err;
  ASSERT_EQ(over.status, 0) << over.err;
  ASSERT_EQ(as_plan.status, 0) << as_plan.err;
  const K1 a = k1_of(json_of(base)["fits"][0]);
  const K1 b = k1_of(json_of(over)["fits"][0]);
  const K1 c = k1_of(json_of(as_plan)["fits"][0]);
  EXPECT_NEAR(b.value / a.value, 500.0 / 600.0, 1e-12);
  EXPECT_NEAR(b.value, c.value, 1e-15);
  // The override scales the resistor's bound with its value; the plan of 600 ohm derives it from
  // the DMM's specification, whose range term does not scale: 1.4 % apart in U.
  EXPECT_NEAR(b.U / c.U, 1.0, 0.02);
  EXPECT_GT(std::abs(b.U / a.U - 1.0), 0.03);  // not the 500 ohm plan's U (before: equal)
}

// The history does not join calibrations per local g to those per g_n unless asked to convert,
// and then names each converted run.
TEST_F(Shanghai, HistoryRefusesMixedBasesUnlessConverted) {
  const auto refused = run_accelcal({"history", "001", "--db", db});
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr("run(s) 2 per local g"));
  const auto converted =
      run_accelcal({"history", "001", "--db", db, "--convert-local-g", "--json"});
  ASSERT_EQ(converted.status, 0) << converted.err;
  const auto j = json_of(converted);
  EXPECT_THAT(j.dump(), HasSubstr("run 2 (per local g) converted to per g_n with the site gravity "
                                  "of run 1"));
}

}  // namespace
}  // namespace accelcal::testing
