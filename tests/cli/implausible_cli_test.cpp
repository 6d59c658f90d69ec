// Implausible inputs are refused, not certified (issue 39): a DMM's overload value, a reading
// beyond any servo accelerometer's output or a temperature no calibration is made at makes its
// tumble unusable with the reason, and such a run is not certified; dates beyond the years the
// store holds are refused where they enter instead of wrapping around.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "accelcal/core/utc.hpp"
#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;

const std::string kLab = source_path("examples/lab/lab.toml");

// examples/long-form/sn1042.csv with one row's text replaced (its first sample at 0 deg).
std::string sn1042_with(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = read_file(source_path("examples/long-form/sn1042.csv"));
  EXPECT_NE(text.find(from), std::string::npos) << from;
  replace_all(text, from, to);
  const std::string file = temp_path(name);
  std::ofstream(file) << text;
  return file;
}

// Before: one 9.9E+37 sample (a 34401A's overload reading) among three gave K1 = 1e37 mA/g,
// usable; a 1e308 V reading and a 1e308 °C temperature were fitted as well.
TEST(CliImplausible, OverloadAndImpossibleReadingsMakeTheTumbleUnusable) {
  struct Case {
    std::string to, reason;
  } cases[] = {
      {"SN1042,1,0,9.9E+37,23.1",
       "reads 3.3e+37: a DMM's overload value (9.9E+37) among its samples"},
      {"SN1042,1,0,-9.9E+37,23.1", "a DMM's overload value (9.9E+37)"},
      {"SN1042,1,0,1e308,23.1", "a DMM's overload value (9.9E+37)"},
      {"SN1042,1,0,300,23.1", "A, beyond any servo accelerometer's output (0.1 A)"},
      {"SN1042,1,0,-0.00001753,1e308", "has a temperature of 3.333e+307 °C, outside -100 to 250"},
  };
  int k = 0;
  for (const auto& c : cases) {
    const std::string file = sn1042_with("implausible-" + std::to_string(k++) + ".csv",
                                         "SN1042,1,0,-0.00001753,23.1", c.to);
    const auto r = run_accelcal({"fit", file, "--resistance-ohm", "500", "--json"});
    EXPECT_EQ(r.status, 1) << c.to << "\n" << r.err;
    const auto j = json_of(r);
    ASSERT_FALSE(j["fits"].empty()) << c.to;
    EXPECT_FALSE(j["fits"][0]["usable"].get<bool>()) << c.to;
    EXPECT_THAT(j["fits"][0]["reason"].get<std::string>(), HasSubstr(c.reason)) << c.to;
    EXPECT_THAT(j["fits"][0]["reason"].get<std::string>(), HasSubstr("the position at 0 deg"));
    EXPECT_TRUE(j["fits"][0]["k1_mA_per_g"].is_null()) << c.to;
  }
}

// Beyond the plan's DMM range (1 V, read to 120 %): 1.5 V is no reading of that range.
TEST(CliImplausible, BeyondThePlansRange) {
  const std::string file =
      sn1042_with("beyond-range.csv", "SN1042,1,0,-0.00001753,23.1", "SN1042,1,0,4.5,23.1");
  const auto r = run_accelcal(
      {"fit", file, "--plan", source_path("examples/station/campaign-001.toml"), "--json"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_THAT(json_of(r)["fits"][0]["reason"].get<std::string>(),
              HasSubstr(" V, beyond the plan's DMM range (1 V)"));
}

// Before: an imported file with one overload sample was certified, K1 = 1.1e+37 mA/g.
TEST(CliImplausible, AnImportedOverloadIsNotCertified) {
  const std::string db = temp_path("overload.db");
  const std::string file =
      sn1042_with("overload-import.csv", "SN1042,1,0,-0.00001753,23.1", "SN1042,1,0,9.9E+37,23.1");
  const auto imported =
      run_accelcal({"db", "import", file, "--db", db, "--plan",
                    source_path("examples/station/campaign-001.toml"), "--date", "2026-03-01"});
  ASSERT_EQ(imported.status, 0) << imported.err;  // stored as read: nothing is lost
  const auto issued =
      run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--json"});
  EXPECT_EQ(issued.status, 2) << issued.out;
  EXPECT_THAT(issued.err, HasSubstr("tumble 1 of unit SN1042 is not usable"));
  EXPECT_THAT(issued.err, HasSubstr("overload value"));
  EXPECT_EQ(run_accelcal({"certificate", "list", "--db", db, "--json"}).out.find("ACC-"),
            std::string::npos);
}

// Before: --date 2300-01-01 was stored as 1715-06-13 and a time_utc of 9999-12-31 as 1816-03-30
// (a signed 64-bit count of nanoseconds wrapping around).
TEST(CliImplausible, DatesBeyondTheStoresYearsAreRefused) {
  const std::string db = temp_path("dates.db");
  const std::string file = source_path("examples/long-form/sn1042.csv");
  const auto late = run_accelcal({"db", "import", file, "--db", db, "--date", "2300-01-01"});
  EXPECT_EQ(late.status, 2);
  EXPECT_THAT(late.err, HasSubstr("--date '2300-01-01' is not a date"));
  EXPECT_THAT(late.err, HasSubstr("dates from 1900-01-01 to 2199-12-31"));
  std::string text = read_file(file);
  replace_all(text, "unit,run,angle_deg,output_V,temperature_C",
              "unit,run,angle_deg,output_V,temperature_C,time_utc");
  std::string timed;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    timed += line;
    if (line.rfind("SN1042,", 0) == 0) timed += ",9999-12-31T00:00:00Z";
    timed += "\n";
  }
  const std::string far = temp_path("far-future.csv");
  std::ofstream(far) << timed;
  const auto stored = run_accelcal({"db", "import", far, "--db", db});
  EXPECT_EQ(stored.status, 2);
  EXPECT_THAT(stored.err, HasSubstr("time_utc '9999-12-31T00:00:00Z' is not a time in UTC"));
  EXPECT_THAT(stored.err, HasSubstr("dates from 1900-01-01 to 2199-12-31"));
}

// examples/long-form/sn1042.csv with a time_utc column: a second apart from 09:00:00, each row's
// time given by `time_of(row)`.
std::string sn1042_timed(const std::string& name, const std::function<std::string(int)>& time_of) {
  std::istringstream in(read_file(source_path("examples/long-form/sn1042.csv")));
  std::string out;
  int row = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("unit,", 0) == 0) line += ",time_utc";
    if (line.rfind("SN1042,", 0) == 0) line += "," + time_of(row++);
    out += line + "\n";
  }
  const std::string file = temp_path(name);
  std::ofstream(file) << out;
  return file;
}

std::string at_second(int s) {
  return fmt::format("2026-03-01T09:{:02d}:{:02d}Z", s / 60, s % 60);
}

// Before: a run whose station clock moved back between interruption and resume was certified as
// "calibrated 2023-01-01 to 2024-03-01". Times that go backwards, or lie in the future, are
// refused until the deviation is stated, and the certificate then states it.
TEST(CliImplausible, ReadingsWhoseClockMovedAreCertifiedOnlyWithTheDeviation) {
  const std::string plan = source_path("examples/station/campaign-001.toml");
  const std::string backwards = sn1042_timed("clock-back.csv", [](int row) {
    return row < 20 ? at_second(600 + row) : at_second(row);  // set back by ten minutes
  });
  // Three weeks ahead of the time the test runs (and of any certificate it issues).
  const std::string day = utc::date(std::chrono::system_clock::now() + std::chrono::days(21));
  const std::string ahead = sn1042_timed(
      "clock-ahead.csv", [&](int row) { return fmt::format("{}T00:00:{:02d}Z", day, row); });
  int k = 0;
  for (const auto& [file, why] :
       {std::pair<std::string, std::string>{backwards, "the readings' times go backwards at step"},
        {ahead, "after the time of issue"}}) {
    const std::string db = temp_path("clock-" + std::to_string(k++) + ".db");
    ASSERT_EQ(run_accelcal({"db", "import", file, "--db", db, "--plan", plan}).status, 0);
    const auto shown = json_of(run_accelcal({"db", "show", "--run", "1", "--db", db, "--json"}));
    bool recorded = false;
    for (const auto& e : shown["events"]) {
      recorded = recorded || (e["kind"] == "clock_jump" &&
                              e["message"].get<std::string>().find(why) != std::string::npos);
    }
    EXPECT_TRUE(recorded) << "the import records the clock's jump as an event: " << shown["events"];
    const auto refused =
        run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--json"});
    EXPECT_EQ(refused.status, 2) << refused.out;
    EXPECT_THAT(refused.err, HasSubstr(why));
    EXPECT_THAT(refused.err, HasSubstr("--clock-deviation"));
    const std::string page = temp_path("clock-" + std::to_string(k) + ".html");
    const auto issued =
        run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--html",
                      page, "--clock-deviation", "station clock checked against the log"});
    ASSERT_EQ(issued.status, 0) << issued.err;
    EXPECT_THAT(read_file(page), HasSubstr("station clock checked against the log"));
    EXPECT_THAT(read_file(page), HasSubstr(why));
  }
}

// Waits (at most 30 s) until run 1 in `db` has readings.
void wait_for_readings(const std::string& db) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    const auto r = run_accelcal({"db", "show", "--run", "1", "--db", db, "--json"});
    if (r.status == 0 && json_of(r)["readings"].get<int>() > 0) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// Before: a run interrupted on a station whose clock read 2024-03-01 and resumed after the clock
// was set back to 2023-01-01 stored its readings with no word of it, `report` showed nothing,
// and the certificate stated calibration dates a year apart. Now the resume records the jump as
// an event, the report shows it and the certificate waits for the deviation.
TEST(CliImplausible, AClockSetBackBetweenInterruptionAndResumeIsAnEvent) {
  const std::string db = temp_path("clock-resume.db");
  std::filesystem::remove(db);
  SimStation first("001", "clock-first", {},
                   {{"[simulator]\n", "[simulator]\ndate = 2024-03-01T09:00:00Z\n"}});
  ASSERT_TRUE(first.server);
  {
    Background run({"run", source_path("examples/station/campaign-001.toml"), "--station",
                    first.station_file, "--db", db},
                   temp_path("clock-resume-run.log"));
    wait_for_readings(db);
    ::kill(run.pid(), SIGINT);
    ASSERT_NE(run.wait(20.0), -1) << "the run did not stop on SIGINT";
  }
  SimStation second("001", "clock-second", {},
                    {{"[simulator]\n", "[simulator]\ndate = 2023-01-01T09:00:00Z\n"}});
  ASSERT_TRUE(second.server);
  const auto resumed = run_accelcal({"run", "--resume", "1", "--db", db, "--station",
                                     second.station_file, "--station-changed", "--json"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const auto shown = json_of(run_accelcal({"db", "show", "--run", "1", "--db", db, "--json"}));
  std::string jump;
  for (const auto& e : shown["events"]) {
    if (e["kind"] == "clock_jump") jump = e["message"];
  }
  EXPECT_THAT(jump, HasSubstr("the readings' times go backwards at step"));
  EXPECT_THAT(jump, HasSubstr("between the interruption and the resume"));
  const std::string page = temp_path("clock-resume-report.html");
  std::filesystem::remove(page);
  const auto report = run_accelcal({"report", "--run", "1", "--db", db, "--html", page});
  ASSERT_EQ(report.status, 0) << report.err;
  EXPECT_THAT(read_file(page), HasSubstr("Station clock"));
  EXPECT_THAT(read_file(page), HasSubstr("between the interruption and the resume"));
  const auto refused =
      run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--json"});
  EXPECT_EQ(refused.status, 2) << refused.out;
  EXPECT_THAT(refused.err, HasSubstr("--clock-deviation"));
}

}  // namespace
}  // namespace accelcal::testing
