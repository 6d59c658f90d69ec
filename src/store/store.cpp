#include "accelcal/store/store.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>

#include "accelcal/core/error.hpp"
#include "schema.hpp"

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

bool is_postgresql_url(const std::string& location) {
  return location.starts_with("postgresql://") || location.starts_with("postgres://");
}

std::string redacted_location(const std::string& location) {
  if (!is_postgresql_url(location)) return location;
  // scheme://user:password@host...: the password is dropped; so is a password= parameter.
  std::string out = location;
  const std::size_t scheme = out.find("://") + 3;
  const std::size_t at = out.find('@', scheme);
  const std::size_t colon = out.find(':', scheme);
  if (at != std::string::npos && colon != std::string::npos && colon < at)
    out.erase(colon, at - colon);
  const std::size_t pw = out.find("password=");
  if (pw != std::string::npos) {
    const std::size_t end = out.find('&', pw);
    out.replace(pw, (end == std::string::npos ? out.size() : end) - pw, "password=...");
  }
  return out;
}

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

Store::Store(const std::string& location, Access access) : location_(redacted_location(location)) {
  backend_ = is_postgresql_url(location) ? detail::open_postgresql(location, location_, access)
                                         : detail::open_sqlite(location, access);
}

bool Store::read_only() const {
  return backend_->read_only();
}

Store::~Store() = default;

const char* Store::backend() const {
  return backend_->name();
}
std::vector<long> Store::import_runs(std::span<const ImportedRun> runs) {
  return backend_->import_runs(runs);
}

void Store::backup(const std::string& path) const {
  backend_->backup(path);
}

long Store::create_run(const RunRecord& run) {
  return backend_->create_run(run);
}
void Store::add_readings(long run_id, std::span<const Reading> readings) {
  backend_->add_readings(run_id, readings);
}
void Store::set_status(long run_id, RunStatus status, const std::string& reason) {
  backend_->set_status(run_id, status, reason);
}
void Store::add_event(long run_id, const std::string& kind, const std::string& message) {
  backend_->add_event(run_id, kind, message);
}
void Store::save_result(long run_id, const std::string& kind, const std::string& json) {
  backend_->save_result(run_id, kind, json);
}
void Store::record_instrument(long run_id, const std::string& role, const std::string& identity) {
  backend_->record_instrument(run_id, role, identity);
}
std::optional<RunRecord> Store::run(long run_id) const {
  return backend_->run(run_id);
}
std::vector<RunRecord> Store::runs() const {
  return backend_->runs();
}
std::vector<Reading> Store::readings(long run_id) const {
  return backend_->readings(run_id);
}
long Store::readings_count(long run_id) const {
  return backend_->readings_count(run_id);
}
long Store::next_step(long run_id) const {
  return backend_->next_step(run_id);
}
std::vector<Event> Store::events(long run_id) const {
  return backend_->events(run_id);
}
std::optional<std::string> Store::result(long run_id, const std::string& kind) const {
  return backend_->result(run_id, kind);
}
std::vector<std::pair<std::string, std::string>> Store::instruments(long run_id) const {
  return backend_->instruments(run_id);
}
std::vector<std::string> Store::units() const {
  return backend_->units();
}
std::string Store::integrity_check() const {
  std::string out = backend_->integrity_check();
  // The values themselves, against the checksum stored with each reading.
  std::string changed;
  try {
    // Checksums are kept from schema 3 on (a database that is not migrated has none).
    if (backend_->schema_version() != kSchemaVersion) return out;
    for (const RunRecord& r : backend_->runs()) {
      try {
        backend_->readings(r.id);
      } catch (const Error& e) {
        changed += (changed.empty() ? "" : "; ") + e.message();
      }
    }
  } catch (const Error& e) {
    changed += (changed.empty() ? "" : "; ") + ("the runs cannot be read: " + e.message());
  }
  if (changed.empty()) return out;
  return out == "ok" ? changed : out + "; " + changed;
}
int Store::schema_version() const {
  return backend_->schema_version();
}

void create_database_at_version(const std::string& location, int version) {
  if (version < 1 || version > kSchemaVersion)
    throw Error("no schema version " + std::to_string(version));
  if (is_postgresql_url(location)) {
    detail::create_postgresql_at_version(location, redacted_location(location), version);
  } else {
    detail::create_sqlite_at_version(location, version);
  }
}

}  // namespace accelcal::store
