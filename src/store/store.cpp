#include "accelcal/store/store.hpp"

#include <sqlite3.h>

#include <chrono>
#include <cstdio>
#include <ctime>

#include "accelcal/core/error.hpp"

namespace accelcal::store {

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::running:
      return "running";
    case RunStatus::interrupted:
      return "interrupted";
    case RunStatus::complete:
      return "complete";
    case RunStatus::failed:
      return "failed";
  }
  return "unknown";
}

namespace {

RunStatus status_of(const std::string& s) {
  if (s == "interrupted") return RunStatus::interrupted;
  if (s == "complete") return RunStatus::complete;
  if (s == "failed") return RunStatus::failed;
  return RunStatus::running;
}

// Migrations, in order: migration k brings the schema from version k to k + 1.
const char* const kMigrations[] = {
    R"sql(
CREATE TABLE runs (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  unit TEXT NOT NULL,
  station TEXT NOT NULL,
  plan_file TEXT NOT NULL,
  plan_text TEXT NOT NULL,
  station_text TEXT NOT NULL,
  planned_readings INTEGER NOT NULL,
  status TEXT NOT NULL,
  reason TEXT NOT NULL DEFAULT '',
  started_utc TEXT NOT NULL,
  ended_utc TEXT NOT NULL DEFAULT '');
CREATE TABLE readings (
  run_id INTEGER NOT NULL REFERENCES runs(id),
  step INTEGER NOT NULL,
  repeat INTEGER NOT NULL,
  angle_deg REAL NOT NULL,
  direction TEXT NOT NULL,
  mounting TEXT NOT NULL,
  sample INTEGER NOT NULL,
  output_V REAL NOT NULL,
  head_deg REAL,
  temperature_C REAL,
  time_utc TEXT NOT NULL,
  PRIMARY KEY (run_id, step, sample));
CREATE TABLE events (
  run_id INTEGER NOT NULL REFERENCES runs(id),
  time_utc TEXT NOT NULL,
  kind TEXT NOT NULL,
  message TEXT NOT NULL);
CREATE TABLE results (
  run_id INTEGER NOT NULL REFERENCES runs(id),
  kind TEXT NOT NULL,
  json TEXT NOT NULL,
  PRIMARY KEY (run_id, kind));
)sql",
    // 2: the entities behind a run get tables of their own; runs refer to them. Existing runs
    // are carried over.
    R"sql(
CREATE TABLE units (id INTEGER PRIMARY KEY AUTOINCREMENT, serial TEXT NOT NULL UNIQUE);
CREATE TABLE stations (
  id INTEGER PRIMARY KEY AUTOINCREMENT, title TEXT NOT NULL, text TEXT NOT NULL UNIQUE);
CREATE TABLE plans (
  id INTEGER PRIMARY KEY AUTOINCREMENT, file TEXT NOT NULL, text TEXT NOT NULL UNIQUE);
CREATE TABLE instruments (
  run_id INTEGER NOT NULL REFERENCES runs(id),
  role TEXT NOT NULL,
  identity TEXT NOT NULL,
  time_utc TEXT NOT NULL);
ALTER TABLE runs ADD COLUMN unit_id INTEGER REFERENCES units(id);
ALTER TABLE runs ADD COLUMN station_id INTEGER REFERENCES stations(id);
ALTER TABLE runs ADD COLUMN plan_id INTEGER REFERENCES plans(id);
INSERT OR IGNORE INTO units (serial) SELECT DISTINCT unit FROM runs;
INSERT OR IGNORE INTO stations (title, text) SELECT station, station_text FROM runs;
INSERT OR IGNORE INTO plans (file, text) SELECT plan_file, plan_text FROM runs;
UPDATE runs SET
  unit_id = (SELECT id FROM units WHERE serial = runs.unit),
  station_id = (SELECT id FROM stations WHERE text = runs.station_text),
  plan_id = (SELECT id FROM plans WHERE text = runs.plan_text);
CREATE VIEW positions AS
  SELECT run_id, step, repeat, angle_deg, direction, mounting, COUNT(*) AS samples,
         AVG(output_V) AS mean_output_V, AVG(temperature_C) AS temperature_C,
         MIN(time_utc) AS time_utc
  FROM readings GROUP BY run_id, step;
)sql",
};
static_assert(std::size(kMigrations) == kSchemaVersion);

// The message of a failed database call; a full disk says what to do about it.
std::string database_message(const std::string& what, int rc) {
  std::string msg = "database" + what;
  if ((rc & 0xff) == SQLITE_FULL) msg += " (the disk is full: free space, then resume the run)";
  return msg;
}

}  // namespace

struct Store::Db {
  sqlite3* handle = nullptr;
  std::string path;

  void exec(const std::string& sql) const {
    char* err = nullptr;
    const int rc = sqlite3_exec(handle, sql.c_str(), nullptr, nullptr, &err);
    if (rc != SQLITE_OK) {
      const std::string m = err != nullptr ? err : sqlite3_errstr(rc);
      sqlite3_free(err);
      const std::string msg = database_message(": " + m, rc);
      throw Error(msg, SourceLocation{path, 0, 0, ""});
    }
  }
};

namespace {

// A prepared statement, finalised on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr) != SQLITE_OK) fail("prepare");
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement& bind(int i, long v) {
    sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(s_, i, v);
    return *this;
  }
  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, const std::optional<double>& v) {
    if (v) return bind(i, *v);
    sqlite3_bind_null(s_, i);
    return *this;
  }
  /// true: a row is ready.
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail("write", rc);
  }
  void reset() {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  long integer(int c) const { return static_cast<long>(sqlite3_column_int64(s_, c)); }
  double real(int c) const { return sqlite3_column_double(s_, c); }
  std::optional<double> optional_real(int c) const {
    if (sqlite3_column_type(s_, c) == SQLITE_NULL) return std::nullopt;
    return real(c);
  }
  std::string text(int c) const {
    const auto* p = sqlite3_column_text(s_, c);
    return p != nullptr ? reinterpret_cast<const char*>(p) : "";
  }

 private:
  [[noreturn]] void fail(const char* what, int rc = SQLITE_ERROR) {
    const int code = (rc & 0xff) == SQLITE_FULL ? rc : sqlite3_errcode(db_);
    const std::string msg =
        database_message(" " + std::string(what) + ": " + sqlite3_errmsg(db_), code);
    throw Error(msg, SourceLocation{path_, 0, 0, ""});
  }
  sqlite3* db_;
  std::string path_;
  sqlite3_stmt* s_ = nullptr;
};

RunRecord run_of(const Statement& s) {
  RunRecord r;
  r.id = s.integer(0);
  r.unit = s.text(1);
  r.station = s.text(2);
  r.plan_file = s.text(3);
  r.plan_text = s.text(4);
  r.station_text = s.text(5);
  r.planned_readings = s.integer(6);
  r.status = status_of(s.text(7));
  r.reason = s.text(8);
  r.started_utc = s.text(9);
  r.ended_utc = s.text(10);
  return r;
}

constexpr const char* kRunColumns =
    "id, unit, station, plan_file, plan_text, station_text, planned_readings, status, reason, "
    "started_utc, ended_utc";

}  // namespace

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return buf;
}

Store::Store(const std::string& path) : db_(std::make_unique<Db>()), path_(path) {
  db_->path = path;
  const int rc =
      sqlite3_open_v2(path.c_str(), &db_->handle,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string why =
        db_->handle != nullptr ? sqlite3_errmsg(db_->handle) : sqlite3_errstr(rc);
    sqlite3_close(db_->handle);
    db_->handle = nullptr;
    throw Error("cannot open the database: " + why, SourceLocation{path, 0, 0, ""});
  }
  sqlite3_busy_timeout(db_->handle, 10000);
  try {
    open_schema();
  } catch (...) {
    // A constructor that throws runs no destructor: the connection is closed here.
    sqlite3_close(db_->handle);
    db_->handle = nullptr;
    throw;
  }
}

void Store::open_schema() {
  const std::string& path = path_;
  // WAL: readers do not block the writer; synchronous FULL: a committed reading survives a
  // power cut, not only a crash of the program.
  try {
    db_->exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=FULL; PRAGMA foreign_keys=ON;");
    db_->exec("CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
  } catch (const Error& e) {
    throw Error(e.message() + " (is this an accelcal database?)", SourceLocation{path, 0, 0, ""});
  }
  const int version = schema_version();
  if (version > kSchemaVersion) {
    throw Error("the database has schema version " + std::to_string(version) +
                    ", newer than this program's " + std::to_string(kSchemaVersion) +
                    ": use a newer accelcal",
                SourceLocation{path, 0, 0, ""});
  }
  for (int v = version; v < kSchemaVersion; ++v) {
    db_->exec("BEGIN IMMEDIATE");
    try {
      db_->exec(kMigrations[v]);
      db_->exec("INSERT OR REPLACE INTO meta (key, value) VALUES ('schema_version', '" +
                std::to_string(v + 1) + "')");
      db_->exec("COMMIT");
    } catch (...) {
      sqlite3_exec(db_->handle, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  }
}

Store::~Store() {
  if (db_ && db_->handle != nullptr) sqlite3_close(db_->handle);
}

int Store::schema_version() const {
  Statement s(db_->handle, "SELECT value FROM meta WHERE key = 'schema_version'", path_);
  return s.step() ? std::stoi(s.text(0)) : 0;
}

long Store::create_run(const RunRecord& r) {
  db_->exec("BEGIN IMMEDIATE");
  try {
    Statement unit(db_->handle, "INSERT OR IGNORE INTO units (serial) VALUES (?)", path_);
    unit.bind(1, r.unit).step();
    Statement station(db_->handle, "INSERT OR IGNORE INTO stations (title, text) VALUES (?,?)",
                      path_);
    station.bind(1, r.station).bind(2, r.station_text).step();
    Statement plan(db_->handle, "INSERT OR IGNORE INTO plans (file, text) VALUES (?,?)", path_);
    plan.bind(1, r.plan_file).bind(2, r.plan_text).step();
    Statement s(
        db_->handle,
        "INSERT INTO runs (unit, station, plan_file, plan_text, station_text, "
        "planned_readings, status, reason, started_utc, unit_id, station_id, plan_id) "
        "VALUES (?,?,?,?,?,?,?,?,?, (SELECT id FROM units WHERE serial = ?1), "
        "(SELECT id FROM stations WHERE text = ?5), (SELECT id FROM plans WHERE text = ?4))",
        path_);
    s.bind(1, r.unit).bind(2, r.station).bind(3, r.plan_file).bind(4, r.plan_text);
    s.bind(5, r.station_text).bind(6, r.planned_readings);
    s.bind(7, std::string(to_string(r.status)));
    s.bind(8, r.reason).bind(9, r.started_utc.empty() ? utc_now() : r.started_utc);
    s.step();
    const long id = static_cast<long>(sqlite3_last_insert_rowid(db_->handle));
    db_->exec("COMMIT");
    return id;
  } catch (...) {
    sqlite3_exec(db_->handle, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void Store::record_instrument(long run_id, const std::string& role, const std::string& identity) {
  Statement s(db_->handle,
              "INSERT INTO instruments (run_id, role, identity, time_utc) VALUES (?,?,?,?)", path_);
  s.bind(1, run_id).bind(2, role).bind(3, identity).bind(4, utc_now());
  s.step();
}

std::vector<std::pair<std::string, std::string>> Store::instruments(long run_id) const {
  Statement s(db_->handle, "SELECT role, identity FROM instruments WHERE run_id = ? ORDER BY rowid",
              path_);
  s.bind(1, run_id);
  std::vector<std::pair<std::string, std::string>> out;
  while (s.step()) out.emplace_back(s.text(0), s.text(1));
  return out;
}

std::vector<std::string> Store::units() const {
  Statement s(db_->handle, "SELECT serial FROM units ORDER BY id", path_);
  std::vector<std::string> out;
  while (s.step()) out.push_back(s.text(0));
  return out;
}

void create_database_at_version(const std::string& path, int version) {
  if (version < 1 || version > kSchemaVersion)
    throw Error("no schema version " + std::to_string(version));
  sqlite3* db = nullptr;
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) {
    sqlite3_close(db);
    throw Error("cannot create the database", SourceLocation{path, 0, 0, ""});
  }
  std::string sql = "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);";
  for (int v = 0; v < version; ++v) sql += kMigrations[v];
  sql +=
      "INSERT INTO meta (key, value) VALUES ('schema_version', '" + std::to_string(version) + "');";
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err);
  const std::string why = err != nullptr ? err : "";
  sqlite3_free(err);
  sqlite3_close(db);
  if (rc != SQLITE_OK)
    throw Error("cannot create the database: " + why, SourceLocation{path, 0, 0, ""});
}

void Store::add_readings(long run_id, std::span<const Reading> readings) {
  db_->exec("BEGIN IMMEDIATE");
  try {
    Statement s(db_->handle,
                "INSERT INTO readings (run_id, step, repeat, angle_deg, direction, mounting, "
                "sample, output_V, head_deg, temperature_C, time_utc) "
                "VALUES (?,?,?,?,?,?,?,?,?,?,?)",
                path_);
    for (const Reading& r : readings) {
      s.bind(1, run_id).bind(2, r.step).bind(3, r.repeat).bind(4, r.angle_deg);
      s.bind(5, r.direction).bind(6, r.mounting).bind(7, r.sample).bind(8, r.output_V);
      s.bind(9, r.head_deg).bind(10, r.temperature_C);
      s.bind(11, r.time_utc.empty() ? utc_now() : r.time_utc);
      s.step();
      s.reset();
    }
    db_->exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_->handle, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void Store::set_status(long run_id, RunStatus status, const std::string& reason) {
  Statement s(db_->handle, "UPDATE runs SET status = ?, reason = ?, ended_utc = ? WHERE id = ?",
              path_);
  s.bind(1, std::string(to_string(status))).bind(2, reason);
  s.bind(3, status == RunStatus::running ? std::string() : utc_now()).bind(4, run_id);
  s.step();
}

void Store::add_event(long run_id, const std::string& kind, const std::string& message) {
  Statement s(db_->handle, "INSERT INTO events (run_id, time_utc, kind, message) VALUES (?,?,?,?)",
              path_);
  s.bind(1, run_id).bind(2, utc_now()).bind(3, kind).bind(4, message);
  s.step();
}

void Store::save_result(long run_id, const std::string& kind, const std::string& json) {
  Statement s(db_->handle, "INSERT OR REPLACE INTO results (run_id, kind, json) VALUES (?,?,?)",
              path_);
  s.bind(1, run_id).bind(2, kind).bind(3, json);
  s.step();
}

std::optional<RunRecord> Store::run(long run_id) const {
  Statement s(db_->handle, std::string("SELECT ") + kRunColumns + " FROM runs WHERE id = ?", path_);
  s.bind(1, run_id);
  if (!s.step()) return std::nullopt;
  return run_of(s);
}

std::vector<RunRecord> Store::runs() const {
  Statement s(db_->handle, std::string("SELECT ") + kRunColumns + " FROM runs ORDER BY id", path_);
  std::vector<RunRecord> out;
  while (s.step()) out.push_back(run_of(s));
  return out;
}

std::vector<Reading> Store::readings(long run_id) const {
  Statement s(db_->handle,
              "SELECT step, repeat, angle_deg, direction, mounting, sample, output_V, head_deg, "
              "temperature_C, time_utc FROM readings WHERE run_id = ? ORDER BY step, sample",
              path_);
  s.bind(1, run_id);
  std::vector<Reading> out;
  while (s.step()) {
    Reading r;
    r.step = s.integer(0);
    r.repeat = s.integer(1);
    r.angle_deg = s.real(2);
    r.direction = s.text(3);
    r.mounting = s.text(4);
    r.sample = s.integer(5);
    r.output_V = s.real(6);
    r.head_deg = s.optional_real(7);
    r.temperature_C = s.optional_real(8);
    r.time_utc = s.text(9);
    out.push_back(std::move(r));
  }
  return out;
}

long Store::readings_count(long run_id) const {
  Statement s(db_->handle, "SELECT COUNT(*) FROM readings WHERE run_id = ?", path_);
  s.bind(1, run_id);
  s.step();
  return s.integer(0);
}

long Store::next_step(long run_id) const {
  Statement s(db_->handle, "SELECT COALESCE(MAX(step) + 1, 0) FROM readings WHERE run_id = ?",
              path_);
  s.bind(1, run_id);
  s.step();
  return s.integer(0);
}

std::vector<Event> Store::events(long run_id) const {
  Statement s(db_->handle,
              "SELECT time_utc, kind, message FROM events WHERE run_id = ? ORDER BY rowid", path_);
  s.bind(1, run_id);
  std::vector<Event> out;
  while (s.step()) out.push_back({s.text(0), s.text(1), s.text(2)});
  return out;
}

std::optional<std::string> Store::result(long run_id, const std::string& kind) const {
  Statement s(db_->handle, "SELECT json FROM results WHERE run_id = ? AND kind = ?", path_);
  s.bind(1, run_id).bind(2, kind);
  if (!s.step()) return std::nullopt;
  return s.text(0);
}

std::string Store::integrity_check() const {
  Statement s(db_->handle, "PRAGMA integrity_check", path_);
  std::string out;
  while (s.step()) out += (out.empty() ? "" : "; ") + s.text(0);
  return out;
}

}  // namespace accelcal::store
