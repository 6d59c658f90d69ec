#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "accelcal/core/error.hpp"
#include "accelcal/store/store.hpp"
#include "scratch.hpp"

namespace accelcal::store {
namespace {

std::string fresh(const std::string& name) {
  const std::string p = testing::scratch_path(name);
  for (const char* suffix : {"", "-wal", "-shm"}) std::remove((p + suffix).c_str());
  return p;
}

RunRecord a_run() {
  RunRecord r;
  r.unit = "001";
  r.station = "simulated";
  r.plan_file = "plan.toml";
  r.plan_text = "title = 'x'";
  r.station_text = "title = 'y'";
  r.planned_readings = 40;
  return r;
}

std::vector<Reading> position(long step, int samples) {
  std::vector<Reading> out;
  for (int k = 0; k < samples; ++k) {
    const double angle = 90.0 * static_cast<double>(step % 4);
    out.push_back(Reading{step, 1, angle, "forward", "oa", k, 0.1 + 1e-7 * k, angle, {}, ""});
  }
  return out;
}

TEST(Store, RunsAndReadingsRoundTrip) {
  const std::string path = fresh("round.db");
  long id = 0;
  {
    Store s(path);
    EXPECT_EQ(s.schema_version(), kSchemaVersion);
    id = s.create_run(a_run());
    s.add_readings(id, position(0, 10));
    s.add_readings(id, position(1, 10));
    s.add_event(id, "fault", "DMM: timeout");
    s.set_status(id, RunStatus::interrupted, "DMM: timeout after 2 retries");
    s.save_result(id, "fit", "{\"k1\": 1}");
  }
  Store s(path);  // reopened: everything committed is there
  const auto r = s.run(id);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, RunStatus::interrupted);
  EXPECT_EQ(r->reason, "DMM: timeout after 2 retries");
  EXPECT_EQ(r->plan_text, "title = 'x'");
  EXPECT_EQ(s.readings_count(id), 20);
  EXPECT_EQ(s.next_step(id), 2);      // steps 0 and 1 stored
  EXPECT_EQ(s.next_step(id + 1), 0);  // a run without readings starts at step 0
  const auto readings = s.readings(id);
  EXPECT_DOUBLE_EQ(readings[13].output_V, 0.1 + 3e-7);
  EXPECT_EQ(readings[13].step, 1);
  EXPECT_EQ(s.events(id).size(), 1u);
  EXPECT_EQ(*s.result(id, "fit"), "{\"k1\": 1}");
  EXPECT_FALSE(s.run(id + 1));
  EXPECT_EQ(s.integrity_check(), "ok");
}

// A reading cannot be stored twice: the second commit of a position fails as a whole and the
// first stays as it was.
TEST(Store, NoReadingTwice) {
  Store s(fresh("twice.db"));
  const long id = s.create_run(a_run());
  s.add_readings(id, position(0, 5));
  auto again = position(0, 5);
  again[4].sample = 7;  // one new sample among four repeated ones
  EXPECT_THROW(s.add_readings(id, again), Error);
  EXPECT_EQ(s.readings_count(id), 5);
}

TEST(Store, RefusesWhatIsNotOurs) {
  const std::string junk = fresh("junk.db");
  std::ofstream(junk) << "this is not a database, it is a text file long enough to matter\n";
  try {
    Store s(junk);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("junk.db"), std::string::npos) << e.what();
  }
  // A database a later accelcal wrote (schema version 99) is refused, not misread.
  const std::string newer = fresh("newer.db");
  { Store created(newer); }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(newer.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "UPDATE meta SET value = '99' WHERE key = 'schema_version'", nullptr,
                         nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  try {
    Store s(newer);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("schema version 99, newer than this program's " +
                                         std::to_string(kSchemaVersion)),
              std::string::npos)
        << e.what();
  }
}

// A database written by the first schema is migrated on open, its runs and readings intact and
// the new tables filled from them.
TEST(Store, MigratesFromSchemaOne) {
  const std::string path = fresh("v1.db");
  create_database_at_version(path, 1);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "INSERT INTO runs (unit, station, plan_file, plan_text, station_text, "
                         "planned_readings, status, started_utc) VALUES ('SN7', 'st', 'p.toml', "
                         "'plan text', 'station text', 2, 'complete', '2026-01-01T00:00:00Z');"
                         "INSERT INTO readings (run_id, step, repeat, angle_deg, direction, "
                         "mounting, sample, output_V, time_utc) VALUES (1, 0, 1, 90, 'forward', "
                         "'oa', 0, 0.1, 't'), (1, 0, 1, 90, 'forward', 'oa', 1, 0.2, 't');",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  Store s(path);
  EXPECT_EQ(s.schema_version(), kSchemaVersion);
  EXPECT_EQ(s.units(), std::vector<std::string>{"SN7"});
  EXPECT_EQ(s.readings_count(1), 2);
  EXPECT_EQ(s.run(1)->plan_text, "plan text");
  EXPECT_EQ(s.integrity_check(), "ok");
  // New runs of the same unit and plan refer to the same rows.
  RunRecord r = a_run();
  r.unit = "SN7";
  s.create_run(r);
  EXPECT_EQ(s.units().size(), 1u);
  s.record_instrument(2, "dmm", "HEWLETT-PACKARD,34401A,0,11-5-2");
  ASSERT_EQ(s.instruments(2).size(), 1u);
  EXPECT_EQ(s.instruments(2)[0].first, "dmm");
}

// kill -9 in the middle of writing: after reopening, the database is intact and holds whole
// positions only (each position's samples commit together). Bounded: the writer is killed
// after 300 ms and the test waits for it.
TEST(Store, SurvivesKillNineDuringWrites) {
  const std::string path = fresh("kill.db");
  long id = 0;
  {
    Store s(path);
    id = s.create_run(a_run());
  }
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    Store s(path);
    for (long step = 0; step < 1000000; ++step) s.add_readings(id, position(step, 10));
    ::_exit(0);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  Store s(path);
  EXPECT_EQ(s.integrity_check(), "ok");
  const long n = s.readings_count(id);
  EXPECT_GT(n, 0);
  EXPECT_EQ(n % 10, 0) << "a position was stored in part";
  const auto readings = s.readings(id);
  EXPECT_EQ(readings.back().step + 1, n / 10);  // and in order, none missing
}

}  // namespace
}  // namespace accelcal::store
