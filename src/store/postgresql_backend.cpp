// The PostgreSQL back end (libpqxx): the shared database of a lab with several stations.
// Every write is its own transaction at READ COMMITTED, the server's default; the schema is
// migrated under an advisory lock so that two programs opening a new database do not both
// migrate it.
#include <pqxx/pqxx>

#include <charconv>

#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "postgresql_module.hpp"
#include "schema.hpp"

namespace accelcal::store::detail {

namespace {

// Any number will do as long as no other program of the lab's uses it for its own lock.
constexpr long kMigrationLock = 0x61636365;  // "acce"

// SQLSTATE class 53 is insufficient resources; 53100 is disk_full.
bool is_full(const pqxx::sql_error& e) {
  return e.sqlstate() == "53100";
}

// Parameters of one statement as text (NULL for none). Doubles are written in their shortest
// form that reads back to the same bits, so a reading is stored exactly.
class Params {
 public:
  Params& add(long v) { return text(std::to_string(v)); }
  Params& add(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return text(std::string(buf, r.ptr));
  }
  Params& add(const std::string& v) { return text(v); }
  Params& add(const std::optional<double>& v) {
    if (v) return add(*v);
    values_.emplace_back(std::nullopt);
    return *this;
  }
  std::vector<const char*> pointers() const {
    std::vector<const char*> p;
    for (const auto& v : values_) p.push_back(v ? v->c_str() : nullptr);
    return p;
  }

 private:
  Params& text(std::string v) {
    values_.emplace_back(std::move(v));
    return *this;
  }
  std::vector<std::optional<std::string>> values_;
};

pqxx::result exec(pqxx::transaction_base& t, const std::string& sql, const Params& p = {}) {
  const auto ptrs = p.pointers();
  return t.exec_params(sql, pqxx::prepare::make_dynamic_params(ptrs));
}

std::optional<double> optional_real(const pqxx::field& f) {
  if (f.is_null()) return std::nullopt;
  return f.as<double>();
}

RunRecord run_of(const pqxx::row& row) {
  RunRecord r;
  r.id = row[0].as<long>();
  r.unit = row[1].as<std::string>();
  r.station = row[2].as<std::string>();
  r.plan_file = row[3].as<std::string>();
  r.plan_text = row[4].as<std::string>();
  r.station_text = row[5].as<std::string>();
  r.planned_readings = row[6].as<long>();
  r.status = status_of(row[7].as<std::string>());
  r.reason = row[8].as<std::string>();
  r.started_utc = row[9].as<std::string>();
  r.ended_utc = row[10].as<std::string>();
  r.source_sha256 = row[11].as<std::string>();
  r.accelcal_version = row[12].as<std::string>();
  r.plan_sha256 = row[13].as<std::string>();
  r.station_sha256 = row[14].as<std::string>();
  return r;
}

constexpr const char* kRunColumns =
    "id, unit, station, plan_file, plan_text, station_text, planned_readings, status, reason, "
    "started_utc, ended_utc, source_sha256, accelcal_version, plan_sha256, station_sha256";

class PostgresqlBackend final : public Backend {
 private:
  // Runs `body` in a transaction of its own, committed when it returns. Server and connection
  // errors become accelcal::Error naming the database. libpqxx reopens a broken connection
  // when the next transaction begins; the failed call is not repeated: the caller decides (the
  // sequencer stops the run, resumably).
  template <class F>
  auto work(F&& body) {
    return guarded("", [&] {
      pqxx::work t(*connection_);
      auto out = body(t);
      t.commit();
      return out;
    });
  }

  template <class F>
  auto guarded(const std::string& what, F&& body) {
    const std::string prefix = what.empty() ? "" : " " + what;
    try {
      return body();
    } catch (const Error&) {
      throw;
    } catch (const pqxx::sql_error& e) {
      throw Error(database_message(prefix + ": " + shown(e.what()), is_full(e)),
                  SourceLocation{location_, 0, 0, ""});
    } catch (const std::exception& e) {
      throw Error(database_message(prefix + ": " + shown(e.what()), false),
                  SourceLocation{location_, 0, 0, ""});
    }
  }

  // A client message as shown: its first line, without any password of the URL (libpq quotes
  // parts of a URL it cannot parse).
  std::string shown(const std::string& what) const {
    return without_secrets(first_line(what), secrets_);
  }

  static std::string first_line(const std::string& s) {
    std::string line = s.substr(0, s.find('\n'));
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    return line;
  }

  static AuditEntry audit_entry_of(const pqxx::row& r) {
    return AuditEntry{r[0].as<long>(),        r[1].as<std::string>(), r[2].as<std::string>(),
                      r[3].as<std::string>(), r[4].as<std::string>(), r[5].as<std::string>(),
                      r[6].as<std::string>(), r[7].as<std::string>(), r[8].as<std::string>()};
  }

  // Inside transaction `t`: `entry` numbered and sealed after the last one, and written. The
  // table is locked against other writers (not readers) until commit, so that two appends at
  // once cannot both follow the same entry.
  static AuditEntry insert_audit(pqxx::work& t, const AuditEntry& entry) {
    exec(t, "LOCK TABLE audit IN SHARE ROW EXCLUSIVE MODE");
    const auto last =
        exec(t, std::string("SELECT ") + kAuditColumns + " FROM audit ORDER BY id DESC LIMIT 1");
    const AuditEntry e =
        seal_next(entry, last.empty() ? std::nullopt : std::optional(audit_entry_of(last[0])));
    exec(t,
         std::string("INSERT INTO audit (") + kAuditColumns +
             ") VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9)",
         Params{}
             .add(e.id)
             .add(e.time_utc)
             .add(e.user)
             .add(e.action)
             .add(e.object)
             .add(e.detail)
             .add(e.content_sha256)
             .add(e.previous_sha256)
             .add(e.sha256));
    return e;
  }

  long scalar(const char* sql, long run_id) {
    return work([&](pqxx::work& t) { return exec(t, sql, Params{}.add(run_id))[0][0].as<long>(); });
  }

 public:
  PostgresqlBackend(const std::string& url, const std::string& location, Access access)
      : location_(location), secrets_(url_secrets(url)) {
    try {
      guarded("cannot open the database", [&] {
        connection_ = std::make_unique<pqxx::connection>(url);
        return 0;
      });
    } catch (const Error& e) {
      const std::string m = e.message();
      if (m.find("no password supplied") == std::string::npos &&
          m.find("password authentication failed") == std::string::npos) {
        throw;
      }
      // The way to give a password that appears in no command line, no shell history and no
      // message: libpq reads it from the environment or a password file.
      throw Error(m + " (give the password in PGPASSWORD, or in ~/.pgpass or the file PGPASSFILE "
                      "names, rather than in the URL)",
                  SourceLocation{location_, 0, 0, ""});
    }
    if (access != Access::create && !has_tables()) {
      throw Error(
          "the database has no accelcal tables (nothing was created): check the URL, or "
          "make them with accelcal run or accelcal db import",
          SourceLocation{location_, 0, 0, ""});
    }
    if (access == Access::read_only) {
      open_read_only();
    } else {
      open_schema();
    }
  }

  const char* name() const override { return "postgresql"; }

  void backup(const std::string&) override {
    throw Error(
        "a PostgreSQL database is backed up by the server's tools: pg_dump (a consistent "
        "copy while stations write) or the server's base backups",
        SourceLocation{location_, 0, 0, ""});
  }

  int schema_version() override {
    return work([&](pqxx::work& t) {
      const auto r = exec(t, "SELECT value FROM meta WHERE key = 'schema_version'");
      return r.empty() ? 0 : std::stoi(r[0][0].as<std::string>());
    });
  }

  static long insert_run(pqxx::work& t, const RunRecord& r) {
    // A unit, station or plan another station is inserting at the same moment: ON CONFLICT
    // waits for its transaction and then finds the row, so both runs refer to one.
    exec(t, "INSERT INTO units (serial) VALUES ($1) ON CONFLICT DO NOTHING", Params{}.add(r.unit));
    exec(t, "INSERT INTO stations (title, text) VALUES ($1, $2) ON CONFLICT DO NOTHING",
         Params{}.add(r.station).add(r.station_text));
    exec(t, "INSERT INTO plans (file, text) VALUES ($1, $2) ON CONFLICT DO NOTHING",
         Params{}.add(r.plan_file).add(r.plan_text));
    Params p;
    p.add(r.unit).add(r.station).add(r.plan_file).add(r.plan_text).add(r.station_text);
    p.add(r.planned_readings).add(std::string(to_string(r.status))).add(r.reason);
    p.add(r.started_utc.empty() ? utc_now() : r.started_utc).add(r.source_sha256);
    p.add(r.accelcal_version).add(r.plan_sha256).add(r.station_sha256);
    const auto out =
        exec(t,
             "INSERT INTO runs (unit, station, plan_file, plan_text, station_text, "
             "planned_readings, status, reason, started_utc, unit_id, station_id, plan_id, "
             "source_sha256, accelcal_version, plan_sha256, station_sha256) "
             "VALUES ($1,$2,$3,$4,$5,$6,$7,$8,$9, (SELECT id FROM units WHERE serial = $1), "
             "(SELECT id FROM stations WHERE text = $5), (SELECT id FROM plans WHERE text = $4), "
             "$10, $11, $12, $13) RETURNING id",
             p);
    return out[0][0].as<long>();
  }

  static void insert_readings(pqxx::work& t, long run_id, std::span<const Reading> readings) {
    // Few statements for the position: one round trip per kRows samples, not one per sample
    // (a statement takes at most 65535 parameters, 14 a sample), all in one transaction.
    constexpr std::size_t kRows = 2000;
    constexpr int kColumns = 14;
    for (std::size_t first = 0; first < readings.size(); first += kRows) {
      std::string sql =
          "INSERT INTO readings (run_id, step, repeat, angle_deg, direction, mounting, sample, "
          "output_V, head_deg, temperature_C, time_utc, range_V, nplc, checksum) VALUES ";
      Params p;
      int n = 0;
      for (Reading r : readings.subspan(first, std::min(kRows, readings.size() - first))) {
        if (r.time_utc.empty()) r.time_utc = utc_now();
        sql += n == 0 ? "(" : ", (";
        for (int c = 0; c < kColumns; ++c) sql += (c == 0 ? "$" : ", $") + std::to_string(++n);
        sql += ")";
        p.add(run_id).add(r.step).add(r.repeat).add(r.angle_deg);
        p.add(std::string(model::code(r.direction)))
            .add(std::string(model::code(r.mounting)))
            .add(r.sample)
            .add(r.output_V)
            .add(r.head_deg)
            .add(r.temperature_C);
        p.add(r.time_utc).add(r.range_V).add(r.nplc).add(reading_checksum(run_id, r));
      }
      exec(t, sql, p);
    }
  }

  long create_run(const RunRecord& r) override {
    return work([&](pqxx::work& t) { return insert_run(t, r); });
  }

  void add_readings(long run_id, std::span<const Reading> readings) override {
    if (readings.empty()) return;
    work([&](pqxx::work& t) {
      insert_readings(t, run_id, readings);
      return 0;
    });
  }

  std::vector<long> import_runs(std::span<const ImportedRun> runs) override {
    return work([&](pqxx::work& t) {
      std::vector<long> ids;
      for (const ImportedRun& r : runs) {
        ids.push_back(insert_run(t, r.run));
        if (!r.readings.empty()) insert_readings(t, ids.back(), r.readings);
      }
      return ids;
    });
  }

  void set_status(long run_id, RunStatus status, const std::string& reason) override {
    work([&](pqxx::work& t) {
      exec(t, "UPDATE runs SET status = $1, reason = $2, ended_utc = $3 WHERE id = $4",
           Params{}
               .add(std::string(to_string(status)))
               .add(reason)
               .add(status == RunStatus::running ? std::string() : utc_now())
               .add(run_id));
      return 0;
    });
  }

  void add_event(long run_id, const std::string& kind, const std::string& message) override {
    work([&](pqxx::work& t) {
      exec(t, "INSERT INTO events (run_id, time_utc, kind, message) VALUES ($1, $2, $3, $4)",
           Params{}.add(run_id).add(utc_now()).add(kind).add(message));
      return 0;
    });
  }

  std::vector<Lease> leases() override {
    return work([&](pqxx::work& t) {
      std::vector<Lease> out;
      for (const auto& row : exec(
               t,
               "SELECT name, run_id, holder, host, pid, heartbeat_utc FROM leases ORDER BY name")) {
        out.push_back({row[0].as<std::string>(), row[1].as<long>(), row[2].as<std::string>(),
                       row[3].as<std::string>(), row[4].as<long>(), row[5].as<std::string>()});
      }
      return out;
    });
  }

  bool swap_lease(const std::optional<Lease>& expected, const Lease& n) override {
    return work([&](pqxx::work& t) {
      const pqxx::result r =
          expected
              ? exec(t,
                     "UPDATE leases SET run_id = $1, holder = $2, host = $3, pid = $4, "
                     "heartbeat_utc = $5 WHERE name = $6 AND holder = $7 AND "
                     "heartbeat_utc = $8",
                     Params{}
                         .add(n.run_id)
                         .add(n.holder)
                         .add(n.host)
                         .add(n.pid)
                         .add(n.heartbeat_utc)
                         .add(n.name)
                         .add(expected->holder)
                         .add(expected->heartbeat_utc))
              : exec(t,
                     "INSERT INTO leases (name, run_id, holder, host, pid, heartbeat_utc) "
                     "VALUES ($1, $2, $3, $4, $5, $6) ON CONFLICT (name) DO NOTHING",
                     Params{}.add(n.name).add(n.run_id).add(n.holder).add(n.host).add(n.pid).add(
                         n.heartbeat_utc));
      return r.affected_rows() == 1;
    });
  }

  bool renew_lease(const std::string& name, const std::string& holder,
                   const std::string& now_utc) override {
    return work([&](pqxx::work& t) {
      return exec(t, "UPDATE leases SET heartbeat_utc = $1 WHERE name = $2 AND holder = $3",
                  Params{}.add(now_utc).add(name).add(holder))
                 .affected_rows() == 1;
    });
  }

  void drop_lease(const std::string& name, const std::string& holder) override {
    work([&](pqxx::work& t) {
      exec(t, "DELETE FROM leases WHERE name = $1 AND holder = $2", Params{}.add(name).add(holder));
      return 0;
    });
  }

  void save_result(long run_id, const std::string& kind, const std::string& json) override {
    work([&](pqxx::work& t) {
      exec(t,
           "INSERT INTO results (run_id, kind, json, sha256) VALUES ($1, $2, $3, $4) "
           "ON CONFLICT (run_id, kind) DO UPDATE SET json = excluded.json, "
           "sha256 = excluded.sha256",
           Params{}.add(run_id).add(kind).add(json).add(file::sha256_hex(json)));
      return 0;
    });
  }

  void record_instrument(long run_id, const std::string& role,
                         const std::string& identity) override {
    work([&](pqxx::work& t) {
      exec(t, "INSERT INTO instruments (run_id, role, identity, time_utc) VALUES ($1, $2, $3, $4)",
           Params{}.add(run_id).add(role).add(identity).add(utc_now()));
      return 0;
    });
  }

  std::optional<RunRecord> run(long run_id) override {
    return work([&](pqxx::work& t) -> std::optional<RunRecord> {
      const auto r = exec(t, std::string("SELECT ") + kRunColumns + " FROM runs WHERE id = $1",
                          Params{}.add(run_id));
      if (r.empty()) return std::nullopt;
      return run_of(r[0]);
    });
  }

  std::vector<RunRecord> runs() override {
    return work([&](pqxx::work& t) {
      std::vector<RunRecord> out;
      for (const auto& row :
           exec(t, std::string("SELECT ") + kRunColumns + " FROM runs ORDER BY id"))
        out.push_back(run_of(row));
      return out;
    });
  }

  std::vector<Reading> readings(long run_id) override {
    return work([&](pqxx::work& t) {
      std::vector<Reading> out;
      const auto rows = exec(t,
                             "SELECT step, repeat, angle_deg, direction, mounting, sample, "
                             "output_V, head_deg, temperature_C, time_utc, range_V, nplc, checksum "
                             "FROM readings "
                             "WHERE run_id = $1 ORDER BY step, sample",
                             Params{}.add(run_id));
      for (const auto& row : rows) {
        Reading r;
        r.step = row[0].as<long>();
        r.repeat = row[1].as<long>();
        r.angle_deg = row[2].as<double>();
        r.sample = row[5].as<long>();
        read_reading_codes(run_id, r, row[3].as<std::string>(), row[4].as<std::string>(),
                           location_);
        r.output_V = row[6].as<double>();
        r.head_deg = optional_real(row[7]);
        r.temperature_C = optional_real(row[8]);
        r.time_utc = row[9].as<std::string>();
        r.range_V = optional_real(row[10]);
        r.nplc = optional_real(row[11]);
        verify_reading(run_id, r,
                       row[12].is_null() ? std::nullopt : std::optional<long>(row[12].as<long>()),
                       location_);
        out.push_back(std::move(r));
      }
      return out;
    });
  }

  long readings_count(long run_id) override {
    return scalar("SELECT COUNT(*) FROM readings WHERE run_id = $1", run_id);
  }

  long next_step(long run_id) override {
    return scalar("SELECT COALESCE(MAX(step) + 1, 0) FROM readings WHERE run_id = $1", run_id);
  }

  std::vector<Event> events(long run_id) override {
    return work([&](pqxx::work& t) {
      std::vector<Event> out;
      for (const auto& row : exec(t,
                                  "SELECT time_utc, kind, message FROM events WHERE run_id = $1 "
                                  "ORDER BY seq",
                                  Params{}.add(run_id)))
        out.push_back(
            {row[0].as<std::string>(), row[1].as<std::string>(), row[2].as<std::string>()});
      return out;
    });
  }

  std::vector<std::string> result_kinds(long run_id) override {
    return work([&](pqxx::work& t) {
      std::vector<std::string> out;
      for (const auto& r : exec(t, "SELECT kind FROM results WHERE run_id = $1 ORDER BY kind",
                                Params{}.add(run_id))) {
        out.push_back(r[0].as<std::string>());
      }
      return out;
    });
  }

  std::optional<std::pair<std::string, std::string>> result(long run_id,
                                                            const std::string& kind) override {
    using Stored = std::optional<std::pair<std::string, std::string>>;
    return work([&](pqxx::work& t) -> Stored {
      const auto r = exec(t, "SELECT json, sha256 FROM results WHERE run_id = $1 AND kind = $2",
                          Params{}.add(run_id).add(kind));
      if (r.empty()) return std::nullopt;
      return std::pair(r[0][0].as<std::string>(), r[0][1].as<std::string>());
    });
  }

  std::vector<std::pair<std::string, std::string>> instruments(long run_id) override {
    return work([&](pqxx::work& t) {
      std::vector<std::pair<std::string, std::string>> out;
      for (const auto& row : exec(t,
                                  "SELECT role, identity FROM instruments WHERE run_id = $1 "
                                  "ORDER BY seq",
                                  Params{}.add(run_id)))
        out.emplace_back(row[0].as<std::string>(), row[1].as<std::string>());
      return out;
    });
  }

  static Certificate certificate_of(const pqxx::row& r) {
    return Certificate{r[0].as<std::string>(),
                       r[1].as<std::string>(),
                       r[2].as<long>(),
                       r[3].as<long>(),
                       r[4].as<std::string>(),
                       r[5].as<std::string>(),
                       r[6].as<std::string>(),
                       r[7].as<std::string>(),
                       r[8].as<std::string>(),
                       r[9].as<std::string>(),
                       false,
                       {}};
  }

  // The counter's row is locked by the upsert until the transaction ends: a second process
  // issuing at once waits there and then takes the next value.
  Certificate issue_certificate(const Certificate& c,
                                const std::function<std::string(long)>& number_of,
                                const std::function<void(Certificate&)>& complete) override {
    return work([&](pqxx::work& t) {
      Certificate out = c;
      out.sequence =
          exec(t,
               "INSERT INTO certificate_counters (counter, last_sequence) VALUES ($1, 1) "
               "ON CONFLICT (counter) DO UPDATE SET last_sequence = "
               "certificate_counters.last_sequence + 1 RETURNING last_sequence",
               Params{}.add(c.counter))[0][0]
              .as<long>();
      if (c.replaces_latest) {
        // The counter's row is locked until commit: a second issuer waits above for the first.
        out.replaces.clear();
        for (const auto& r : exec(t,
                                  std::string("SELECT number, sha256 FROM certificates WHERE "
                                              "run_id = $1 ORDER BY ") +
                                      kCertificateOrder,
                                  Params{}.add(c.run_id))) {
          out.replaces = r[0].as<std::string>();
          out.replaced_sha256 = r[1].as<std::string>();
        }
      }
      out.number = number_of(out.sequence);
      if (!exec(t, "SELECT 1 FROM certificates WHERE number = $1", Params{}.add(out.number))
               .empty()) {
        throw Error(issued_before(out.number), SourceLocation{location_, 0, 0, ""});
      }
      out.issued_utc = utc_now();
      if (complete) complete(out);
      exec(t,
           "INSERT INTO certificates (number, counter, sequence_number, run_id, replaces, "
           "issued_utc, document, sha256, dcc_sha256, document_sha256) "
           "VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10)",
           Params{}
               .add(out.number)
               .add(out.counter)
               .add(out.sequence)
               .add(out.run_id)
               .add(out.replaces)
               .add(out.issued_utc)
               .add(out.document)
               .add(out.sha256)
               .add(out.dcc_sha256)
               .add(out.document_sha256));
      return out;
    });
  }

  std::vector<User> users() override {
    return work([&](pqxx::work& t) {
      std::vector<User> out;
      for (const auto& r : exec(t,
                                "SELECT name, full_name, roles, password_hash, active, "
                                "created_utc FROM users ORDER BY name")) {
        const auto name = r[0].as<std::string>();
        out.push_back(User{name, r[1].as<std::string>(),
                           roles_of(r[2].as<std::string>(), name, location_),
                           r[3].as<std::string>(), r[4].as<long>() != 0, r[5].as<std::string>()});
      }
      return out;
    });
  }

  void save_user(const User& u, bool create, const AuditEntry& entry) override {
    work([&](pqxx::work& t) {
      exec(t,
           create ? "INSERT INTO users (full_name, roles, password_hash, active, created_utc, "
                    "name) VALUES ($1, $2, $3, $4, $5, $6)"
                  : "UPDATE users SET full_name = $1, roles = $2, password_hash = $3, "
                    "active = $4, created_utc = $5 WHERE name = $6",
           Params{}
               .add(u.full_name)
               .add(roles_text(u.roles, ","))
               .add(u.password_hash)
               .add(u.active ? 1L : 0L)
               .add(u.created_utc)
               .add(u.name));
      insert_audit(t, entry);
      return 0;
    });
  }

  AuditEntry append_audit(const AuditEntry& entry) override {
    return work([&](pqxx::work& t) { return insert_audit(t, entry); });
  }

  void withdraw(const Withdrawal& w, const AuditEntry& entry) override {
    work([&](pqxx::work& t) {
      exec(t,
           "INSERT INTO withdrawals (number, withdrawn_utc, user_name, reason) "
           "VALUES ($1, $2, $3, $4)",
           Params{}.add(w.number).add(w.withdrawn_utc).add(w.user).add(w.reason));
      insert_audit(t, entry);
      return 0;
    });
  }

  std::optional<Withdrawal> withdrawal(const std::string& number) override {
    return work([&](pqxx::work& t) -> std::optional<Withdrawal> {
      const auto r = exec(t,
                          "SELECT number, withdrawn_utc, user_name, reason FROM withdrawals "
                          "WHERE number = $1",
                          Params{}.add(number));
      if (r.empty()) return std::nullopt;
      return Withdrawal{r[0][0].as<std::string>(), r[0][1].as<std::string>(),
                        r[0][2].as<std::string>(), r[0][3].as<std::string>()};
    });
  }

  void void_run(const RunVoid& v, const AuditEntry& entry) override {
    work([&](pqxx::work& t) {
      exec(t, "INSERT INTO voids (run_id, voided_utc, user_name, reason) VALUES ($1, $2, $3, $4)",
           Params{}.add(v.run_id).add(v.voided_utc).add(v.user).add(v.reason));
      insert_audit(t, entry);
      return 0;
    });
  }

  std::vector<RunVoid> voids() override {
    return work([&](pqxx::work& t) {
      std::vector<RunVoid> out;
      for (const auto& r :
           exec(t, "SELECT run_id, voided_utc, user_name, reason FROM voids ORDER BY run_id")) {
        out.push_back(RunVoid{r[0].as<long>(), r[1].as<std::string>(), r[2].as<std::string>(),
                              r[3].as<std::string>()});
      }
      return out;
    });
  }

  std::optional<std::string> meta(const std::string& key) override {
    return work([&](pqxx::work& t) -> std::optional<std::string> {
      const auto r = exec(t, "SELECT value FROM meta WHERE key = $1", Params{}.add(key));
      if (r.empty()) return std::nullopt;
      return r[0][0].as<std::string>();
    });
  }

  std::vector<AuditEntry> audit_entries() override {
    return work([&](pqxx::work& t) {
      std::vector<AuditEntry> out;
      for (const auto& r :
           exec(t, std::string("SELECT ") + kAuditColumns + " FROM audit ORDER BY id")) {
        out.push_back(audit_entry_of(r));
      }
      return out;
    });
  }

  std::vector<Certificate> certificates() override {
    return work([&](pqxx::work& t) {
      std::vector<Certificate> out;
      for (const auto& r : exec(t, std::string("SELECT ") + kCertificateColumns +
                                       " FROM certificates ORDER BY " + kCertificateOrder)) {
        out.push_back(certificate_of(r));
      }
      return out;
    });
  }

  std::optional<Certificate> certificate(const std::string& number) override {
    return work([&](pqxx::work& t) -> std::optional<Certificate> {
      const auto r = exec(
          t, std::string("SELECT ") + kCertificateColumns + " FROM certificates WHERE number = $1",
          Params{}.add(number));
      if (r.empty()) return std::nullopt;
      return certificate_of(r[0]);
    });
  }

  std::optional<Certificate> replacement_of(const std::string& number) override {
    return work([&](pqxx::work& t) -> std::optional<Certificate> {
      const auto r = exec(t,
                          std::string("SELECT ") + kCertificateColumns +
                              " FROM certificates WHERE replaces = $1 ORDER BY " +
                              kCertificateOrder + " LIMIT 1",
                          Params{}.add(number));
      if (r.empty()) return std::nullopt;
      return certificate_of(r[0]);
    });
  }

  std::vector<std::string> units() override {
    return work([&](pqxx::work& t) {
      std::vector<std::string> out;
      for (const auto& row : exec(t, "SELECT serial FROM units ORDER BY id"))
        out.push_back(row[0].as<std::string>());
      return out;
    });
  }

  // The server keeps its pages consistent itself (its own checks, amcheck, need a superuser);
  // what is checked here is the store's own invariants: every reading belongs to a run, a run's
  // positions are stored in order with none missing before the last (the sequencer writes
  // them so, each in one transaction), and each position's samples are numbered 0..n-1.
  std::string integrity_check() override {
    return work([&](pqxx::work& t) {
      std::string out;
      const long orphans = exec(t,
                                "SELECT COUNT(*) FROM readings r LEFT JOIN runs ON runs.id = "
                                "r.run_id WHERE runs.id IS NULL")[0][0]
                               .as<long>();
      if (orphans > 0) out += std::to_string(orphans) + " readings without a run";
      for (const auto& row : exec(t,
                                  "SELECT run_id FROM readings GROUP BY run_id "
                                  "HAVING COUNT(DISTINCT step) <> MAX(step) + 1")) {
        out += (out.empty() ? "" : "; ") + std::string("run ") + row[0].as<std::string>() +
               " has a position missing before its last";
      }
      for (const auto& row : exec(t,
                                  "SELECT run_id, step FROM readings GROUP BY run_id, step "
                                  "HAVING MAX(sample) + 1 <> COUNT(*) OR MIN(sample) <> 0")) {
        out += (out.empty() ? "" : "; ") + std::string("run ") + row[0].as<std::string>() +
               " step " + row[1].as<std::string>() + " has samples missing";
      }
      return out.empty() ? std::string("ok") : out;
    });
  }

  bool has_tables() {
    return work([&](pqxx::work& t) {
      return !exec(t,
                   "SELECT 1 FROM information_schema.tables WHERE table_schema = "
                   "current_schema() AND table_name = 'meta'")
                  .empty();
    });
  }

  // A viewer's session: every transaction read-only (the server refuses any write), at this
  // build's schema version, which it does not migrate.
  void open_read_only() {
    const int version = schema_version();
    if (version != kSchemaVersion) {
      throw Error("the database has schema version " + std::to_string(version) +
                      ", this program reads version " + std::to_string(kSchemaVersion) +
                      " and opens it read-only, so it is not migrated: open it once with "
                      "accelcal run or accelcal db import " +
                      (version > kSchemaVersion ? "of a newer accelcal" : "of this version"),
                  SourceLocation{location_, 0, 0, ""});
    }
    work([&](pqxx::work& t) {
      exec(t, "SET SESSION CHARACTERISTICS AS TRANSACTION READ ONLY");
      return 0;
    });
  }

  void open_schema() {
    work([&](pqxx::work& t) {
      // Waits for another program migrating the same database, then sees its work.
      exec(t, "SELECT pg_advisory_xact_lock(" + std::to_string(kMigrationLock) + ")");
      exec(t, "CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
      const auto r = exec(t, "SELECT value FROM meta WHERE key = 'schema_version'");
      int version = r.empty() ? 0 : std::stoi(r[0][0].as<std::string>());
      if (version > kSchemaVersion) {
        throw Error("the database has schema version " + std::to_string(version) +
                        ", newer than this program's " + std::to_string(kSchemaVersion) +
                        ": use a newer accelcal",
                    SourceLocation{location_, 0, 0, ""});
      }
      for (; version < kSchemaVersion; ++version) {
        t.exec(migration_sql(version, Dialect::postgresql));
        t.exec(set_version_sql(version + 1));
      }
      return 0;
    });
  }

 private:
  std::unique_ptr<pqxx::connection> connection_;
  std::string location_;
  std::vector<std::string> secrets_;
};

std::unique_ptr<Backend> open_backend(const std::string& url, const std::string& location,
                                      Access access) {
  return std::make_unique<PostgresqlBackend>(url, location, access);
}

void create_at_version(const std::string& url, const std::string& location, int version) {
  // The back end's constructor would migrate to the newest version; open without it.
  struct Raw {
    static void run(const std::string& u, const std::string& loc, int v) {
      pqxx::connection c(u);
      pqxx::work t(c);
      t.exec("SELECT pg_advisory_xact_lock(" + std::to_string(kMigrationLock) + ")");
      const auto r = t.exec(
          "SELECT COUNT(*) FROM information_schema.tables WHERE table_schema = current_schema()");
      if (r[0][0].as<long>() != 0)
        throw Error("the database is not empty", SourceLocation{loc, 0, 0, ""});
      t.exec("CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
      for (int k = 0; k < v; ++k) t.exec(migration_sql(k, Dialect::postgresql));
      t.exec(set_version_sql(v));
      t.commit();
    }
  };
  try {
    Raw::run(url, location, version);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(std::string("cannot create the database: ") + e.what(),
                SourceLocation{location, 0, 0, ""});
  }
}

}  // namespace

}  // namespace accelcal::store::detail

extern "C" const accelcal::store::detail::PostgresqlModule* accelcal_store_postgresql_module() {
  static const accelcal::store::detail::PostgresqlModule module{
      &accelcal::store::detail::open_backend, &accelcal::store::detail::create_at_version};
  return &module;
}
