#include "schema.hpp"

#include <cstdint>
#include <iterator>

#include "accelcal/core/error.hpp"

namespace accelcal::store::detail {

namespace {

// Migrations, in order: migration k brings the schema from version k to k + 1. One text for
// both back ends; the few words the dialects spell differently are placeholders:
//   {id}   a table's own key (SQLite: INTEGER PRIMARY KEY AUTOINCREMENT, PostgreSQL: BIGSERIAL)
//   {int}  an integer column (PostgreSQL: BIGINT, 64 bits like SQLite's INTEGER)
//   {real} a double-precision column
//   {seq}  the insertion order of a table without a key: SQLite has it as the implicit rowid,
//          PostgreSQL gets a column seq (rows of a heap table have no order of their own)
// PostgreSQL folds unquoted names to lower case (output_V is output_v there); every query
// leaves them unquoted, so the same names work on both.
const char* const kMigrations[] = {
    R"sql(
CREATE TABLE runs (
  id {id},
  unit TEXT NOT NULL,
  station TEXT NOT NULL,
  plan_file TEXT NOT NULL,
  plan_text TEXT NOT NULL,
  station_text TEXT NOT NULL,
  planned_readings {int} NOT NULL,
  status TEXT NOT NULL,
  reason TEXT NOT NULL DEFAULT '',
  started_utc TEXT NOT NULL,
  ended_utc TEXT NOT NULL DEFAULT '');
CREATE TABLE readings (
  run_id {int} NOT NULL REFERENCES runs(id),
  step {int} NOT NULL,
  repeat {int} NOT NULL,
  angle_deg {real} NOT NULL,
  direction TEXT NOT NULL,
  mounting TEXT NOT NULL,
  sample {int} NOT NULL,
  output_V {real} NOT NULL,
  head_deg {real},
  temperature_C {real},
  time_utc TEXT NOT NULL,
  PRIMARY KEY (run_id, step, sample));
CREATE TABLE events (
  {seq}run_id {int} NOT NULL REFERENCES runs(id),
  time_utc TEXT NOT NULL,
  kind TEXT NOT NULL,
  message TEXT NOT NULL);
CREATE TABLE results (
  run_id {int} NOT NULL REFERENCES runs(id),
  kind TEXT NOT NULL,
  json TEXT NOT NULL,
  PRIMARY KEY (run_id, kind));
)sql",
    // 2: the entities behind a run get tables of their own; runs refer to them. Existing runs
    // are carried over.
    R"sql(
CREATE TABLE units (id {id}, serial TEXT NOT NULL UNIQUE);
CREATE TABLE stations (id {id}, title TEXT NOT NULL, text TEXT NOT NULL UNIQUE);
CREATE TABLE plans (id {id}, file TEXT NOT NULL, text TEXT NOT NULL UNIQUE);
CREATE TABLE instruments (
  {seq}run_id {int} NOT NULL REFERENCES runs(id),
  role TEXT NOT NULL,
  identity TEXT NOT NULL,
  time_utc TEXT NOT NULL);
ALTER TABLE runs ADD COLUMN unit_id {int} REFERENCES units(id);
ALTER TABLE runs ADD COLUMN station_id {int} REFERENCES stations(id);
ALTER TABLE runs ADD COLUMN plan_id {int} REFERENCES plans(id);
INSERT INTO units (serial) SELECT DISTINCT unit FROM runs WHERE true ON CONFLICT DO NOTHING;
INSERT INTO stations (title, text) SELECT station, station_text FROM runs WHERE true
  ON CONFLICT DO NOTHING;
INSERT INTO plans (file, text) SELECT plan_file, plan_text FROM runs WHERE true
  ON CONFLICT DO NOTHING;
UPDATE runs SET
  unit_id = (SELECT id FROM units WHERE serial = runs.unit),
  station_id = (SELECT id FROM stations WHERE text = runs.station_text),
  plan_id = (SELECT id FROM plans WHERE text = runs.plan_text);
CREATE VIEW positions AS
  SELECT run_id, step, repeat, angle_deg, direction, mounting, COUNT(*) AS samples,
         AVG(output_V) AS mean_output_V, AVG(temperature_C) AS temperature_C,
         MIN(time_utc) AS time_utc
  FROM readings GROUP BY run_id, step, repeat, angle_deg, direction, mounting;
)sql",
    // 3: each reading carries the DMM range and integration time it was taken with, as the
    // DMM read them back after its configuration (NULL for imported readings), and a checksum
    // of its values (reading_checksum; NULL for readings stored before); an imported run, the
    // SHA-256 of its file. Leases: which process drives a run, and a station
    // (docs/station-file.md).
    R"sql(
ALTER TABLE runs ADD COLUMN source_sha256 TEXT NOT NULL DEFAULT '';
ALTER TABLE readings ADD COLUMN range_V {real};
ALTER TABLE readings ADD COLUMN nplc {real};
ALTER TABLE readings ADD COLUMN checksum {int};
CREATE TABLE leases (
  name TEXT PRIMARY KEY,
  run_id {int} NOT NULL,
  holder TEXT NOT NULL,
  host TEXT NOT NULL,
  pid {int} NOT NULL,
  heartbeat_utc TEXT NOT NULL);
DROP VIEW positions;
CREATE VIEW positions AS
  SELECT run_id, step, repeat, angle_deg, direction, mounting, COUNT(*) AS samples,
         AVG(output_V) AS mean_output_V, AVG(temperature_C) AS temperature_C,
         MIN(time_utc) AS time_utc, MIN(head_deg) AS head_deg_min, MAX(head_deg) AS head_deg_max,
         MIN(range_V) AS range_V, MIN(nplc) AS nplc
  FROM readings GROUP BY run_id, step, repeat, angle_deg, direction, mounting;
)sql",
    // 4: issued calibration certificates, numbered by a counter per lab (and year, where the
    // lab's numbers count by year) that only ever goes up, so that no number is given twice;
    // a certificate is never changed or deleted once stored (an amendment is a new one naming
    // the number it replaces, ISO/IEC 17025 §7.8.8).
    R"sql(
CREATE TABLE certificate_counters (
  counter TEXT PRIMARY KEY,
  last_sequence {int} NOT NULL);
CREATE TABLE certificates (
  number TEXT PRIMARY KEY,
  counter TEXT NOT NULL,
  sequence_number {int} NOT NULL,
  run_id {int} NOT NULL REFERENCES runs(id),
  replaces TEXT NOT NULL DEFAULT '',
  issued_utc TEXT NOT NULL,
  document TEXT NOT NULL,
  sha256 TEXT NOT NULL,
  UNIQUE (counter, sequence_number));
{immutable certificates}
)sql",
    // 5: the version of accelcal that stored each run (empty for the runs before).
    R"sql(
ALTER TABLE runs ADD COLUMN accelcal_version TEXT NOT NULL DEFAULT '';
)sql",
    // 6: the SHA-256 of a certificate's Digital Calibration Certificate, issued with it (empty
    // for one issued without, and for the certificates before).
    R"sql(
ALTER TABLE certificates ADD COLUMN dcc_sha256 TEXT NOT NULL DEFAULT '';
)sql",
    // 7: the SHA-256 of each stored plan and station file (the copies the analysis reads) and
    // of each stored result, checked on every read; the runs and results stored before get
    // theirs here, once, and the database records that the migration computed them.
    R"sql(
ALTER TABLE runs ADD COLUMN plan_sha256 TEXT NOT NULL DEFAULT '';
ALTER TABLE runs ADD COLUMN station_sha256 TEXT NOT NULL DEFAULT '';
ALTER TABLE results ADD COLUMN sha256 TEXT NOT NULL DEFAULT '';
UPDATE runs SET plan_sha256 = {sha256(plan_text)}, station_sha256 = {sha256(station_text)};
UPDATE results SET sha256 = {sha256(json)};
INSERT INTO meta (key, value) VALUES ('checksums_computed_by', 'the migration to schema 7');
)sql",
    // 8: the SHA-256 of each certificate's stored document, checked where it is read: the page's
    // (schema 4) also changes when a later version makes the page otherwise. The certificates
    // issued before get theirs here, once, with the table unlocked for this update alone.
    R"sql(
ALTER TABLE certificates ADD COLUMN document_sha256 TEXT NOT NULL DEFAULT '';
{unlock certificates}
UPDATE certificates SET document_sha256 = {sha256(document)};
{lock certificates}
INSERT INTO meta (key, value) VALUES ('document_checksums_computed_by', 'the migration to schema 8');
)sql",
    // 9: the lab's users with their roles and password hashes, the audit trail, the
    // certificates withdrawn ([ISO17025] §7.8.8) and the runs made void. A user is disabled, never
    // deleted (the trail names them); an audit entry and a withdrawal are never changed or deleted,
    // and each entry is numbered by its writer from the last (no gaps, unlike a sequence).
    R"sql(
CREATE TABLE users (
  name TEXT PRIMARY KEY,
  full_name TEXT NOT NULL,
  roles TEXT NOT NULL,
  password_hash TEXT NOT NULL,
  active {int} NOT NULL,
  created_utc TEXT NOT NULL);
CREATE TABLE audit (
  id {int} PRIMARY KEY,
  time_utc TEXT NOT NULL,
  user_name TEXT NOT NULL,
  action TEXT NOT NULL,
  object TEXT NOT NULL,
  detail TEXT NOT NULL,
  content_sha256 TEXT NOT NULL,
  previous_sha256 TEXT NOT NULL,
  sha256 TEXT NOT NULL);
CREATE TABLE withdrawals (
  number TEXT PRIMARY KEY REFERENCES certificates(number),
  withdrawn_utc TEXT NOT NULL,
  user_name TEXT NOT NULL,
  reason TEXT NOT NULL);
CREATE TABLE voids (
  run_id {int} PRIMARY KEY REFERENCES runs(id),
  voided_utc TEXT NOT NULL,
  user_name TEXT NOT NULL,
  reason TEXT NOT NULL);
{append only audit}
{append only voids}
{append only withdrawals}
{no delete users}
INSERT INTO meta (key, value) SELECT 'audit_first_run', CAST(COALESCE(MAX(id), 0) + 1 AS TEXT)
  FROM runs;
INSERT INTO meta (key, value) VALUES ('audit_began_utc', {now});
)sql",
};
static_assert(std::size(kMigrations) == kSchemaVersion);

constexpr const char* kAuditRefusal =
    "an audit entry is never changed or deleted: the trail only grows";
constexpr const char* kUserRefusal =
    "a user is never deleted (the audit trail names them): disable it";

// A trigger that refuses `events` (UPDATE, DELETE, or on PostgreSQL UPDATE OR DELETE) on
// `table` with `message`; PostgreSQL's with its function.
std::string refusing_trigger_sql(bool pg, const std::string& table, const std::string& events,
                                 const std::string& message, const std::string& suffix) {
  const std::string name = table + "_refused" + suffix;
  if (pg) {
    return "CREATE FUNCTION " + name +
           "() RETURNS trigger LANGUAGE plpgsql AS $$ BEGIN RAISE "
           "EXCEPTION '" +
           message + "'; END $$;\nCREATE TRIGGER " + name + " BEFORE " + events + " ON " + table +
           " FOR EACH ROW EXECUTE FUNCTION " + name + "();";
  }
  return "CREATE TRIGGER " + name + " BEFORE " + events + " ON " + table +
         " BEGIN SELECT RAISE(ABORT, '" + message + "'); END;";
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

}  // namespace

std::string migration_sql(int from_version, Dialect d) {
  std::string sql = kMigrations[from_version];
  const bool pg = d == Dialect::postgresql;
  replace_all(sql, "{id}", pg ? "BIGSERIAL PRIMARY KEY" : "INTEGER PRIMARY KEY AUTOINCREMENT");
  replace_all(sql, "{int}", pg ? "BIGINT" : "INTEGER");
  replace_all(sql, "{real}", pg ? "DOUBLE PRECISION" : "REAL");
  replace_all(sql, "{seq}", pg ? "seq BIGSERIAL NOT NULL,\n  " : "");
  // SHA-256 in hexadecimal of a text column's UTF-8 bytes: PostgreSQL's own function, SQLite's
  // accelcal_sha256 (registered on every connection, file::sha256_hex).
  for (const char* column : {"plan_text", "station_text", "json", "document"}) {
    replace_all(sql, std::string("{sha256(") + column + ")}",
                pg ? std::string("encode(sha256(convert_to(") + column + ", 'UTF8')), 'hex')"
                   : std::string("accelcal_sha256(") + column + ")");
  }
  // The update trigger taken off for a migration's own update, and put back.
  const std::string no_update =
      pg ? "CREATE TRIGGER certificates_immutable BEFORE UPDATE OR DELETE ON "
           "certificates FOR EACH ROW EXECUTE FUNCTION certificates_immutable();"
         : "CREATE TRIGGER certificates_no_update BEFORE UPDATE ON certificates BEGIN "
           "SELECT RAISE(ABORT, 'an issued certificate is never changed or deleted: "
           "issue an amendment'); END;";
  replace_all(sql, "{unlock certificates}",
              pg ? "DROP TRIGGER certificates_immutable ON certificates;"
                 : "DROP TRIGGER certificates_no_update;");
  replace_all(sql, "{lock certificates}", no_update);
  // A table whose rows may be added, never changed or deleted.
  replace_all(sql, "{immutable certificates}",
              pg ? "CREATE FUNCTION certificates_immutable() RETURNS trigger LANGUAGE plpgsql AS "
                   "$$ BEGIN RAISE EXCEPTION 'an issued certificate is never changed or deleted: "
                   "issue an amendment'; END $$;\n"
                   "CREATE TRIGGER certificates_immutable BEFORE UPDATE OR DELETE ON "
                   "certificates FOR EACH ROW EXECUTE FUNCTION certificates_immutable();"
                 : "CREATE TRIGGER certificates_no_update BEFORE UPDATE ON certificates BEGIN "
                   "SELECT RAISE(ABORT, 'an issued certificate is never changed or deleted: "
                   "issue an amendment'); END;\n"
                   "CREATE TRIGGER certificates_no_delete BEFORE DELETE ON certificates BEGIN "
                   "SELECT RAISE(ABORT, 'an issued certificate is never changed or deleted: "
                   "issue an amendment'); END;");
  const auto refuse = [pg](const std::string& table, const std::string& events,
                           const std::string& message, const std::string& suffix = "") {
    return refusing_trigger_sql(pg, table, events, message, suffix);
  };
  replace_all(sql, "{append only audit}",
              pg ? refuse("audit", "UPDATE OR DELETE", kAuditRefusal)
                 : refuse("audit", "UPDATE", kAuditRefusal) + "\n" +
                       refuse("audit", "DELETE", kAuditRefusal, "_delete"));
  replace_all(sql, "{now}",
              pg ? "to_char(now() AT TIME ZONE 'UTC', 'YYYY-MM-DD\"T\"HH24:MI:SS.MS\"Z\"')"
                 : "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')");
  constexpr const char* kWithdrawalRefusal = "a withdrawal is never changed or taken back";
  replace_all(sql, "{append only withdrawals}",
              pg ? refuse("withdrawals", "UPDATE OR DELETE", kWithdrawalRefusal)
                 : refuse("withdrawals", "UPDATE", kWithdrawalRefusal) + "\n" +
                       refuse("withdrawals", "DELETE", kWithdrawalRefusal, "_delete"));
  constexpr const char* kVoidRefusal = "a void run stays void: its record is never changed";
  replace_all(sql, "{append only voids}",
              pg ? refuse("voids", "UPDATE OR DELETE", kVoidRefusal)
                 : refuse("voids", "UPDATE", kVoidRefusal) + "\n" +
                       refuse("voids", "DELETE", kVoidRefusal, "_delete"));
  replace_all(sql, "{no delete users}", refuse("users", "DELETE", kUserRefusal));
  return sql;
}

std::string set_version_sql(int version) {
  return "INSERT INTO meta (key, value) VALUES ('schema_version', '" + std::to_string(version) +
         "') ON CONFLICT (key) DO UPDATE SET value = excluded.value";
}

std::string issued_before(const std::string& number) {
  return "certificate number " + number +
         " was issued before (a number is never given twice): has the lab's number pattern "
         "changed? Give it a prefix of its own";
}

std::string database_message(const std::string& what, bool disk_full) {
  std::string msg = "database" + what;
  if (disk_full) msg += " (the disk is full: free space, then resume the run)";
  return msg;
}

namespace {

// FNV-1a, 64 bits ([FNV1a]): any change of the hashed bytes changes it but with
// probability 2^-64, which is all a check for damage needs; it is no defence against someone
// who means to change a reading.
struct Fnv1a {
  std::uint64_t h = 14695981039346656037ull;
  Fnv1a& bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    return *this;
  }
  Fnv1a& number(long v) { return bytes(&v, sizeof v); }
  // -0.0 hashes as 0.0: SQLite stores a whole REAL as an integer, so a reading of -0 comes
  // back as 0, the same number.
  Fnv1a& number(double v) {
    const double same = v == 0.0 ? 0.0 : v;
    return bytes(&same, sizeof same);
  }
  Fnv1a& number(const std::optional<double>& v) {
    const char present = v ? 1 : 0;
    bytes(&present, 1);
    return v ? number(*v) : *this;
  }
  Fnv1a& text(const std::string& s) {
    number(static_cast<long>(s.size()));
    return bytes(s.data(), s.size());
  }
};

}  // namespace

long reading_checksum(long run_id, const Reading& r) {
  Fnv1a f;
  f.number(run_id).number(r.step).number(r.repeat).number(r.angle_deg);
  f.text(std::string(model::code(r.direction))).text(std::string(model::code(r.mounting)));
  f.number(r.sample).number(r.output_V).number(r.head_deg);
  f.number(r.temperature_C).text(r.time_utc).number(r.range_V).number(r.nplc);
  return static_cast<long>(f.h);
}

void verify_reading(long run_id, const Reading& r, std::optional<long> stored,
                    const std::string& location) {
  if (stored && *stored != reading_checksum(run_id, r)) {
    throw Error("run " + std::to_string(run_id) + " step " + std::to_string(r.step) + " sample " +
                    std::to_string(r.sample) +
                    ": the stored reading does not match its checksum (the database was "
                    "damaged or changed outside accelcal); restore it from a backup",
                SourceLocation{location, 0, 0, ""});
  }
}

void read_reading_codes(long run_id, Reading& r, const std::string& direction,
                        const std::string& mounting, const std::string& location) {
  const auto d = model::parse_direction(direction);
  const auto m = model::parse_mounting(mounting);
  if (d && m) {
    r.direction = *d;
    r.mounting = *m;
    return;
  }
  throw Error("run " + std::to_string(run_id) + " step " + std::to_string(r.step) + " sample " +
                  std::to_string(r.sample) + ": the stored " +
                  (d ? "mounting '" + mounting + "' is not oa or pa"
                     : "direction '" + direction + "' is not forward or reverse") +
                  " (the database was damaged or changed outside accelcal); restore it from a "
                  "backup",
              SourceLocation{location, 0, 0, ""});
}

RunStatus status_of(const std::string& s) {
  if (s == "interrupted") return RunStatus::interrupted;
  if (s == "complete") return RunStatus::complete;
  if (s == "failed") return RunStatus::failed;
  return RunStatus::running;
}

}  // namespace accelcal::store::detail
