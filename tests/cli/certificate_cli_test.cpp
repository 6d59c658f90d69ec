// Certificates of stored runs (issue 18): issued under the example lab from the example
// campaign on the simulated station, numbered by the database, amended, verified.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kLab = source_path("examples/lab/lab.toml");

// The example campaign, two of its runs, stored in a database of this test's own.
std::string campaign_database(const std::string& name) {
  const std::string db = temp_path(name);
  fs::remove(db);
  std::string plan = read_file(source_path("examples/station/campaign-001.toml"));
  replace_all(plan, "runs = 8", "runs = 2");
  const std::string plan_file = temp_path(name + "-plan.toml");
  std::ofstream(plan_file) << plan;
  SimStation s("001", name);
  EXPECT_TRUE(s.server);
  const auto r = run_accelcal({"run", plan_file, "--station", s.station_file, "--db", db});
  EXPECT_EQ(r.status, 0) << r.err;
  return db;
}

TEST(CliCertificate, IssuedAmendedAndVerified) {
  const std::string db = campaign_database("certificate.db");
  const std::string year =
      nlohmann::json::parse(
          run_accelcal({"db", "show", "1", "--db", db, "--json"}).out)["started_utc"]
          .get<std::string>()
          .substr(0, 4);
  const std::string first_number = "ACC-" + year + "-0001";
  const std::string page = temp_path("certificate-1.html");
  fs::remove(page);
  const auto issued = run_accelcal(
      {"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--html", page, "--json"});
  ASSERT_EQ(issued.status, 0) << issued.err;
  const auto record = nlohmann::json::parse(issued.out);
  EXPECT_EQ(record["number"], first_number);
  EXPECT_TRUE(record["replaces"].is_null());
  const std::string html = read_file(page);
  // What ISO/IEC 17025 §7.8 asks a certificate to show, from the lab profile, the plan's
  // [item] and [customer], the stored run and its analysis.
  for (const std::string& text :
       {first_number, std::string("Example Inertial Sensor Calibration Laboratory"),
        std::string("Example Navigation Systems Ltd."),
        std::string("QA-2000 (quartz-flexure servo accelerometer)"), std::string("Li Ming"),
        std::string("approved by"), std::string("Zhang Wei"), std::string("CNAS L00000"),
        std::string("counter(page) \" of \" counter(pages)"), std::string("mA/g"),
        std::string("Temperature at the unit"), std::string("The results relate only to")}) {
    EXPECT_THAT(html, HasSubstr(text)) << text;
  }
  // K1 with its U and k, rounded together (JCGM 100 7.2.6).
  const auto shown = nlohmann::json::parse(
      run_accelcal({"certificate", "show", first_number, "--db", db, "--json"}).out);
  const auto& k1 = shown["document"]["results"][0];
  EXPECT_EQ(k1["quantity"], "K1");
  EXPECT_THAT(html, HasSubstr(k1["stated_value"].get<std::string>() + " mA/g"));
  EXPECT_THAT(html, HasSubstr(k1["stated_uncertainty"].get<std::string>() + " mA/g"));
  // 0.199835 mA/g: the simulated unit's true K1 (examples/station/simulated-001.toml); the mean
  // of two runs lies within its U of it (3 U leaves room for the chance of a 95 % interval).
  EXPECT_NEAR(k1["value"].get<double>(), 0.199835, 3 * k1["expanded_uncertainty"].get<double>());
  // No path of this machine on the certificate: the plan by its file name only.
  EXPECT_THAT(html, ::testing::Not(HasSubstr(fs::path(db).parent_path().string())));

  // Intact as issued; one digit of K1 changed is found, with or without the database.
  EXPECT_EQ(run_accelcal({"certificate", "verify", page}).status, 0);
  EXPECT_EQ(run_accelcal({"certificate", "verify", page, "--db", db}).status, 0);
  std::string changed = html;
  const std::string value = k1["stated_value"].get<std::string>();
  const auto at = changed.find(value + " mA/g");
  ASSERT_NE(at, std::string::npos);
  char& digit = changed[at + value.size() - 1];
  digit = digit == '9' ? '8' : static_cast<char>(digit + 1);
  const std::string tampered = temp_path("certificate-tampered.html");
  std::ofstream(tampered, std::ios::binary) << changed;
  const auto bad = run_accelcal({"certificate", "verify", tampered});
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_THAT(bad.out, HasSubstr("NOT intact"));
  // The value changed everywhere, in the embedded document too: the page's SHA-256 is then
  // not the document's, and the stored page's hash differs as well.
  std::string everywhere = html;
  std::string forged = value;
  forged.back() = forged.back() == '9' ? '8' : static_cast<char>(forged.back() + 1);
  replace_all(everywhere, value, forged);
  std::ofstream(tampered, std::ios::binary | std::ios::trunc) << everywhere;
  EXPECT_EQ(run_accelcal({"certificate", "verify", tampered}).status, 1);
  EXPECT_EQ(run_accelcal({"certificate", "verify", tampered, "--db", db}).status, 1);
  // Issued again: an amendment, with the next number, naming the one it replaces.
  const auto again =
      run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--json"});
  ASSERT_EQ(again.status, 0) << again.err;
  const auto amended = nlohmann::json::parse(again.out);
  EXPECT_EQ(amended["number"], "ACC-" + year + "-0002");
  EXPECT_EQ(amended["replaces"], first_number);
  const auto list =
      nlohmann::json::parse(run_accelcal({"certificate", "list", "--db", db, "--json"}).out);
  ASSERT_EQ(list.size(), 2u);  // both kept
  // The stored page is the issued one, byte for byte.
  const std::string again_page = temp_path("certificate-1-again.html");
  fs::remove(again_page);
  ASSERT_EQ(
      run_accelcal({"certificate", "show", first_number, "--db", db, "--html", again_page}).status,
      0);
  EXPECT_EQ(read_file(again_page), html);
}

// Two processes issuing certificates of one lab at once get different, consecutive numbers.
TEST(CliCertificate, IssuedAtOnceFromTwoProcesses) {
  const std::string db = campaign_database("certificates-at-once.db");
  std::vector<std::unique_ptr<Background>> issuers;
  for (int k = 0; k < 2; ++k) {
    issuers.push_back(
        std::make_unique<Background>(std::vector<std::string>{"certificate", "issue", "--run", "1",
                                                              "--db", db, "--lab", kLab, "--json"},
                                     temp_path("issuer-" + std::to_string(k) + ".log")));
  }
  for (auto& p : issuers) EXPECT_EQ(p->wait(60.0), 0);
  const auto list =
      nlohmann::json::parse(run_accelcal({"certificate", "list", "--db", db, "--json"}).out);
  ASSERT_EQ(list.size(), 2u);
  std::set<std::string> numbers;
  for (const auto& c : list) numbers.insert(c["number"].get<std::string>());
  ASSERT_EQ(numbers.size(), 2u);
  EXPECT_TRUE(numbers.begin()->ends_with("-0001")) << *numbers.begin();
  EXPECT_TRUE(numbers.rbegin()->ends_with("-0002")) << *numbers.rbegin();
}

TEST(CliCertificate, RefusesWhatItCannotIssue) {
  const std::string db = campaign_database("certificate-refused.db");
  const auto no_run =
      run_accelcal({"certificate", "issue", "--run", "9", "--db", db, "--lab", kLab});
  EXPECT_EQ(no_run.status, 2);
  EXPECT_THAT(no_run.err, HasSubstr("run 9"));
  const std::string bad_lab = temp_path("bad-lab.toml");
  std::ofstream(bad_lab) << "[lab]\nid = \"x\"\nname = \"n\"\naddress = \"a\"\n";
  const auto lab =
      run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", bad_lab});
  EXPECT_EQ(lab.status, 2);
  EXPECT_THAT(lab.err, HasSubstr("signatory"));
  EXPECT_EQ(run_accelcal({"certificate", "verify", kLab}).status, 1);  // not a certificate
  const auto unknown = run_accelcal({"certificate", "show", "ACC-1999-0001", "--db", db});
  EXPECT_EQ(unknown.status, 2);
  EXPECT_THAT(unknown.err, HasSubstr("no certificate ACC-1999-0001"));
}

}  // namespace
}  // namespace accelcal::testing
