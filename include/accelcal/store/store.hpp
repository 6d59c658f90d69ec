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

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace accelcal::store {

enum class RunStatus { running, interrupted, complete, failed };
const char* to_string(RunStatus s);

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
};

struct Reading {
  long step = 0;    ///< index in the plan's sequence of positions
  long repeat = 1;  ///< the plan's run number
  double angle_deg = 0.0;
  std::string direction;  ///< forward or reverse
  std::string mounting;   ///< oa or pa
  long sample = 0;        ///< index within the position's READ?
  double output_V = 0.0;
  std::optional<double> head_deg;       ///< the head's reading of its angle
  std::optional<double> temperature_C;  ///< the chamber's, when there is one
  std::string time_utc;
  std::optional<double> range_V;  ///< the DMM's range as it read it back, V
  std::optional<double> nplc;     ///< the DMM's integration time as it read it back, PLC
};

struct Event {
  std::string time_utc;
  std::string kind;  ///< e.g. fault, retry, interrupted, resumed
  std::string message;
};

/// The schema version this build writes and reads.
inline constexpr int kSchemaVersion = 3;

namespace detail {
class Backend;
}

/// true for postgresql://... and postgres://... (a libpq connection URL).
bool is_postgresql_url(const std::string& location);
/// The location as messages show it: a URL's password is left out.
std::string redacted_location(const std::string& location);

class Store {
 public:
  /// Opens (creating if need be) and migrates to kSchemaVersion. `location` is a file name
  /// (SQLite) or a postgresql:// URL (the database must exist; its tables are created). Throws
  /// accelcal::Error naming the database for one that cannot be opened, is newer than this
  /// build, or is not ours.
  explicit Store(const std::string& location);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  long create_run(const RunRecord& run);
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

  /// "ok" or the problems found: SQLite's PRAGMA integrity_check; on PostgreSQL (whose server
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
};

/// For testing migrations: an empty database at an older schema `version` (a new SQLite file,
/// or an existing PostgreSQL database with no tables).
void create_database_at_version(const std::string& location, int version);

/// Now, as ISO 8601 UTC with milliseconds (2026-12-13T15:52:21.123Z).
std::string utc_now();

}  // namespace accelcal::store
