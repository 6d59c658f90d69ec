// The run database's schema, written once for both back ends, and the interface each back end
// implements. Internal to the store module.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "accelcal/store/people.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::store::detail {

enum class Dialect { sqlite, postgresql };

/// The SQL of migration `from_version` (to from_version + 1) in the dialect `d`.
std::string migration_sql(int from_version, Dialect d);

/// The statement that records `version` in the meta table (an upsert both dialects accept).
std::string set_version_sql(int version);

/// The message of a failed database call; a full disk says what to do about it.
std::string database_message(const std::string& what, bool disk_full);

RunStatus status_of(const std::string& s);

/// A checksum of everything stored of a reading (with its run), kept beside it: a value
/// changed by damage to the file, which SQLite's own checks cannot see, is caught on reading.
long reading_checksum(long run_id, const Reading& r);
/// Throws accelcal::Error naming the reading if `stored` (when there is one) does not match.
/// A stored reading's direction and mounting from their text: a text no run writes is a damaged
/// record (accelcal::Error naming the run, step and sample).
void read_reading_codes(long run_id, Reading& r, const std::string& direction,
                        const std::string& mounting, const std::string& location);
void verify_reading(long run_id, const Reading& r, std::optional<long> stored,
                    const std::string& location);

class Backend {
 public:
  virtual ~Backend() = default;
  virtual const char* name() const = 0;
  virtual long create_run(const RunRecord& run) = 0;
  virtual std::vector<long> import_runs(std::span<const ImportedRun> runs) = 0;
  virtual void backup(const std::string& path) = 0;
  virtual void add_readings(long run_id, std::span<const Reading> readings) = 0;
  virtual void set_status(long run_id, RunStatus status, const std::string& reason) = 0;
  virtual void add_event(long run_id, const std::string& kind, const std::string& message) = 0;
  virtual void save_result(long run_id, const std::string& kind, const std::string& json) = 0;
  virtual void record_instrument(long run_id, const std::string& role,
                                 const std::string& identity) = 0;
  virtual std::optional<RunRecord> run(long run_id) = 0;
  virtual std::vector<RunRecord> runs() = 0;
  virtual std::vector<Reading> readings(long run_id) = 0;
  virtual long readings_count(long run_id) = 0;
  virtual long next_step(long run_id) = 0;
  virtual std::vector<Event> events(long run_id) = 0;
  /// The kinds of result stored for a run.
  virtual std::vector<std::string> result_kinds(long run_id) = 0;
  /// A stored result's JSON and the SHA-256 stored with it.
  virtual std::optional<std::pair<std::string, std::string>> result(long run_id,
                                                                    const std::string& kind) = 0;
  virtual std::vector<std::pair<std::string, std::string>> instruments(long run_id) = 0;
  virtual std::vector<std::string> units() = 0;
  virtual Certificate issue_certificate(const Certificate& c,
                                        const std::function<std::string(long)>& number_of,
                                        const std::function<void(Certificate&)>& complete) = 0;
  virtual std::vector<Certificate> certificates() = 0;
  virtual std::optional<Certificate> certificate(const std::string& number) = 0;
  virtual std::optional<Certificate> replacement_of(const std::string& number) = 0;
  virtual std::string integrity_check() = 0;
  virtual int schema_version() = 0;
  virtual bool read_only() const { return false; }
  virtual std::vector<Lease> leases() = 0;
  /// Writes `next` if the lease row of next.name is still `expected` (nothing: no row);
  /// whether it did (a compare-and-swap: two programs cannot both take a lease).
  virtual bool swap_lease(const std::optional<Lease>& expected, const Lease& next) = 0;
  /// Sets the heartbeat if `holder` still holds `name`; whether it does.
  virtual bool renew_lease(const std::string& name, const std::string& holder,
                           const std::string& now_utc) = 0;
  virtual void drop_lease(const std::string& name, const std::string& holder) = 0;
  virtual std::vector<User> users() = 0;
  /// Stores `u` (a new user with `create`, else over the record of that name) and appends
  /// `entry`, in one transaction.
  virtual void save_user(const User& u, bool create, const AuditEntry& entry) = 0;
  /// Appends `entry` after the last one: numbered, timed and sealed (seal_next) inside the
  /// transaction, so that two writers at once make one chain. Returns it as written.
  virtual AuditEntry append_audit(const AuditEntry& entry) = 0;
  virtual std::vector<AuditEntry> audit_entries() = 0;
  /// Stores `w` and appends `entry` in one transaction.
  virtual void withdraw(const Withdrawal& w, const AuditEntry& entry) = 0;
  virtual std::optional<Withdrawal> withdrawal(const std::string& number) = 0;
  virtual void void_run(const RunVoid& v, const AuditEntry& entry) = 0;
  virtual std::vector<RunVoid> voids() = 0;
  /// A value of the meta table (none: no such key).
  virtual std::optional<std::string> meta(const std::string& key) = 0;
};

/// The audit table's columns as AuditEntry has them.
inline constexpr const char* kAuditColumns =
    "id, time_utc, user_name, action, object, detail, content_sha256, previous_sha256, sha256";

/// `entry` as the one after `last` (none: the first): its id, time and seal.
AuditEntry seal_next(AuditEntry entry, const std::optional<AuditEntry>& last);

/// A user's roles as stored ("technician,approver": roles_text with ","); a stored word that
/// is no role is a damaged record (accelcal::Error naming the user).
std::vector<Role> roles_of(const std::string& stored, const std::string& user,
                           const std::string& location);

/// The certificates' columns as Certificate has them, and their order of issue.
inline constexpr const char* kCertificateColumns =
    "number, counter, sequence_number, run_id, replaces, issued_utc, document, sha256, dcc_sha256, "
    "document_sha256";
inline constexpr const char* kCertificateOrder = "issued_utc, counter, sequence_number";

/// Why a certificate cannot take `number`: one was issued with it before.
std::string issued_before(const std::string& number);

/// `location` names the database in messages (a file, or a URL without its password).
std::unique_ptr<Backend> open_sqlite(const std::string& path, Access access);
std::unique_ptr<Backend> open_postgresql(const std::string& url, const std::string& location,
                                         Access access);
void create_sqlite_at_version(const std::string& path, int version);
void create_postgresql_at_version(const std::string& url, const std::string& location, int version);

}  // namespace accelcal::store::detail
