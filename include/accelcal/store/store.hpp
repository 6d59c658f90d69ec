// The run database: every reading committed when it is taken, so that a crash, a kill -9 or a
// power cut loses nothing and a run resumes where it stopped. Two back ends with one schema:
// SQLite (a file; WAL journal, full synchronous commits), and PostgreSQL (a server the
// stations of a lab share, named by a postgresql:// URL). The schema carries its version and
// is migrated on open, under a lock, so two programs opening a new database do not both
// migrate it.
// Tables: units, stations and plans (each stored once, runs refer to them), runs (the unit,
// station, plan text as run, planned number of readings, status), instruments (what answered
// *IDN? for each run), readings (one row per sample; the key (run, step, sample) makes a reading
// taken twice impossible), events (faults, retries, interruptions), results (the fit and the
// budget as JSON); the view positions summarises the readings per step.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "accelcal/model/static_model.hpp"
#include "accelcal/store/people.hpp"

namespace accelcal::store {

enum class RunStatus { running, interrupted, complete, failed };
const char* to_string(RunStatus s);

/// A run taken out of a unit's history and of certification, with the reason; its readings
/// stay (issue 40).
struct RunVoid {
  long run_id = 0;
  std::string voided_utc;
  std::string user;
  std::string reason;
};

struct RunRecord {
  long id = 0;
  std::string unit;
  std::string station;  ///< the station file's title
  std::string plan_file;
  std::string plan_text;     ///< the plan as it was run (a resume uses this, not the file)
  std::string station_text;  ///< the station file as it was run
  long planned_readings = 0;
  RunStatus status = RunStatus::running;
  std::string reason;  ///< why it is interrupted or failed
  std::string started_utc;
  std::string ended_utc;
  /// For an imported run: the SHA-256 of the file it came from, so that importing the same
  /// file again is noticed (empty for a measured run).
  std::string source_sha256;
  /// The accelcal that stored the run ("0.1.0 (commit ...)", [ISO17025] §7.11): create_run fills
  /// it in when empty. Empty for runs stored before schema version 5.
  std::string accelcal_version;
  /// SHA-256 of plan_text and of station_text as stored (schema 7; computed for older runs by
  /// the migration): every read checks them, so that a changed stored plan is refused, not
  /// analysed. create_run and import_runs fill them in.
  std::string plan_sha256;
  std::string station_sha256;
  /// Set when the run was made void (Store::void_run); run() and runs() fill it in.
  std::optional<RunVoid> voided;
};

struct Reading {
  long step = 0;    ///< index in the plan's sequence of positions
  long repeat = 1;  ///< the plan's run number
  double angle_deg = 0.0;
  model::Direction direction = model::Direction::forward;
  model::Mounting mounting = model::Mounting::output_axis_along_head;
  long sample = 0;  ///< index within the position's READ?
  double output_V = 0.0;
  std::optional<double> head_deg;       ///< the head's reading of its angle
  std::optional<double> temperature_C;  ///< the chamber's, when there is one
  std::string time_utc;
  std::optional<double> range_V;  ///< the DMM's range as it read it back, V
  std::optional<double> nplc;     ///< the DMM's integration time as it read it back, PLC
};

/// A run and all its readings, as `db import` stores it.
struct ImportedRun {
  RunRecord run;
  std::vector<Reading> readings;
};

/// Who drives a run, or uses a station: one process, named by its holder token, on a host
/// with a PID, alive while its heartbeat is fresh.
struct Lease {
  std::string name;  ///< "run:3", "station:<its instruments>"
  long run_id = 0;
  std::string holder;  ///< unique to the process
  std::string host;
  long pid = 0;
  std::string heartbeat_utc;
};

/// How long a lease stays live without a heartbeat (the holder renews it every few seconds).
inline constexpr double kLeaseTimeout_s = 60.0;

struct Event {
  std::string time_utc;
  std::string kind;  ///< e.g. fault, retry, interrupted, resumed
  std::string message;
};

/// An issued calibration certificate as stored: never changed once written (the database
/// refuses an update or a delete); an amendment is a new certificate naming the one it replaces.
struct Certificate {
  std::string number;   ///< as the lab's pattern makes it, e.g. ACC-2026-0007
  std::string counter;  ///< what its number counts in: a lab, and a year where they count by year
  long sequence = 0;    ///< the counter's value it took, from 1
  long run_id = 0;
  std::string replaces;  ///< the number of the certificate it amends; empty for a first issue
  std::string issued_utc;
  std::string document;    ///< the embedded document (JSON)
  std::string sha256;      ///< of the rendered file
  std::string dcc_sha256;  ///< of its Digital Calibration Certificate; empty when none was issued
  /// Of `document` as stored (schema 8; computed for older certificates by the migration):
  /// what certificate::document_of checks, so that a changed document is refused while a page
  /// made again by a later version may differ in its presentation. issue_certificate fills it.
  std::string document_sha256;
  /// For issue_certificate, not stored: replace the run's latest certificate, as found inside
  /// the issuing transaction (so that issuers at once make one chain, never a fork); `replaces`
  /// and `replaced_sha256` (that certificate's page hash) are then filled in.
  bool replaces_latest = false;
  std::string replaced_sha256;
};

/// How a command opens the database.
enum class Access {
  create,     ///< create it if need be, migrate it (run, import)
  existing,   ///< it must exist (nothing is created for a mistyped name); read-only if the file
              ///< is (list, show, export, fit, report)
  check,      ///< it must exist; opened read-only and without the check on opening, so that a
              ///< damaged database can be examined (db check)
  read_only,  ///< it must exist at this build's schema version; opened read-only whoever may
              ///< write it (no migration, no lease): for a viewer beside a running station (serve)
};

/// The schema version this build writes and reads.
inline constexpr int kSchemaVersion = 9;

namespace detail {
class Backend;
}

/// true for postgresql://... and postgres://... (a libpq connection URL).
bool is_postgresql_url(const std::string& location);
/// The location as messages show it: a URL's password (user:PASSWORD@, password=PASSWORD,
/// escaped or not, however malformed the URL) is replaced by "...".
std::string redacted_location(const std::string& location);
/// The passwords a postgresql:// URL holds, as written and decoded.
std::vector<std::string> url_secrets(const std::string& url);
/// `text` with every occurrence of each secret replaced by "..." (for a client library's
/// message, which may quote the URL it could not parse).
std::string without_secrets(std::string text, const std::vector<std::string>& secrets);

class Store {
 public:
  /// Opens and migrates to kSchemaVersion. `location` is a file name (SQLite) or a
  /// postgresql:// URL (the database must exist; with Access::create its tables are created).
  /// An SQLite file is checked on opening (PRAGMA quick_check). Throws accelcal::Error naming
  /// the database for one that cannot be opened, does not exist (Access::existing), is damaged,
  /// is newer than this build, or is not ours.
  explicit Store(const std::string& location, Access access = Access::create);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  long create_run(const RunRecord& run);
  /// Stores the runs with their readings in one transaction: all of them, or (a full disk,
  /// any error) none. Returns their ids.
  std::vector<long> import_runs(std::span<const ImportedRun> runs);
  /// Copies the database to the new file `path` while it may be in use (SQLite's online
  /// backup API: a consistent copy, the -wal's committed content included). PostgreSQL
  /// databases are backed up by the server's own tools (pg_dump); this throws for them.
  void backup(const std::string& path) const;
  /// Commits the readings in one transaction (all of a position's samples, or none).
  void add_readings(long run_id, std::span<const Reading> readings);
  void set_status(long run_id, RunStatus status, const std::string& reason);
  void add_event(long run_id, const std::string& kind, const std::string& message);
  void save_result(long run_id, const std::string& kind, const std::string& json);
  void record_instrument(long run_id, const std::string& role, const std::string& identity);

  std::optional<RunRecord> run(long run_id) const;
  std::vector<RunRecord> runs() const;
  std::vector<Reading> readings(long run_id) const;
  /// The number of readings of a run.
  long readings_count(long run_id) const;
  /// One past the last step with readings (0 for none): where a run continues.
  long next_step(long run_id) const;
  std::vector<Event> events(long run_id) const;
  std::optional<std::string> result(long run_id, const std::string& kind) const;
  /// (role, identity) of the instruments of a run, in the order recorded.
  std::vector<std::pair<std::string, std::string>> instruments(long run_id) const;
  /// The serial numbers of every unit with a run.
  std::vector<std::string> units() const;

  /// Issues `c` under the next number of its counter, in one transaction: the counter goes up
  /// by one (from 1; two processes issuing at once get consecutive numbers, on both back
  /// ends), `number_of` makes the number of that value, and the certificate is stored with it
  /// and the time of issue, after `complete` (when given) has filled in what depends on them
  /// (the document and the rendered file's hash). Returns it as stored. Throws accelcal::Error
  /// naming the database for an unknown run, a number issued before, or a `replaces` that is
  /// not a certificate of the same run; whatever throws (complete too), nothing is stored and
  /// the counter keeps its value. With c.replaces_latest the run's latest certificate is found
  /// after the counter has moved, in the same transaction: five processes issuing for one run
  /// at once make one original and a chain of four amendments, on both back ends.
  Certificate issue_certificate(Certificate c, const std::function<std::string(long)>& number_of,
                                const std::function<void(Certificate&)>& complete = {});
  /// Every issued certificate, in order of issue.
  std::vector<Certificate> certificates() const;
  std::optional<Certificate> certificate(const std::string& number) const;
  /// The certificate that amends certificate `number` (whose `replaces` names it), if any.
  std::optional<Certificate> replacement_of(const std::string& number) const;

  /// Takes the lease `name` for this process, or throws accelcal::Error naming its holder if
  /// a live one has it. A lease is stale, and is taken over, when its heartbeat is older than
  /// kLeaseTimeout_s or its holder's PID is gone on this host.
  void acquire_lease(const std::string& name, long run_id);
  /// Renews the heartbeat of every lease this Store holds (at most every two seconds);
  /// throws accelcal::Error if one was taken over meanwhile.
  void renew_leases();
  /// Gives up the leases this Store holds (also on destruction).
  void release_leases() noexcept;
  std::vector<Lease> leases() const;
  /// Whether `l` is held by a live process (see acquire_lease).
  bool is_live(const Lease& l) const;

  // The lab's people and the audit trail (accelcal/store/people.hpp; src/store/people.cpp).

  /// Who the audit entries written through this Store name: a user once signed in
  /// (accelcal::access::sign_in sets it), else "os:LOGIN", the operating system account.
  void set_actor(const std::string& name) { actor_ = name; }
  std::string actor() const;
  /// Every user, by name.
  std::vector<User> users() const;
  std::optional<User> user(const std::string& name) const;
  /// Adds `u` (with `create`) or stores its changed record, with its audit entry (`action`,
  /// e.g. "user.add", and `detail`) in the same transaction. Throws accelcal::Error naming the
  /// database for a name taken before (create) or unknown.
  void save_user(const User& u, bool create, const std::string& action, const std::string& detail);
  /// Appends an entry by the actor to the audit trail and returns it as written.
  AuditEntry audit(const std::string& action, const std::string& object,
                   const std::string& detail = "", const std::string& content_sha256 = "");
  /// Withdraws certificate `number` without a replacement, for `reason`, with its audit entry
  /// (one transaction). Throws accelcal::Error naming the database for a certificate never
  /// issued, one replaced (withdraw the one in force), one withdrawn before, or no reason.
  Withdrawal withdraw_certificate(const std::string& number, const std::string& reason);
  std::optional<Withdrawal> withdrawal_of(const std::string& number) const;
  /// Makes run `run_id` void for `reason`, with its audit entry (one transaction): its readings
  /// stay, but no history, comparison or certificate uses it. Throws accelcal::Error naming the
  /// database for an unknown run, one void before, or no reason.
  RunVoid void_run(long run_id, const std::string& reason);
  /// The whole audit trail, in the order written.
  std::vector<AuditEntry> audit_trail() const;
  /// Where the trail began (the migration to schema 9): the first run it records, and the time
  /// from which certificates are recorded. The records before have no entries.
  struct AuditStart {
    long first_run = 1;
    std::string began_utc;
  };
  AuditStart audit_start() const;

  /// Whether the database was opened read-only (an SQLite file the user may not write).
  bool read_only() const;
  /// "ok" or the problems found: every reading against its checksum, and SQLite's PRAGMA
  /// integrity_check; on PostgreSQL (whose server
  /// checks its own pages) the store's invariants: no reading without its run, no position
  /// missing before a run's last, no position with a sample missing.
  std::string integrity_check() const;
  int schema_version() const;
  /// "sqlite" or "postgresql".
  const char* backend() const;
  /// The database as messages name it (a URL without its password).
  const std::string& path() const { return location_; }

 private:
  std::unique_ptr<detail::Backend> backend_;
  std::string location_;
  std::string actor_;              ///< empty: the operating system account
  std::string holder_;             ///< this process's token
  std::vector<std::string> held_;  ///< names of the leases taken
  double last_renewal_s_ = 0.0;    ///< steady clock, s
  /// A run whose status says running but that no live process holds: shown interrupted.
  RunRecord with_lease_status(RunRecord r, const std::vector<Lease>& leases) const;
};

/// For testing migrations: an empty database at an older schema `version` (a new SQLite file,
/// or an existing PostgreSQL database with no tables).
void create_database_at_version(const std::string& location, int version);

/// Now, as ISO 8601 UTC with milliseconds (2026-12-13T15:52:21.123Z).
std::string utc_now();

}  // namespace accelcal::store
