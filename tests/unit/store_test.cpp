#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <algorithm>
#include <chrono>

#include <fstream>
#include <optional>
#include <set>
#include <thread>

#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/store/store.hpp"
#include "postgresql_db.hpp"
#include "scratch.hpp"

namespace accelcal::store {
namespace {

void sqlite_exec(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err);
  const std::string why = err != nullptr ? err : "";
  sqlite3_free(err);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK) << why;
}

// Every test of the store runs on both back ends: an SQLite file and a database on a real
// PostgreSQL server.
class StoreTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (postgresql()) ACCELCAL_NEED_POSTGRESQL();
  }
  bool postgresql() const { return GetParam() == "postgresql"; }

  // A new, empty database.
  std::string fresh(const std::string& name) const {
    if (postgresql()) return testing::fresh_postgresql_database(name);
    const std::string p = testing::scratch_path(name);
    for (const char* suffix : {"", "-wal", "-shm"}) std::remove((p + suffix).c_str());
    return p;
  }

  // Whether the database refuses `sql` sent behind the store's back.
  bool refuses(const std::string& location, const std::string& sql) const {
    if (postgresql()) {
      try {
        testing::postgresql_exec(location, sql);
      } catch (const std::exception&) {
        return true;
      }
      return false;
    }
    sqlite3* db = nullptr;
    if (sqlite3_open(location.c_str(), &db) != SQLITE_OK) return false;
    const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
    sqlite3_close(db);
    return rc != SQLITE_OK;
  }

  // SQL on the database behind the store's back.
  void exec(const std::string& location, const std::string& sql) const {
    if (postgresql()) {
      testing::postgresql_exec(location, sql);
    } else {
      sqlite_exec(location, sql);
    }
  }
};

INSTANTIATE_TEST_SUITE_P(Backends, StoreTest, ::testing::Values("sqlite", "postgresql"),
                         [](const auto& p) { return p.param; });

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
    out.push_back(Reading{step,
                          1,
                          angle,
                          model::Direction::forward,
                          model::Mounting::output_axis_along_head,
                          k,
                          0.1 + 1e-7 * k,
                          angle,
                          {},
                          "",
                          1.0,
                          10.0});
  }
  return out;
}

TEST_P(StoreTest, RunsAndReadingsRoundTrip) {
  const std::string path = fresh("round.db");
  long id = 0;
  {
    Store s(path);
    EXPECT_EQ(s.schema_version(), kSchemaVersion);
    EXPECT_EQ(s.backend(), GetParam());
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
  // Exactly the value written, to the last bit, on both back ends.
  EXPECT_EQ(readings[13].output_V, 0.1 + 1e-7 * 3);
  EXPECT_EQ(readings[13].step, 1);
  EXPECT_EQ(readings[13].head_deg, 90.0);
  EXPECT_FALSE(readings[13].temperature_C);
  EXPECT_EQ(readings[13].range_V, 1.0);  // the DMM's settings as read back (schema 3)
  EXPECT_EQ(readings[13].nplc, 10.0);
  EXPECT_EQ(s.events(id).size(), 1u);
  EXPECT_EQ(*s.result(id, "fit"), "{\"k1\": 1}");
  EXPECT_FALSE(s.run(id + 1));
  EXPECT_EQ(s.integrity_check(), "ok");
}

// A reading's direction and mounting are types (issue 46): stored as their codes, read back as
// the same values, and a code no run writes is a damaged record, named by run, step and sample.
TEST_P(StoreTest, DirectionAndMountingRoundTripAndRefuseDamage) {
  const std::string path = fresh("codes.db");
  Store s(path);
  const long id = s.create_run(a_run());
  std::vector<Reading> p = position(0, 2);
  p[1].direction = model::Direction::reverse;
  p[1].mounting = model::Mounting::pendulous_axis_along_head;
  s.add_readings(id, p);
  const auto back = s.readings(id);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].direction, model::Direction::forward);
  EXPECT_EQ(back[0].mounting, model::Mounting::output_axis_along_head);
  EXPECT_EQ(back[1].direction, model::Direction::reverse);
  EXPECT_EQ(back[1].mounting, model::Mounting::pendulous_axis_along_head);
  exec(path, "UPDATE readings SET direction = 'sideways' WHERE sample = 1");
  try {
    (void)s.readings(id);
    ADD_FAILURE() << "a damaged direction was read";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("run " + std::to_string(id) +
                                               " step 0 sample 1: the stored direction "
                                               "'sideways' is not forward or reverse"));
  }
}

// A viewer's connection (accelcal serve): it reads what a station writes meanwhile and cannot
// write itself, on both back ends.
TEST_P(StoreTest, ReadOnlyAccessReadsButNeverWrites) {
  const std::string path = fresh("viewer.db");
  Store station(path);
  const long id = station.create_run(a_run());
  station.add_readings(id, position(0, 10));
  Store viewer(path, Access::read_only);
  EXPECT_EQ(viewer.readings_count(id), 10);
  station.add_readings(id, position(1, 10));  // committed while the viewer is open
  EXPECT_EQ(viewer.readings_count(id), 20);
  EXPECT_THROW(viewer.add_event(id, "note", "from a viewer"), Error);
  EXPECT_THROW(viewer.create_run(a_run()), Error);
  EXPECT_EQ(station.events(id).size(), 0u);
  EXPECT_EQ(station.runs().size(), 1u);
}

// A reading of exactly -0 (a DMM prints -0.000000E+00 at a null): SQLite gives it back as 0, the
// same number, and its checksum must still hold (it did not: the hash took the sign bit). The
// angle and the head's reading of -0 too.
TEST_P(StoreTest, NegativeZeroReadsBackAndVerifies) {
  const std::string path = fresh("negzero.db");
  Store s(path);
  const long id = s.create_run(a_run());
  std::vector<Reading> p = position(0, 2);
  p[0].output_V = -0.0;
  p[1].head_deg = -0.0;
  p[1].temperature_C = -0.0;
  s.add_readings(id, p);
  const auto readings = s.readings(id);  // verifies every checksum
  ASSERT_EQ(readings.size(), 2u);
  EXPECT_EQ(readings[0].output_V, 0.0);
  EXPECT_EQ(readings[1].head_deg, 0.0);
  EXPECT_EQ(s.integrity_check(), "ok");
}

// Certificates (issue 18): numbered by a counter that only goes up, an amendment naming the one
// it replaces, and never changed or deleted once stored, even behind the store's back.
TEST_P(StoreTest, CertificatesAreNumberedOnceAndNeverChanged) {
  const std::string path = fresh("certificates.db");
  Store s(path);
  const long run = s.create_run(a_run());
  const long other = s.create_run(a_run());
  auto number = [](long n) { return "ACC-2026-" + std::to_string(1000 + n).substr(1); };
  Certificate c;
  c.counter = "lab/2026";
  c.run_id = run;
  c.document = "{\"k1\": 1}";
  c.sha256 = std::string(64, 'a');
  const Certificate first = s.issue_certificate(c, number);
  EXPECT_EQ(first.number, "ACC-2026-001");
  EXPECT_EQ(first.sequence, 1);
  EXPECT_FALSE(first.issued_utc.empty());
  c.replaces = first.number;
  const Certificate amended = s.issue_certificate(c, number);
  EXPECT_EQ(amended.number, "ACC-2026-002");
  EXPECT_EQ(s.certificate("ACC-2026-002")->replaces, "ACC-2026-001");
  EXPECT_EQ(s.replacement_of("ACC-2026-001")->number, "ACC-2026-002");
  EXPECT_FALSE(s.replacement_of("ACC-2026-002"));  // the one in force
  // Another counter (next year's) starts at 1; a replaced number must be this run's own.
  Certificate next_year = c;
  next_year.counter = "lab/2027";
  next_year.replaces.clear();
  EXPECT_EQ(
      s.issue_certificate(next_year, [](long n) { return "ACC-2027-" + std::to_string(n); }).number,
      "ACC-2027-1");
  Certificate wrong_run = c;
  wrong_run.run_id = other;
  EXPECT_THROW(s.issue_certificate(wrong_run, number), Error);
  Certificate unknown = c;
  unknown.replaces = "ACC-1999-001";
  EXPECT_THROW(s.issue_certificate(unknown, number), Error);
  // A pattern that gives a number issued before: refused, nothing stored.
  c.replaces.clear();
  EXPECT_THROW(s.issue_certificate(c, [](long) { return std::string("ACC-2026-001"); }), Error);
  EXPECT_EQ(s.certificates().size(), 3u);
  // The database itself refuses to change or delete an issued certificate.
  EXPECT_TRUE(refuses(path, "UPDATE certificates SET document = 'x'"));
  EXPECT_TRUE(refuses(path, "DELETE FROM certificates"));
  EXPECT_FALSE(refuses(path, "SELECT COUNT(*) FROM certificates"));  // the check can tell
  EXPECT_EQ(s.certificate("ACC-2026-001")->document, "{\"k1\": 1}");
}

// The audit trail (schema 9): runs, certificates and user changes each leave an entry sealed
// with the one before; two writers at once make one chain numbered 1..N; the database refuses
// to change or delete an entry or a user; an entry changed or taken out behind the store's
// back (its refusing trigger dropped first, as someone with the database's own tools could)
// is named by check_audit_chain.
TEST_P(StoreTest, AuditTrailIsOneChainThatOnlyGrows) {
  const std::string path = fresh("audit.db");
  Store s(path);
  EXPECT_TRUE(s.audit_trail().empty());
  const long run = s.create_run(a_run());
  s.set_status(run, RunStatus::complete, "");
  User u{"wang.li", "Wang Li", {Role::technician, Role::approver}, "hash", true, utc_now()};
  s.save_user(u, true, "user.add", "");
  EXPECT_THROW(s.save_user(u, true, "user.add", ""), Error);  // a name once
  s.set_actor("wang.li");
  u.active = false;
  s.save_user(u, false, "user.disable", "");
  EXPECT_FALSE(s.user("wang.li")->active);
  EXPECT_EQ(s.user("wang.li")->roles, (std::vector<Role>{Role::technician, Role::approver}));
  {
    Store other(path);
    std::thread a([&] {
      for (int i = 0; i < 20; ++i) s.audit("test.a", "object a");
    });
    std::thread b([&] {
      for (int i = 0; i < 20; ++i) other.audit("test.b", "object b");
    });
    a.join();
    b.join();
  }
  const auto trail = s.audit_trail();
  ASSERT_EQ(trail.size(), 44u);
  EXPECT_EQ(trail[0].action, "run.start");
  EXPECT_EQ(trail[0].object, "run " + std::to_string(run));
  EXPECT_EQ(trail[1].action, "run.complete");
  EXPECT_EQ(trail[2].action, "user.add");
  EXPECT_EQ(trail[3].user, "wang.li");
  EXPECT_EQ(trail.back().id, 44);
  EXPECT_TRUE(check_audit_chain(trail).ok);
  EXPECT_EQ(check_audit_chain(trail).entries, 44);
  EXPECT_TRUE(refuses(path, "UPDATE audit SET detail = 'x' WHERE id = 3"));
  EXPECT_TRUE(refuses(path, "DELETE FROM audit WHERE id = 44"));
  EXPECT_TRUE(refuses(path, "DELETE FROM users"));
  EXPECT_EQ(s.audit_trail().size(), 44u);
  // A withdrawal: once, with a reason, for a certificate in force; never changed afterwards.
  Certificate c;
  c.counter = "lab/2026";
  c.run_id = run;
  c.document = "{}";
  c.sha256 = std::string(64, 'b');
  const Certificate issued =
      s.issue_certificate(c, [](long n) { return "W-" + std::to_string(n); });
  EXPECT_THROW(s.withdraw_certificate(issued.number, " "), Error);
  EXPECT_THROW(s.withdraw_certificate("W-99", "typo"), Error);
  EXPECT_EQ(s.withdraw_certificate(issued.number, "wrong unit").reason, "wrong unit");
  EXPECT_THROW(s.withdraw_certificate(issued.number, "again"), Error);
  EXPECT_EQ(s.withdrawal_of(issued.number)->user, "wang.li");
  EXPECT_FALSE(s.withdrawal_of("W-99"));
  EXPECT_TRUE(refuses(path, "UPDATE withdrawals SET reason = 'x'"));
  EXPECT_TRUE(refuses(path, "DELETE FROM withdrawals"));
  ASSERT_EQ(s.audit_trail().size(), 46u);
  EXPECT_EQ(s.audit_trail().back().action, "certificate.withdraw");

  exec(path, postgresql() ? "DROP TRIGGER audit_refused ON audit" : "DROP TRIGGER audit_refused");
  exec(path, "UPDATE audit SET detail = 'nothing happened' WHERE id = 3");
  AuditCheck changed = check_audit_chain(s.audit_trail());
  EXPECT_FALSE(changed.ok);
  EXPECT_EQ(changed.entries, 3);  // read up to the first that breaks the chain
  EXPECT_EQ(changed.first_bad_id, 3);
  EXPECT_NE(changed.problem.find("changed after it was written"), std::string::npos);
  if (!postgresql()) exec(path, "DROP TRIGGER audit_refused_delete");
  exec(path, "DELETE FROM audit WHERE id <= 3");  // the changed one and those before it
  const AuditCheck removed = check_audit_chain(s.audit_trail());
  EXPECT_FALSE(removed.ok);
  EXPECT_EQ(removed.first_bad_id, 4);
  EXPECT_NE(removed.problem.find("taken out"), std::string::npos) << removed.problem;
}

// Two stations issuing at once (two connections, 2 x 20 certificates of one lab): every value
// of the counter once, 1 to 40, and no number twice.
TEST_P(StoreTest, CertificatesIssuedAtOnceGetConsecutiveNumbers) {
  const std::string location = fresh("issue-at-once.db");
  long run = 0;
  {
    Store s(location);
    run = s.create_run(a_run());
  }
  std::vector<std::string> failures(2);
  auto issuer = [&](int k) {
    try {
      Store s(location);
      for (int i = 0; i < 20; ++i) {
        Certificate c;
        c.counter = "lab";
        c.run_id = run;
        c.document = "station " + std::to_string(k);
        c.sha256 = "x";
        s.issue_certificate(c, [](long n) { return "N" + std::to_string(n); });
      }
    } catch (const std::exception& e) {
      failures[k] = e.what();
    }
  };
  std::thread a(issuer, 0);
  std::thread b(issuer, 1);
  a.join();
  b.join();
  ASSERT_EQ(failures[0], "");
  ASSERT_EQ(failures[1], "");
  Store s(location);
  std::set<long> sequences;
  std::set<std::string> numbers;
  for (const auto& c : s.certificates()) {
    sequences.insert(c.sequence);
    numbers.insert(c.number);
  }
  ASSERT_EQ(sequences.size(), 40u);
  EXPECT_EQ(*sequences.begin(), 1);
  EXPECT_EQ(*sequences.rbegin(), 40);
  EXPECT_EQ(numbers.size(), 40u);
}

// Leases: a live holder keeps its lease from another program; one without a heartbeat for
// kLeaseTimeout_s, or whose PID is gone on this host, loses it, and then the old holder's next
// renewal fails; a running run without a live holder reads as interrupted.
TEST_P(StoreTest, LeasesHaveOneLiveHolder) {
  const std::string path = fresh("leases.db");
  Store a(path);
  Store b(path);
  const long id = a.create_run(a_run());
  a.acquire_lease("run:" + std::to_string(id), id);
  try {
    b.acquire_lease("run:" + std::to_string(id), id);
    ADD_FAILURE() << "taken from a live holder";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("run 1 is in use by another accelcal run (PID " +
                                         std::to_string(::getpid())),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(b.run(id)->status, RunStatus::running);
  // Two minutes without a heartbeat.
  exec(path, "UPDATE leases SET heartbeat_utc = '2026-01-01T00:00:00.000Z'");
  EXPECT_EQ(b.run(id)->status, RunStatus::interrupted);
  EXPECT_NE(b.run(id)->reason.find("the process that ran it is gone"), std::string::npos);
  b.acquire_lease("run:" + std::to_string(id), id);
  std::this_thread::sleep_for(std::chrono::milliseconds(2100));  // past renewal's rate limit
  EXPECT_THROW(a.renew_leases(), Error);
  b.renew_leases();
  EXPECT_EQ(b.run(id)->status, RunStatus::running);
  // A holder on this host whose PID has ended: stale at once.
  exec(path, "UPDATE leases SET pid = 2147483000");
  Store c(path);
  c.acquire_lease("run:" + std::to_string(id), id);
  c.release_leases();
  EXPECT_TRUE(c.leases().empty());
}

// A reading cannot be stored twice: the second commit of a position fails as a whole and the
// first stays as it was.
TEST_P(StoreTest, NoReadingTwice) {
  Store s(fresh("twice.db"));
  const long id = s.create_run(a_run());
  s.add_readings(id, position(0, 5));
  auto again = position(0, 5);
  again[4].sample = 7;  // one new sample among four repeated ones
  EXPECT_THROW(s.add_readings(id, again), Error);
  EXPECT_EQ(s.readings_count(id), 5);
}

// SQLite: a file that is not a database is refused by name.
TEST_P(StoreTest, RefusesWhatIsNotOurs) {
  if (postgresql()) {
    // A server that is not there: the message names it, without the password.
    try {
      Store s("postgresql://accelcal:secret@127.0.0.1:1/none?connect_timeout=5");
      FAIL();
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("postgresql://accelcal@127.0.0.1:1/none"), std::string::npos) << what;
      EXPECT_EQ(what.find("secret"), std::string::npos) << what;
    }
  } else {
    const std::string junk = fresh("junk.db");
    std::ofstream(junk) << "this is not a database, it is a text file long enough to matter\n";
    try {
      Store s(junk);
      FAIL();
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("junk.db"), std::string::npos) << e.what();
    }
  }
  // A database a later accelcal wrote (schema version 99) is refused, not misread.
  const std::string newer = fresh("newer.db");
  { Store created(newer); }
  exec(newer, "UPDATE meta SET value = '99' WHERE key = 'schema_version'");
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

// A viewer opened on `path` while `writer` works on it: it opens, at the current version, within
// the 10 s the store waits for a writer (sqlite_backend.cpp, check_version_read_only).
void expect_viewer_waits_for(const std::string& path, std::thread& writer) {
  const auto start = std::chrono::steady_clock::now();
  std::optional<Store> viewer;
  EXPECT_NO_THROW(viewer.emplace(path, Access::read_only));
  writer.join();
  if (viewer) {
    EXPECT_EQ(viewer->schema_version(), kSchemaVersion);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

// A viewer (accelcal serve) that opens a new database while the station's run is still migrating
// it saw a version on the way (3 of 4) and refused it as read-only (the web-view test failed so
// under the sanitizers): it waits for the writer while the files change. A database left at an
// old version for longer than that is refused at once.
TEST_P(StoreTest, ViewerWaitsForADatabaseBeingMigrated) {
  if (postgresql()) GTEST_SKIP() << "the wait reads the files' times: SQLite's";
  const std::string path = fresh("migrating.db");
  create_database_at_version(path, kSchemaVersion - 1);
  std::thread writer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    Store migrated(path);  // opened writable: migrates to the current version
  });
  expect_viewer_waits_for(path, writer);
  // Old and unchanged: refused without waiting.
  const std::string old = fresh("old.db");
  create_database_at_version(old, kSchemaVersion - 1);
  const timespec long_ago[2] = {{1000000000, 0}, {1000000000, 0}};
  ASSERT_EQ(::utimensat(AT_FDCWD, old.c_str(), long_ago, 0), 0);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(Store(old, Access::read_only), Error);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2));
}

// The same viewer opening the file while the run that creates it holds it locked: it read the
// file as it stood, for good (no meta table: "is this an accelcal database?", the web-view test
// under the sanitizers again). It waits for the lock and then for the schema.
TEST_P(StoreTest, ViewerWaitsForADatabaseBeingCreated) {
  if (postgresql()) GTEST_SKIP() << "SQLite's file locks";
  const std::string path = fresh("creating.db");
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK);
  std::thread writer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    sqlite3_exec(raw, "COMMIT", nullptr, nullptr, nullptr);
    sqlite3_close(raw);
    Store created(path);  // the run's own open: the schema made
  });
  expect_viewer_waits_for(path, writer);
}

// A database written by the first schema is migrated on open, its runs and readings intact and
// the new tables filled from them.
TEST_P(StoreTest, MigratesFromSchemaOne) {
  const std::string path = fresh("v1.db");
  create_database_at_version(path, 1);
  exec(path,
       "INSERT INTO runs (unit, station, plan_file, plan_text, station_text, "
       "planned_readings, status, started_utc) VALUES ('SN7', 'st', 'p.toml', "
       "'plan text', 'station text', 2, 'complete', '2026-01-01T00:00:00Z');"
       "INSERT INTO readings (run_id, step, repeat, angle_deg, direction, "
       "mounting, sample, output_V, time_utc) VALUES (1, 0, 1, 90, 'forward', "
       "'oa', 0, 0.1, 't'), (1, 0, 1, 90, 'forward', 'oa', 1, 0.2, 't');"
       "INSERT INTO results (run_id, kind, json) VALUES (1, 'fit', '{\"k1\": 1}');");
  Store s(path);
  EXPECT_EQ(s.schema_version(), kSchemaVersion);
  // Schema 7 computed the checksums of what was stored before it, on both back ends alike.
  EXPECT_EQ(s.run(1)->plan_sha256, file::sha256_hex("plan text"));
  EXPECT_EQ(s.run(1)->station_sha256, file::sha256_hex("station text"));
  EXPECT_EQ(s.result(1, "fit"), std::optional<std::string>("{\"k1\": 1}"));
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

// Schema 8: a certificate stored before it gets the checksum of its document in the migration
// (through the table's lock, which holds again afterwards), on both back ends alike.
TEST_P(StoreTest, MigratesCertificatesToTheirDocumentChecksum) {
  const std::string path = fresh("v7.db");
  create_database_at_version(path, 7);
  exec(path,
       "INSERT INTO runs (unit, station, plan_file, plan_text, station_text, "
       "planned_readings, status, started_utc, plan_sha256, station_sha256) VALUES ('SN7', 'st', "
       "'p.toml', 'plan text', 'station text', 2, 'complete', '2026-01-01T00:00:00Z', '" +
           file::sha256_hex("plan text") + "', '" + file::sha256_hex("station text") +
           "');"
           "INSERT INTO certificates (number, counter, sequence_number, run_id, issued_utc, "
           "document, sha256) VALUES ('C-1', 'lab', 1, 1, '2026-01-02T00:00:00Z', "
           "'{\"number\": \"C-1\"}', 'page');");
  Store s(path);
  EXPECT_EQ(s.schema_version(), kSchemaVersion);
  ASSERT_EQ(s.certificates().size(), 1u);
  EXPECT_EQ(s.certificates()[0].document_sha256, file::sha256_hex("{\"number\": \"C-1\"}"));
  EXPECT_TRUE(refuses(path, "UPDATE certificates SET document = 'x'"));
}

// kill -9 in the middle of writing: after reopening, the database is intact and holds whole
// positions only (each position's samples commit together). Bounded: the writer is killed
// after 300 ms and the test waits for it.
TEST_P(StoreTest, SurvivesKillNineDuringWrites) {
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

// A long position (7000 samples: more than one statement's 65535 parameters on PostgreSQL)
// commits whole, in order.
TEST_P(StoreTest, LongPositionCommitsWhole) {
  Store s(fresh("long.db"));
  const long id = s.create_run(a_run());
  s.add_readings(id, position(0, 7000));
  const auto readings = s.readings(id);
  ASSERT_EQ(readings.size(), 7000u);
  EXPECT_EQ(readings.back().sample, 6999);
  EXPECT_EQ(readings.back().output_V, 0.1 + 1e-7 * 6999);
  EXPECT_EQ(s.integrity_check(), "ok");
}

// Two stations writing runs at the same time, each through its own connection, starting on a
// new database that both open (and so both would migrate) at once: every reading of each run
// is there, once; the unit they share is one row; nothing is mixed between the runs. Bounded:
// 2 × 60 positions of 10 samples.
TEST_P(StoreTest, TwoStationsWriteAtOnce) {
  const std::string location = fresh("shared.db");
  constexpr long kPositions = 60;
  std::vector<long> ids(2, 0);
  std::vector<std::string> failures(2);
  auto station = [&](int k) {
    try {
      Store s(location);
      RunRecord r = a_run();
      r.unit = "SN-shared";
      r.station = "station " + std::to_string(k);
      r.station_text = "title = 'station " + std::to_string(k) + "'";
      r.planned_readings = kPositions * 10;
      ids[k] = s.create_run(r);
      s.record_instrument(ids[k], "dmm", "station " + std::to_string(k));
      for (long step = 0; step < kPositions; ++step) {
        auto p = position(step, 10);
        for (auto& reading : p) reading.output_V += k;  // whose reading it is
        s.add_readings(ids[k], p);
        s.add_event(ids[k], "position", std::to_string(step));
      }
      s.set_status(ids[k], RunStatus::complete, "");
    } catch (const std::exception& e) {
      failures[k] = e.what();
    }
  };
  std::thread a(station, 0);
  std::thread b(station, 1);
  a.join();
  b.join();
  ASSERT_EQ(failures[0], "");
  ASSERT_EQ(failures[1], "");
  Store s(location);
  EXPECT_NE(ids[0], ids[1]);
  EXPECT_EQ(s.units(), std::vector<std::string>{"SN-shared"});
  for (int k = 0; k < 2; ++k) {
    const auto readings = s.readings(ids[k]);
    ASSERT_EQ(readings.size(), static_cast<std::size_t>(kPositions * 10));
    EXPECT_TRUE(std::all_of(readings.begin(), readings.end(), [&](const Reading& r) {
      return r.output_V >= k && r.output_V < k + 1;
    }));
    EXPECT_EQ(s.events(ids[k]).size(), static_cast<std::size_t>(kPositions));
    EXPECT_EQ(s.events(ids[k]).back().message, std::to_string(kPositions - 1));
    EXPECT_EQ(s.run(ids[k])->status, RunStatus::complete);
    EXPECT_EQ(s.instruments(ids[k]).at(0).second, "station " + std::to_string(k));
  }
  EXPECT_EQ(s.integrity_check(), "ok");
}

// The store's integrity check finds what it looks for (a check that cannot fail is none).
// (On SQLite it is SQLite's own PRAGMA integrity_check.)
TEST(StorePostgresql, IntegrityCheckFindsDamage) {
  ACCELCAL_NEED_POSTGRESQL();
  const std::string location = testing::fresh_postgresql_database("damaged");
  long id = 0;
  {
    Store s(location);
    id = s.create_run(a_run());
    for (long step = 0; step < 3; ++step) s.add_readings(id, position(step, 10));
    EXPECT_EQ(s.integrity_check(), "ok");
  }
  testing::postgresql_exec(location,
                           "DELETE FROM readings WHERE (step = 0 AND sample = 3) OR step = 1");
  const std::string problems = Store(location).integrity_check();
  EXPECT_NE(problems.find("run " + std::to_string(id) + " has a position missing before its last"),
            std::string::npos)
      << problems;
  EXPECT_NE(problems.find("step 0 has samples missing"), std::string::npos) << problems;
}

// The same schema on both back ends: every table and view with the same columns, after the
// same migrations (PostgreSQL's seq columns stand for SQLite's implicit rowid).
TEST(StoreSchema, SameOnBothBackEnds) {
  ACCELCAL_NEED_POSTGRESQL();
  const std::string file = testing::scratch_path("schema.db");
  std::remove(file.c_str());
  { Store s(file); }
  std::set<std::string> sqlite_columns;
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    sqlite3_stmt* st = nullptr;
    ASSERT_EQ(sqlite3_prepare_v2(db,
                                 "SELECT m.name, lower(p.name) FROM sqlite_master m, "
                                 "pragma_table_info(m.name) p WHERE m.type IN ('table', 'view') "
                                 "AND m.name <> 'sqlite_sequence'",
                                 -1, &st, nullptr),
              SQLITE_OK);
    while (sqlite3_step(st) == SQLITE_ROW) {
      sqlite_columns.insert(std::string(reinterpret_cast<const char*>(sqlite3_column_text(st, 0))) +
                            "." + reinterpret_cast<const char*>(sqlite3_column_text(st, 1)));
    }
    sqlite3_finalize(st);
    sqlite3_close(db);
  }
  const std::string url = testing::fresh_postgresql_database("schema");
  { Store s(url); }
  std::set<std::string> pg_columns;
  {
    pqxx::connection c(url);
    pqxx::nontransaction t(c);
    for (const auto& row : t.exec("SELECT table_name, column_name FROM information_schema.columns "
                                  "WHERE table_schema = current_schema() AND column_name <> 'seq'"))
      pg_columns.insert(row[0].as<std::string>() + "." + row[1].as<std::string>());
  }
  EXPECT_GT(sqlite_columns.size(), 40u);
  EXPECT_EQ(sqlite_columns, pg_columns);
}

}  // namespace
}  // namespace accelcal::store
