// The SQLite back end: one file, WAL journal, full synchronous commits.
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <limits>
#include <thread>

#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "schema.hpp"
#include "sqlite_statement.hpp"

namespace accelcal::store::detail {

namespace {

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
  r.source_sha256 = s.text(11);
  r.accelcal_version = s.text(12);
  r.plan_sha256 = s.text(13);
  r.station_sha256 = s.text(14);
  return r;
}

// A row of kCertificateColumns.
Certificate certificate_of(const Statement& s) {
  return Certificate{s.text(0), s.text(1), s.integer(2), s.integer(3), s.text(4), s.text(5),
                     s.text(6), s.text(7), s.text(8),    s.text(9),    false,     {}};
}

constexpr const char* kRunColumns =
    "id, unit, station, plan_file, plan_text, station_text, planned_readings, status, reason, "
    "started_utc, ended_utc, source_sha256, accelcal_version, plan_sha256, station_sha256";

// accelcal_sha256(text) for SQL: the SHA-256 in hexadecimal the checksums are made of.
void sha256_function(sqlite3_context* context, int, sqlite3_value** values) {
  const auto* text = reinterpret_cast<const char*>(sqlite3_value_text(values[0]));
  const int bytes = sqlite3_value_bytes(values[0]);
  try {
    const std::string hex = file::sha256_hex(
        std::string_view(text == nullptr ? "" : text, static_cast<std::size_t>(bytes)));
    sqlite3_result_text(context, hex.c_str(), static_cast<int>(hex.size()), SQLITE_TRANSIENT);
  } catch (const std::exception& e) {
    sqlite3_result_error(context, e.what(), -1);
  }
}

class SqliteBackend final : public Backend {
 private:
  template <class F>
  auto transaction(F&& body) {
    // IMMEDIATE: the write lock is taken at BEGIN, so two writers queue instead of failing
    // when both upgrade a read lock.
    exec(db_, path_, "BEGIN IMMEDIATE");
    try {
      auto out = body();
      exec(db_, path_, "COMMIT");
      return out;
    } catch (...) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  }

  static AuditEntry audit_entry_of(const Statement& s) {
    return AuditEntry{s.integer(0), s.text(1), s.text(2), s.text(3), s.text(4),
                      s.text(5),    s.text(6), s.text(7), s.text(8)};
  }

  // Inside a transaction: `entry` numbered and sealed after the last one, and written.
  AuditEntry insert_audit(const AuditEntry& entry) {
    Statement last(db_,
                   std::string("SELECT ") + kAuditColumns + " FROM audit ORDER BY id DESC LIMIT 1",
                   path_);
    const AuditEntry e =
        seal_next(entry, last.step() ? std::optional(audit_entry_of(last)) : std::nullopt);
    Statement s(db_,
                std::string("INSERT INTO audit (") + kAuditColumns + ") VALUES (?,?,?,?,?,?,?,?,?)",
                path_);
    s.bind(1, e.id).bind(2, e.time_utc).bind(3, e.user).bind(4, e.action).bind(5, e.object);
    s.bind(6, e.detail).bind(7, e.content_sha256).bind(8, e.previous_sha256).bind(9, e.sha256);
    s.step();
    return e;
  }

  long scalar(const char* sql, long run_id) {
    Statement s(db_, sql, path_);
    s.bind(1, run_id);
    s.step();
    return s.integer(0);
  }

 public:
  SqliteBackend(const std::string& path, Access access) : path_(path) {
    const SourceLocation where{path, 0, 0, ""};
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;
    if (access != Access::create && !exists) {
      throw Error(
          "no such database (nothing was created): check the name, or make one with "
          "accelcal run or accelcal db import",
          where);
    }
    if (exists && S_ISDIR(st.st_mode)) throw Error("is a directory, not a database", where);
    read_only_ = access == Access::check || access == Access::read_only ||
                 (access == Access::existing && ::access(path.c_str(), W_OK) != 0);
    open_connection();
    sqlite3_busy_timeout(db_, 10000);
    try {
      if (access == Access::check) {
        // Only SQLite's own checks and the readings' checksums follow: no version needed.
      } else if (read_only_) {
        check_version_read_only();
      } else {
        open_schema();
      }
      if (access != Access::check) quick_check();
    } catch (...) {
      // A constructor that throws runs no destructor: the connection is closed here.
      sqlite3_close(db_);
      throw;
    }
  }
  ~SqliteBackend() override { sqlite3_close(db_); }
  SqliteBackend(const SqliteBackend&) = delete;
  SqliteBackend& operator=(const SqliteBackend&) = delete;

  const char* name() const override { return "sqlite"; }

  void backup(const std::string& out) override {
    const SourceLocation where{out, 0, 0, ""};
    // Into a new file of an unpredictable name beside the target, renamed when complete: a
    // backup is whole or absent.
    std::string tmp = out + ".XXXXXX";
    const int fd = ::mkstemp(tmp.data());
    if (fd < 0) throw Error(std::string("cannot write the backup: ") + std::strerror(errno), where);
    ::close(fd);
    sqlite3* dest = nullptr;
    int rc = sqlite3_open_v2(tmp.c_str(), &dest, SQLITE_OPEN_READWRITE, nullptr);
    if (rc == SQLITE_OK) {
      sqlite3_backup* b = sqlite3_backup_init(dest, "main", db_, "main");
      if (b == nullptr) {
        rc = sqlite3_errcode(dest);
      } else {
        // All pages in one step: the copy is one consistent state of the database, however
        // many stations commit meanwhile (they wait for at most the busy timeout).
        rc = sqlite3_backup_step(b, -1);
        sqlite3_backup_finish(b);
        rc = rc == SQLITE_DONE ? SQLITE_OK : rc;
      }
    }
    const std::string why = dest != nullptr ? sqlite3_errmsg(dest) : sqlite3_errstr(rc);
    sqlite3_close(dest);
    if (rc != SQLITE_OK || ::rename(tmp.c_str(), out.c_str()) != 0) {
      ::unlink(tmp.c_str());
      throw Error(database_message(" backup: " + (rc != SQLITE_OK ? why : std::strerror(errno)),
                                   is_full(rc)),
                  where);
    }
  }
  bool read_only() const override { return read_only_; }

  int schema_version() override {
    Statement s(db_, "SELECT value FROM meta WHERE key = 'schema_version'", path_);
    return s.step() ? std::stoi(s.text(0)) : 0;
  }

  long insert_run(const RunRecord& r) {
    Statement unit(db_, "INSERT OR IGNORE INTO units (serial) VALUES (?)", path_);
    unit.bind(1, r.unit).step();
    Statement station(db_, "INSERT OR IGNORE INTO stations (title, text) VALUES (?,?)", path_);
    station.bind(1, r.station).bind(2, r.station_text).step();
    Statement plan(db_, "INSERT OR IGNORE INTO plans (file, text) VALUES (?,?)", path_);
    plan.bind(1, r.plan_file).bind(2, r.plan_text).step();
    Statement s(
        db_,
        "INSERT INTO runs (unit, station, plan_file, plan_text, station_text, "
        "planned_readings, status, reason, started_utc, unit_id, station_id, plan_id, "
        "source_sha256, accelcal_version, plan_sha256, station_sha256) "
        "VALUES (?,?,?,?,?,?,?,?,?, (SELECT id FROM units WHERE serial = ?1), "
        "(SELECT id FROM stations WHERE text = ?5), (SELECT id FROM plans WHERE text = ?4), ?10, "
        "?11, ?12, ?13)",
        path_);
    s.bind(1, r.unit).bind(2, r.station).bind(3, r.plan_file).bind(4, r.plan_text);
    s.bind(5, r.station_text).bind(6, r.planned_readings);
    s.bind(7, std::string(to_string(r.status)));
    s.bind(8, r.reason).bind(9, r.started_utc.empty() ? utc_now() : r.started_utc);
    s.bind(10, r.source_sha256).bind(11, r.accelcal_version);
    s.bind(12, r.plan_sha256).bind(13, r.station_sha256);
    s.step();
    return static_cast<long>(sqlite3_last_insert_rowid(db_));
  }

  void insert_readings(long run_id, std::span<const Reading> readings) {
    Statement s(db_,
                "INSERT INTO readings (run_id, step, repeat, angle_deg, direction, mounting, "
                "sample, output_V, head_deg, temperature_C, time_utc, range_V, nplc, checksum) "
                "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?)",
                path_);
    for (const Reading& given : readings) {
      Reading r = given;
      if (r.time_utc.empty()) r.time_utc = utc_now();
      s.bind(1, run_id).bind(2, r.step).bind(3, r.repeat).bind(4, r.angle_deg);
      s.bind(5, std::string(model::code(r.direction)))
          .bind(6, std::string(model::code(r.mounting)))
          .bind(7, r.sample)
          .bind(8, r.output_V);
      s.bind(9, r.head_deg).bind(10, r.temperature_C);
      s.bind(11, r.time_utc);
      s.bind(12, r.range_V).bind(13, r.nplc).bind(14, reading_checksum(run_id, r));
      s.step();
      s.reset();
    }
  }

  long create_run(const RunRecord& r) override {
    return transaction([&] { return insert_run(r); });
  }

  void add_readings(long run_id, std::span<const Reading> readings) override {
    transaction([&] {
      insert_readings(run_id, readings);
      return 0;
    });
  }

  std::vector<long> import_runs(std::span<const ImportedRun> runs) override {
    return transaction([&] {
      std::vector<long> ids;
      for (const ImportedRun& r : runs) {
        ids.push_back(insert_run(r.run));
        insert_readings(ids.back(), r.readings);
      }
      return ids;
    });
  }

  void set_status(long run_id, RunStatus status, const std::string& reason) override {
    Statement s(db_, "UPDATE runs SET status = ?, reason = ?, ended_utc = ? WHERE id = ?", path_);
    s.bind(1, std::string(to_string(status))).bind(2, reason);
    s.bind(3, status == RunStatus::running ? std::string() : utc_now()).bind(4, run_id);
    s.step();
  }

  void add_event(long run_id, const std::string& kind, const std::string& message) override {
    Statement s(db_, "INSERT INTO events (run_id, time_utc, kind, message) VALUES (?,?,?,?)",
                path_);
    s.bind(1, run_id).bind(2, utc_now()).bind(3, kind).bind(4, message);
    s.step();
  }

  std::vector<Lease> leases() override {
    Statement s(db_,
                "SELECT name, run_id, holder, host, pid, heartbeat_utc FROM leases ORDER BY name",
                path_);
    std::vector<Lease> out;
    while (s.step()) {
      out.push_back({s.text(0), s.integer(1), s.text(2), s.text(3), s.integer(4), s.text(5)});
    }
    return out;
  }

  bool swap_lease(const std::optional<Lease>& expected, const Lease& n) override {
    return transaction([&] {
      if (!expected) {
        Statement s(db_,
                    "INSERT INTO leases (name, run_id, holder, host, pid, heartbeat_utc) "
                    "VALUES (?,?,?,?,?,?) ON CONFLICT (name) DO NOTHING",
                    path_);
        s.bind(1, n.name).bind(2, n.run_id).bind(3, n.holder).bind(4, n.host);
        s.bind(5, n.pid).bind(6, n.heartbeat_utc).step();
      } else {
        Statement s(db_,
                    "UPDATE leases SET run_id = ?, holder = ?, host = ?, pid = ?, "
                    "heartbeat_utc = ? WHERE name = ? AND holder = ? AND heartbeat_utc = ?",
                    path_);
        s.bind(1, n.run_id).bind(2, n.holder).bind(3, n.host).bind(4, n.pid);
        s.bind(5, n.heartbeat_utc).bind(6, n.name).bind(7, expected->holder);
        s.bind(8, expected->heartbeat_utc).step();
      }
      return sqlite3_changes(db_) == 1;
    });
  }

  bool renew_lease(const std::string& name, const std::string& holder,
                   const std::string& now_utc) override {
    Statement s(db_, "UPDATE leases SET heartbeat_utc = ? WHERE name = ? AND holder = ?", path_);
    s.bind(1, now_utc).bind(2, name).bind(3, holder).step();
    return sqlite3_changes(db_) == 1;
  }

  void drop_lease(const std::string& name, const std::string& holder) override {
    Statement s(db_, "DELETE FROM leases WHERE name = ? AND holder = ?", path_);
    s.bind(1, name).bind(2, holder).step();
  }

  void save_result(long run_id, const std::string& kind, const std::string& json) override {
    Statement s(db_, "INSERT OR REPLACE INTO results (run_id, kind, json, sha256) VALUES (?,?,?,?)",
                path_);
    s.bind(1, run_id).bind(2, kind).bind(3, json).bind(4, file::sha256_hex(json));
    s.step();
  }

  void record_instrument(long run_id, const std::string& role,
                         const std::string& identity) override {
    Statement s(db_, "INSERT INTO instruments (run_id, role, identity, time_utc) VALUES (?,?,?,?)",
                path_);
    s.bind(1, run_id).bind(2, role).bind(3, identity).bind(4, utc_now());
    s.step();
  }

  std::optional<RunRecord> run(long run_id) override {
    Statement s(db_, std::string("SELECT ") + kRunColumns + " FROM runs WHERE id = ?", path_);
    s.bind(1, run_id);
    if (!s.step()) return std::nullopt;
    return run_of(s);
  }

  std::vector<RunRecord> runs() override {
    Statement s(db_, std::string("SELECT ") + kRunColumns + " FROM runs ORDER BY id", path_);
    std::vector<RunRecord> out;
    while (s.step()) out.push_back(run_of(s));
    return out;
  }

  std::vector<Reading> readings(long run_id) override {
    Statement s(db_,
                "SELECT step, repeat, angle_deg, direction, mounting, sample, output_V, head_deg, "
                "temperature_C, time_utc, range_V, nplc, checksum FROM readings WHERE run_id = ? "
                "ORDER BY step, sample",
                path_);
    s.bind(1, run_id);
    std::vector<Reading> out;
    while (s.step()) {
      Reading r;
      r.step = s.integer(0);
      r.repeat = s.integer(1);
      r.angle_deg = s.real(2);
      r.sample = s.integer(5);
      read_reading_codes(run_id, r, s.text(3), s.text(4), path_);
      r.output_V = s.real(6);
      r.head_deg = s.optional_real(7);
      r.temperature_C = s.optional_real(8);
      r.time_utc = s.text(9);
      r.range_V = s.optional_real(10);
      r.nplc = s.optional_real(11);
      verify_reading(run_id, r, s.optional_integer(12), path_);
      out.push_back(std::move(r));
    }
    return out;
  }

  long readings_count(long run_id) override {
    return scalar("SELECT COUNT(*) FROM readings WHERE run_id = ?", run_id);
  }

  long next_step(long run_id) override {
    return scalar("SELECT COALESCE(MAX(step) + 1, 0) FROM readings WHERE run_id = ?", run_id);
  }

  std::vector<Event> events(long run_id) override {
    Statement s(db_, "SELECT time_utc, kind, message FROM events WHERE run_id = ? ORDER BY rowid",
                path_);
    s.bind(1, run_id);
    std::vector<Event> out;
    while (s.step()) out.push_back({s.text(0), s.text(1), s.text(2)});
    return out;
  }

  std::vector<std::string> result_kinds(long run_id) override {
    Statement s(db_, "SELECT kind FROM results WHERE run_id = ? ORDER BY kind", path_);
    s.bind(1, run_id);
    std::vector<std::string> out;
    while (s.step()) out.push_back(s.text(0));
    return out;
  }

  std::optional<std::pair<std::string, std::string>> result(long run_id,
                                                            const std::string& kind) override {
    Statement s(db_, "SELECT json, sha256 FROM results WHERE run_id = ? AND kind = ?", path_);
    s.bind(1, run_id).bind(2, kind);
    if (!s.step()) return std::nullopt;
    return std::pair(s.text(0), s.text(1));
  }

  std::vector<std::pair<std::string, std::string>> instruments(long run_id) override {
    Statement s(db_, "SELECT role, identity FROM instruments WHERE run_id = ? ORDER BY rowid",
                path_);
    s.bind(1, run_id);
    std::vector<std::pair<std::string, std::string>> out;
    while (s.step()) out.emplace_back(s.text(0), s.text(1));
    return out;
  }

  Certificate issue_certificate(const Certificate& c,
                                const std::function<std::string(long)>& number_of,
                                const std::function<void(Certificate&)>& complete) override {
    return transaction([&] {
      Statement next(db_,
                     "INSERT INTO certificate_counters (counter, last_sequence) VALUES (?, 1) "
                     "ON CONFLICT (counter) DO UPDATE SET last_sequence = "
                     "certificate_counters.last_sequence + 1 RETURNING last_sequence",
                     path_);
      next.bind(1, c.counter);
      next.step();
      Certificate out = c;
      out.sequence = next.integer(0);
      if (c.replaces_latest) {
        // After the counter's row is written: a second issuer waits here for the first.
        Statement latest(db_,
                         std::string("SELECT number, sha256 FROM certificates WHERE run_id = ? "
                                     "ORDER BY ") +
                             kCertificateOrder,
                         path_);
        latest.bind(1, c.run_id);
        out.replaces.clear();
        while (latest.step()) {
          out.replaces = latest.text(0);
          out.replaced_sha256 = latest.text(1);
        }
      }
      out.number = number_of(out.sequence);
      Statement seen(db_, "SELECT 1 FROM certificates WHERE number = ?", path_);
      seen.bind(1, out.number);
      if (seen.step()) throw Error(issued_before(out.number), SourceLocation{path_, 0, 0, ""});
      out.issued_utc = utc_now();
      if (complete) complete(out);
      Statement s(db_,
                  "INSERT INTO certificates (number, counter, sequence_number, run_id, replaces, "
                  "issued_utc, document, sha256, dcc_sha256, document_sha256) "
                  "VALUES (?,?,?,?,?,?,?,?,?,?)",
                  path_);
      s.bind(1, out.number).bind(2, out.counter).bind(3, out.sequence).bind(4, out.run_id);
      s.bind(5, out.replaces).bind(6, out.issued_utc).bind(7, out.document).bind(8, out.sha256);
      s.bind(9, out.dcc_sha256).bind(10, out.document_sha256);
      s.step();
      return out;
    });
  }

  std::vector<User> users() override {
    Statement s(db_,
                "SELECT name, full_name, roles, password_hash, active, created_utc FROM users "
                "ORDER BY name",
                path_);
    std::vector<User> out;
    while (s.step()) {
      out.push_back(User{s.text(0), s.text(1), roles_of(s.text(2), s.text(0), path_), s.text(3),
                         s.integer(4) != 0, s.text(5)});
    }
    return out;
  }

  void save_user(const User& u, bool create, const AuditEntry& entry) override {
    transaction([&] {
      Statement s(db_,
                  create ? "INSERT INTO users (full_name, roles, password_hash, active, "
                           "created_utc, name) VALUES (?,?,?,?,?,?)"
                         : "UPDATE users SET full_name = ?, roles = ?, password_hash = ?, "
                           "active = ?, created_utc = ? WHERE name = ?",
                  path_);
      s.bind(1, u.full_name).bind(2, roles_text(u.roles, ",")).bind(3, u.password_hash);
      s.bind(4, u.active ? 1L : 0L).bind(5, u.created_utc).bind(6, u.name);
      s.step();
      insert_audit(entry);
      return 0;
    });
  }

  AuditEntry append_audit(const AuditEntry& entry) override {
    return transaction([&] { return insert_audit(entry); });
  }

  void withdraw(const Withdrawal& w, const AuditEntry& entry) override {
    transaction([&] {
      Statement s(db_,
                  "INSERT INTO withdrawals (number, withdrawn_utc, user_name, reason) "
                  "VALUES (?,?,?,?)",
                  path_);
      s.bind(1, w.number).bind(2, w.withdrawn_utc).bind(3, w.user).bind(4, w.reason);
      s.step();
      insert_audit(entry);
      return 0;
    });
  }

  std::optional<Withdrawal> withdrawal(const std::string& number) override {
    Statement s(db_,
                "SELECT number, withdrawn_utc, user_name, reason FROM withdrawals WHERE number = ?",
                path_);
    s.bind(1, number);
    if (!s.step()) return std::nullopt;
    return Withdrawal{s.text(0), s.text(1), s.text(2), s.text(3)};
  }

  void void_run(const RunVoid& v, const AuditEntry& entry) override {
    transaction([&] {
      Statement s(db_, "INSERT INTO voids (run_id, voided_utc, user_name, reason) VALUES (?,?,?,?)",
                  path_);
      s.bind(1, v.run_id).bind(2, v.voided_utc).bind(3, v.user).bind(4, v.reason);
      s.step();
      insert_audit(entry);
      return 0;
    });
  }

  std::vector<RunVoid> voids() override {
    Statement s(db_, "SELECT run_id, voided_utc, user_name, reason FROM voids ORDER BY run_id",
                path_);
    std::vector<RunVoid> out;
    while (s.step()) out.push_back(RunVoid{s.integer(0), s.text(1), s.text(2), s.text(3)});
    return out;
  }

  std::optional<std::string> meta(const std::string& key) override {
    Statement s(db_, "SELECT value FROM meta WHERE key = ?", path_);
    s.bind(1, key);
    if (!s.step()) return std::nullopt;
    return s.text(0);
  }

  std::vector<AuditEntry> audit_entries() override {
    Statement s(db_, std::string("SELECT ") + kAuditColumns + " FROM audit ORDER BY id", path_);
    std::vector<AuditEntry> out;
    while (s.step()) out.push_back(audit_entry_of(s));
    return out;
  }

  std::vector<Certificate> certificates() override {
    Statement s(db_,
                std::string("SELECT ") + kCertificateColumns + " FROM certificates ORDER BY " +
                    kCertificateOrder,
                path_);
    std::vector<Certificate> out;
    while (s.step()) {
      out.push_back(certificate_of(s));
    }
    return out;
  }

  std::optional<Certificate> certificate(const std::string& number) override {
    Statement s(
        db_, std::string("SELECT ") + kCertificateColumns + " FROM certificates WHERE number = ?",
        path_);
    s.bind(1, number);
    if (!s.step()) return std::nullopt;
    return certificate_of(s);
  }

  std::optional<Certificate> replacement_of(const std::string& number) override {
    Statement s(db_,
                std::string("SELECT ") + kCertificateColumns +
                    " FROM certificates WHERE replaces = ? ORDER BY " + kCertificateOrder +
                    " LIMIT 1",
                path_);
    s.bind(1, number);
    if (!s.step()) return std::nullopt;
    return certificate_of(s);
  }

  std::vector<std::string> units() override {
    Statement s(db_, "SELECT serial FROM units ORDER BY id", path_);
    std::vector<std::string> out;
    while (s.step()) out.push_back(s.text(0));
    return out;
  }

  std::string integrity_check() override {
    try {
      Statement s(db_, "PRAGMA integrity_check", path_);
      std::string out;
      while (s.step()) out += (out.empty() ? "" : "; ") + s.text(0);
      return out;
    } catch (const Error&) {
      return std::string("SQLite cannot read the file: ") + sqlite3_errmsg(db_);
    }
  }

 private:
  void open_schema() {
    // WAL: readers do not block the writer; synchronous FULL: a committed reading survives a
    // power cut, not only a crash of the program.
    try {
      // Switching a new file to WAL needs it to itself: another program opening the same new
      // database at that moment makes it answer SQLITE_BUSY at once, without the busy handler.
      // Bounded retries, as the busy timeout would have waited.
      for (int attempt = 0;; ++attempt) {
        const int rc = sqlite3_exec(db_, "PRAGMA journal_mode=WAL", nullptr, nullptr, nullptr);
        if (rc == SQLITE_OK) break;
        if ((rc & 0xff) != SQLITE_BUSY || attempt >= 500)
          fail(path_, ": " + std::string(sqlite3_errmsg(db_)), rc);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      exec(db_, path_, "PRAGMA synchronous=FULL; PRAGMA foreign_keys=ON;");
      exec(db_, path_,
           "CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
    } catch (const Error& e) {
      throw Error(e.message() + " (is this an accelcal database?)",
                  SourceLocation{path_, 0, 0, ""});
    }
    // One migration per transaction, the version read again inside it: a second program
    // opening the same new database waits, then finds the work done.
    for (;;) {
      const bool done = transaction([&] {
        const int version = schema_version();
        if (version > kSchemaVersion) {
          throw Error("the database has schema version " + std::to_string(version) +
                          ", newer than this program's " + std::to_string(kSchemaVersion) +
                          ": use a newer accelcal",
                      SourceLocation{path_, 0, 0, ""});
        }
        if (version == kSchemaVersion) return true;
        exec(db_, path_, migration_sql(version, Dialect::sqlite));
        exec(db_, path_, set_version_sql(version + 1));
        return false;
      });
      if (done) break;
    }
  }

  void open_connection() {
    const int flags =
        (read_only_ ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) |
        SQLITE_OPEN_FULLMUTEX | SQLITE_OPEN_URI;
    int rc = sqlite3_open_v2(path_.c_str(), &db_, flags, nullptr);
    if (rc == SQLITE_OK && read_only_) {
      // A WAL database read-only in a directory where its -shm cannot be made: read the file
      // as it stands, which is all of it when no -wal is left beside it. A database a writer
      // holds locked is waited for, not read as it stands (it was: a viewer opening a database
      // as its run created it never saw the run).
      sqlite3_busy_timeout(db_, 10000);
      rc = sqlite3_exec(db_, "SELECT 1 FROM sqlite_master LIMIT 1", nullptr, nullptr, nullptr);
      struct stat wal {};
      if (rc != SQLITE_OK && (rc & 0xff) != SQLITE_BUSY &&
          ::stat((path_ + "-wal").c_str(), &wal) != 0) {
        sqlite3_close(db_);
        db_ = nullptr;
        rc = sqlite3_open_v2(("file:" + path_ + "?immutable=1").c_str(), &db_, flags, nullptr);
      }
    }
    if (rc != SQLITE_OK) {
      const std::string why = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
      sqlite3_close(db_);
      db_ = nullptr;
      throw Error("cannot open the database: " + why, SourceLocation{path_, 0, 0, ""});
    }
    // accelcal_sha256(text): the SHA-256 the checksums are made of, for the migration that
    // computes those of older rows (schema.cpp, migration 7).
    sqlite3_create_function_v2(db_, "accelcal_sha256", 1, SQLITE_UTF8 | SQLITE_DETERMINISTIC,
                               nullptr, sha256_function, nullptr, nullptr, nullptr);
  }

  // Seconds since the database or its write-ahead log last changed (infinite if neither can
  // be read).
  double seconds_since_written() const {
    double newest = 0.0;
    for (const std::string& f : {path_, path_ + "-wal"}) {
      struct stat st {};
      if (::stat(f.c_str(), &st) == 0) {
        newest =
            std::max(newest, static_cast<double>(st.st_mtim.tv_sec) + st.st_mtim.tv_nsec * 1e-9);
      }
    }
    if (newest == 0.0) return std::numeric_limits<double>::infinity();
    timespec now{};
    ::clock_gettime(CLOCK_REALTIME, &now);
    return static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9 - newest;
  }

  void reopen() {
    sqlite3_close(db_);
    db_ = nullptr;
    open_connection();
    sqlite3_busy_timeout(db_, 10000);
  }

  // The schema version, or -1 while a new database has no version yet.
  int version_or_none() {
    try {
      return schema_version();
    } catch (const Error&) {
      return -1;
    }
  }

  void check_version_read_only() {
    // A database a writer is creating or migrating shows the versions on the way there, one
    // migration per transaction: while its files keep changing, wait for it (as a second writer
    // waits, in open_schema), up to 10 s. An old database, unchanged for longer, is refused at
    // once.
    int version = version_or_none();
    for (int wait = 0; version < kSchemaVersion && wait < 200 && seconds_since_written() < 10.0;
         ++wait) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      reopen();  // a connection that read the file as it stood would not see the writer's work
      version = version_or_none();
    }
    if (version < 0) {
      try {
        version = schema_version();
      } catch (const Error& e) {
        throw Error(e.message() + " (is this an accelcal database?)",
                    SourceLocation{path_, 0, 0, ""});
      }
    }
    if (version != kSchemaVersion) {
      throw Error(
          "the database has schema version " + std::to_string(version) +
              ", this program reads version " + std::to_string(kSchemaVersion) +
              ", and the file is read-only, so it cannot be migrated: open a writable "
              "copy" +
              (version > kSchemaVersion ? std::string(" with a newer accelcal") : std::string()),
          SourceLocation{path_, 0, 0, ""});
    }
  }

  // SQLite's quick check (the pages, not the indexes against their tables): damage found on
  // opening stops the command before it reads a wrong value.
  void quick_check() {
    Statement s(db_, "PRAGMA quick_check", path_);
    std::string problems;
    int n = 0;
    while (s.step()) {
      const std::string t = s.text(0);
      if (t == "ok") break;
      if (++n <= 3) problems += (problems.empty() ? "" : "; ") + t;
    }
    if (n > 0) {
      std::string message = kDamaged;
      message.replace(message.find("{}"), 2, problems + (n > 3 ? "; ..." : ""));
      throw Error(message, SourceLocation{path_, 0, 0, ""});
    }
  }

  sqlite3* db_ = nullptr;
  std::string path_;
  bool read_only_ = false;
};

}  // namespace

std::unique_ptr<Backend> open_sqlite(const std::string& path, Access access) {
  return std::make_unique<SqliteBackend>(path, access);
}

void create_sqlite_at_version(const std::string& path, int version) {
  sqlite3* db = nullptr;
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) {
    sqlite3_close(db);
    throw Error("cannot create the database", SourceLocation{path, 0, 0, ""});
  }
  // The migrations that compute checksums call it (schema 7 and 8).
  sqlite3_create_function_v2(db, "accelcal_sha256", 1, SQLITE_UTF8 | SQLITE_DETERMINISTIC, nullptr,
                             sha256_function, nullptr, nullptr, nullptr);
  std::string sql = "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);";
  for (int v = 0; v < version; ++v) sql += migration_sql(v, Dialect::sqlite);
  sql += set_version_sql(version) + ";";
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err);
  const std::string why = err != nullptr ? err : "";
  sqlite3_free(err);
  sqlite3_close(db);
  if (rc != SQLITE_OK)
    throw Error("cannot create the database: " + why, SourceLocation{path, 0, 0, ""});
}

}  // namespace accelcal::store::detail
