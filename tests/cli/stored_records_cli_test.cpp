// Every stored record a result depends on is checked (issue 39): the stored plan and station
// file, the stored results and the certificates' documents carry a checksum (schema 7), every
// read verifies it, and a changed one is refused naming the record and the database; db check
// finds each. The changes here are made to the database file's bytes, as damage or a hand
// outside accelcal would, the same length so that SQLite itself sees nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;

const std::string kLab = source_path("examples/lab/lab.toml");

// Replaces every `from` in the database file by `to` (of the same length); how many.
int change_bytes(const std::string& db, const std::string& from, const std::string& to) {
  EXPECT_EQ(from.size(), to.size());
  std::string bytes = read_file(db);
  int n = 0;
  for (auto at = bytes.find(from); at != std::string::npos; at = bytes.find(from, at + 1)) {
    bytes.replace(at, from.size(), to);
    ++n;
  }
  std::ofstream(db, std::ios::binary | std::ios::trunc) << bytes;
  return n;
}

// Before: value_ohm 500 -> 580 in the stored plan passed db check and moved K1 by 14 %, and
// certificate issue certified K1 = 0.17227 mA/g.
TEST(CliStoredRecords, AChangedStoredPlanIsRefusedNotCertified) {
  const std::string db = campaign_database("changed-plan.db");
  ASSERT_GE(change_bytes(db, "value_ohm = 500", "value_ohm = 580"), 1);
  const std::string why =
      "run 1: its stored plan (runs.plan_text) does not match the checksum stored with it";
  const auto fit = run_accelcal({"fit", "--db", db, "--run", "1", "--json"});
  EXPECT_EQ(fit.status, 2) << fit.out;
  EXPECT_THAT(fit.err, HasSubstr(why));
  EXPECT_THAT(fit.err, HasSubstr(db));
  const auto issued =
      run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--json"});
  EXPECT_EQ(issued.status, 2) << issued.out;
  EXPECT_THAT(issued.err, HasSubstr(why));
  const auto check = run_accelcal({"db", "check", "--db", db});
  EXPECT_EQ(check.status, 1);
  EXPECT_THAT(check.out, HasSubstr(why));
}

TEST(CliStoredRecords, AChangedStoredStationFileIsRefused) {
  const std::string db = campaign_database("changed-station.db");
  ASSERT_GE(change_bytes(db, "retries = 2", "retries = 3"), 1);
  const auto fit = run_accelcal({"fit", "--db", db, "--run", "1"});
  EXPECT_EQ(fit.status, 2);
  EXPECT_THAT(fit.err, HasSubstr("run 1: its stored station file (runs.station_text) does not "
                                 "match the checksum"));
}

// Before: a changed digit in a stored result was printed by db show --json with exit 0, and a
// broken JSON there ended in exit 3.
TEST(CliStoredRecords, AChangedStoredResultIsRefused) {
  const std::string db = campaign_database("changed-result.db");
  // The stored fit's document names the plan's gravity ("value_m_s2":9.801486); the plan's
  // text writes it "value_m_s2 = 9.801486", which stays.
  ASSERT_GE(change_bytes(db, "\"value_m_s2\":9.801486", "\"value_m_s2\":9.801487"), 1);
  const auto shown = run_accelcal({"db", "show", "1", "--db", db, "--json"});
  EXPECT_EQ(shown.status, 2) << shown.out;
  EXPECT_THAT(shown.err, HasSubstr("run 1: its stored result '"));
  EXPECT_THAT(shown.err, HasSubstr("does not match the checksum stored with it"));
  ASSERT_GE(change_bytes(db, "\"value_m_s2\":9.801487", "\"value_m_s2\":9.80148}"), 1);
  const auto broken = run_accelcal({"db", "show", "1", "--db", db, "--json"});
  EXPECT_EQ(broken.status, 2) << broken.err;  // refused as changed, never an internal error
  const auto check = run_accelcal({"db", "check", "--db", db, "--json"});
  EXPECT_EQ(check.status, 1);
  EXPECT_THAT(check.out, HasSubstr("its stored result"));
}

// Before: a changed digit in a stored certificate's document was written out by certificate
// show --html with exit 0.
TEST(CliStoredRecords, AChangedCertificateDocumentIsRefused) {
  const std::string db = campaign_database("changed-certificate.db");
  const auto issued =
      run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--json"});
  ASSERT_EQ(issued.status, 0) << issued.err;
  const std::string number = json_of(issued)["number"];
  const auto doc = json_of(run_accelcal({"certificate", "show", number, "--db", db, "--json"}));
  const std::string stated = doc["document"]["results"][0]["stated_value"];
  std::string other = stated;
  other.back() = other.back() == '9' ? '8' : static_cast<char>(other.back() + 1);
  ASSERT_GE(
      change_bytes(db, "\"stated_value\":\"" + stated + "\"", "\"stated_value\":\"" + other + "\""),
      1);
  const std::string page = temp_path("changed-certificate.html");
  const auto shown = run_accelcal({"certificate", "show", number, "--db", db, "--html", page});
  EXPECT_EQ(shown.status, 2);
  EXPECT_THAT(shown.err, HasSubstr("certificate " + number +
                                   ": its stored document does not match the checksum stored "
                                   "with it"));
  EXPECT_FALSE(std::ifstream(page).good());  // nothing written
  const auto check = run_accelcal({"db", "check", "--db", db});
  EXPECT_EQ(check.status, 1);
  EXPECT_THAT(check.out, HasSubstr("its stored document does not match the checksum"));
}

}  // namespace
}  // namespace accelcal::testing
