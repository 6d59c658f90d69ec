// Serial numbers and unit names where they enter (issue 39): kept in Unicode NFC and trimmed,
// refused with a control or zero-width character, and names that differ only by case, width
// or white space reported as possible duplicates. Before, NFD, NBSP, zero-width space and
// full-width forms each split a unit's history silently.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;

const std::string kPlan = source_path("examples/station/campaign-001.toml");

// examples/long-form/sn1042.csv with its unit written as `unit`.
std::string sn1042_named(const std::string& file_name, const std::string& unit) {
  std::string text = read_file(source_path("examples/long-form/sn1042.csv"));
  replace_all(text, "\nSN1042,", "\n\"" + unit + "\",");
  const std::string file = temp_path(file_name);
  std::ofstream(file) << text;
  return file;
}

TEST(CliUnitNames, ControlAndZeroWidthCharactersAreRefusedWhereTheyEnter) {
  for (const std::string& bad : {std::string("SN\xe2\x80\x8b"
                                             "1042"),
                                 std::string("SN\x1b"
                                             "1042"),
                                 std::string("SN\xe2\x80\xae"
                                             "1042")}) {
    const std::string file = sn1042_named("name-bad.csv", bad);
    const auto r = run_accelcal({"fit", file, "--resistance-ohm", "500"});
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_THAT(r.err, HasSubstr("name-bad.csv:5:"));
    EXPECT_THAT(r.err, HasSubstr("is not a usable name: character 3 is U+"));
  }
  std::string plan = read_file(kPlan);
  replace_all(plan, "serial = \"001\"",
              "serial = \"0\xe2\x80\x8b"
              "01\"");
  const std::string plan_file = temp_path("name-bad-plan.toml");
  std::ofstream(plan_file) << plan;
  const auto r = run_accelcal({"budget", plan_file});
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr("(field 'item.serial'): 'serial' \"0"));
  EXPECT_THAT(r.err, HasSubstr("U+200B (Cf)"));
}

// An NFD spelling with NBSP around it is stored as the NFC name: one history, not two.
TEST(CliUnitNames, DecomposedAndPaddedNamesAreStoredAsOne) {
  const std::string db = temp_path("names-nfc.db");
  std::filesystem::remove(db);
  const std::string nfc = "Caf\xc3\xa9-7";  // é as one code point
  const std::string nfd =
      "\xc2\xa0"
      "Cafe\xcc\x81-7 ";  // e + combining acute, NBSP, space
  for (const auto& [name, unit] :
       {std::pair<std::string, std::string>{"names-a.csv", nfc}, {"names-b.csv", nfd}}) {
    const auto r =
        run_accelcal({"db", "import", sn1042_named(name, unit), "--db", db, "--plan", kPlan,
                      "--date", name == "names-a.csv" ? "2024-01-01" : "2025-01-01"});
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const auto list = json_of(run_accelcal({"db", "list", "--db", db, "--json"}));
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0]["unit"], nfc);
  EXPECT_EQ(list[1]["unit"], nfc);
  const auto h = run_accelcal({"history", nfd, "--db", db, "--json"});
  ASSERT_EQ(h.status, 0) << h.err;
  EXPECT_EQ(json_of(h)["calibrations"].size(), 2u);
  EXPECT_EQ(json_of(h)["serial"], nfc);
}

// Full-width forms and a change of case are other characters, so other units; but a reader
// would take them for one, so db list and history say so.
TEST(CliUnitNames, LookalikeNamesAreReportedAsPossibleDuplicates) {
  const std::string db = temp_path("names-lookalike.db");
  std::filesystem::remove(db);
  const std::string full_width =
      "\xef\xbc\xb3\xef\xbc\xae"
      "1042";  // ＳＮ1042
  int k = 0;
  for (const std::string& unit : {std::string("SN1042"), full_width, std::string("sn1042")}) {
    const auto r = run_accelcal(
        {"db", "import", sn1042_named("look-" + std::to_string(k) + ".csv", unit), "--db", db,
         "--plan", kPlan, "--date", "202" + std::to_string(3 + k) + "-01-01"});
    ++k;
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const auto list = run_accelcal({"db", "list", "--db", db});
  ASSERT_EQ(list.status, 0) << list.err;
  EXPECT_THAT(list.out, HasSubstr("possible duplicate: units 'SN1042' (run 1), '" + full_width +
                                  "' (run 2) and 'sn1042' (run 3) differ only by case, width or "
                                  "white space"));
  const auto j = json_of(run_accelcal({"db", "list", "--db", db, "--json"}));
  EXPECT_EQ(j[0]["possible_duplicate_of"], nlohmann::json::array({full_width, "sn1042"}));
  const auto h = run_accelcal({"history", "SN1042", "--db", db, "--json"});
  ASSERT_EQ(h.status, 0) << h.err;
  const auto hj = json_of(h);
  EXPECT_EQ(hj["calibrations"].size(), 1u);
  ASSERT_EQ(hj["possible_duplicates"].size(), 1u);
  EXPECT_THAT(hj["possible_duplicates"][0].get<std::string>(), HasSubstr("'sn1042' (run 3)"));
  const auto text = run_accelcal({"history", "SN1042", "--db", db});
  EXPECT_THAT(text.out + text.err, HasSubstr("differ only by case, width or white space"));
}

}  // namespace
}  // namespace accelcal::testing
