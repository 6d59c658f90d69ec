#include "accelcal/store/store.hpp"
#include "accelcal/core/version.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <limits>
#include <optional>
#include <random>

#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/core/utc.hpp"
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

namespace {

// %XX escapes decoded where they are well formed (a malformed one is kept as written).
std::string percent_decoded(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// Where the password of user:password@host lies in a URL: from the authority's first ':' to an
// '@' (the last before the query, as a user with an unencoded '@' in the password meant it, or
// the first, as libpq reads it). Nothing when the URL has no password there.
struct PasswordSpan {
  std::size_t colon, first_at, last_at;
};

std::optional<PasswordSpan> password_span(const std::string& url) {
  const std::size_t start = url.find("://") + 3;
  const std::size_t query = url.find('?', start);
  const std::size_t last = url.rfind('@', query == std::string::npos ? std::string::npos : query);
  const std::size_t first = url.find('@', start);
  const std::size_t colon = url.find(':', start);
  if (last == std::string::npos || last <= start || colon == std::string::npos || colon >= first) {
    return std::nullopt;
  }
  return PasswordSpan{colon, first, last};
}

}  // namespace

std::vector<std::string> url_secrets(const std::string& url) {
  std::vector<std::string> out;
  if (!is_postgresql_url(url)) return out;
  auto add = [&out](const std::string& s) {
    if (s.empty()) return;
    out.push_back(s);
    const std::string d = percent_decoded(s);
    if (d != s) out.push_back(d);
    // A password with an unencoded '/', '?' or '#' ends the authority early for libpq, which
    // then quotes a piece of it (as a port, say): each piece of four or more characters too.
    std::size_t from = 0;
    for (std::size_t i = 0; i <= s.size(); ++i) {
      if (i == s.size() || s[i] == '/' || s[i] == '?' || s[i] == '#') {
        if (i - from >= 4 && i - from < s.size()) out.push_back(s.substr(from, i - from));
        from = i + 1;
      }
    }
  };
  // Up to the last '@' as the user meant it, to the first as libpq reads it; both, and what
  // lies between (which libpq then takes for the host), are secrets.
  if (const auto p = password_span(url)) {
    add(url.substr(p->colon + 1, p->last_at - p->colon - 1));
    add(url.substr(p->colon + 1, p->first_at - p->colon - 1));
    if (p->first_at < p->last_at) add(url.substr(p->first_at + 1, p->last_at - p->first_at - 1));
  }
  // Every password= parameter (there may be more than one).
  for (std::size_t p = url.find("password="); p != std::string::npos;
       p = url.find("password=", p + 9)) {
    const std::size_t end = url.find('&', p);
    add(url.substr(p + 9, (end == std::string::npos ? url.size() : end) - p - 9));
  }
  // Longest first, so that a secret containing another is removed whole.
  std::sort(out.begin(), out.end(),
            [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  return out;
}

std::string without_secrets(std::string text, const std::vector<std::string>& secrets) {
  for (const std::string& s : secrets) {
    for (auto at = text.find(s); at != std::string::npos; at = text.find(s, at + 3)) {
      text.replace(at, s.size(), "...");
    }
  }
  return text;
}

std::string redacted_location(const std::string& location) {
  if (!is_postgresql_url(location)) return location;
  std::string out = location;
  // user:password@host becomes user@host.
  if (const auto p = password_span(location)) out.erase(p->colon, p->last_at - p->colon);
  return without_secrets(out, url_secrets(location));
}

std::string utc_now() {
  return utc::format(std::chrono::system_clock::now());
}

Store::Store(const std::string& location, Access access) : location_(redacted_location(location)) {
  backend_ = is_postgresql_url(location) ? detail::open_postgresql(location, location_, access)
                                         : detail::open_sqlite(location, access);
}

bool Store::read_only() const {
  return backend_->read_only();
}

Store::~Store() {
  release_leases();
}

namespace {

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown-host";
  return buf;
}

// Seconds since the epoch of a time utc_now() wrote (2026-12-13T15:52:21.123Z); NaN if it is
// not one.
double utc_seconds(const std::string& t) {
  std::tm tm{};
  int ms = 0;
  if (std::sscanf(t.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d.%3dZ", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &ms) != 7) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return static_cast<double>(::timegm(&tm)) + ms / 1000.0;
}

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string describe(const Lease& l) {
  const double age = now_seconds() - utc_seconds(l.heartbeat_utc);
  return fmt::format("PID {} on {}, heartbeat {:.0f} s ago", l.pid, l.host, std::max(0.0, age));
}

}  // namespace

bool Store::is_live(const Lease& l) const {
  const double age = now_seconds() - utc_seconds(l.heartbeat_utc);
  if (!(age <= kLeaseTimeout_s)) return false;  // also a heartbeat that cannot be read
  // On this host a holder whose PID is gone (killed, crashed) is known dead at once.
  if (l.host == host_name() && ::kill(static_cast<pid_t>(l.pid), 0) != 0 && errno == ESRCH) {
    return false;
  }
  return true;
}

void Store::acquire_lease(const std::string& name, long run_id) {
  if (holder_.empty()) {
    std::random_device rd;
    holder_ = fmt::format("{}:{}:{:08x}{:08x}", host_name(), ::getpid(), rd(), rd());
  }
  for (int attempt = 0; attempt < 20; ++attempt) {
    std::optional<Lease> current;
    for (const Lease& l : backend_->leases()) {
      if (l.name == name) current = l;
    }
    if (current && current->holder != holder_ && is_live(*current)) {
      const std::string what = name.rfind("run:", 0) == 0 ? "run " + name.substr(4)
                                                          : "the station (" + name.substr(8) + ")";
      throw Error(fmt::format("{} is in use by another accelcal run ({}, run {}): one process "
                              "drives a run and a station at a time",
                              what, describe(*current), current->run_id),
                  SourceLocation{location_, 0, 0, "leases"});
    }
    const Lease next{name, run_id, holder_, host_name(), static_cast<long>(::getpid()), utc_now()};
    if (backend_->swap_lease(current, next)) {
      if (std::find(held_.begin(), held_.end(), name) == held_.end()) held_.push_back(name);
      last_renewal_s_ = steady_seconds();
      return;
    }
    // Another program changed the row between our read and our write: look again.
  }
  throw Error("the lease '" + name + "' keeps changing hands: another program is taking it",
              SourceLocation{location_, 0, 0, "leases"});
}

void Store::renew_leases() {
  if (held_.empty() || steady_seconds() - last_renewal_s_ < 2.0) return;
  const std::string now = utc_now();
  for (const std::string& name : held_) {
    if (!backend_->renew_lease(name, holder_, now)) {
      throw Error("the lease '" + name + "' was taken over by another program (no heartbeat for " +
                      format_number(kLeaseTimeout_s) + " s?): this process stops",
                  SourceLocation{location_, 0, 0, "leases"});
    }
  }
  last_renewal_s_ = steady_seconds();
}

void Store::release_leases() noexcept {
  for (const std::string& name : held_) {
    try {
      backend_->drop_lease(name, holder_);
    } catch (...) {
      // The database is gone (a full disk, a lost server): the lease goes stale by itself.
    }
  }
  held_.clear();
}

std::vector<Lease> Store::leases() const {
  return backend_->leases();
}

RunRecord Store::with_lease_status(RunRecord r, const std::vector<Lease>& leases) const {
  if (r.status != RunStatus::running) return r;
  std::optional<Lease> holder;
  for (const Lease& l : leases) {
    if (l.name == "run:" + std::to_string(r.id)) holder = l;
  }
  if (holder && is_live(*holder)) return r;
  r.status = RunStatus::interrupted;
  r.reason = holder ? "the process that ran it is gone (" + describe(*holder) + ")"
                    : "no process is running it (it stopped without saying why)";
  return r;
}

const char* Store::backend() const {
  return backend_->name();
}
namespace {

// A run as it is stored: the accelcal that stored it, and the checksums of its texts.
RunRecord stamped(RunRecord r) {
  if (r.accelcal_version.empty()) r.accelcal_version = version_line();
  r.plan_sha256 = file::sha256_hex(r.plan_text);
  r.station_sha256 = file::sha256_hex(r.station_text);
  return r;
}

// A stored text whose checksum no longer matches: the database was changed under accelcal.
Error changed_record(const std::string& what, const std::string& location) {
  return Error(what +
                   " does not match the checksum stored with it: the database was damaged or "
                   "changed outside accelcal (nothing from it is used); restore it from a backup",
               SourceLocation{location, 0, 0, ""});
}

void verify_run(const RunRecord& r, const std::string& location) {
  // Runs of a database not yet migrated to schema 7 have none (it is read-only here).
  if (!r.plan_sha256.empty() && file::sha256_hex(r.plan_text) != r.plan_sha256) {
    throw changed_record("run " + std::to_string(r.id) + ": its stored plan (runs.plan_text)",
                         location);
  }
  if (!r.station_sha256.empty() && file::sha256_hex(r.station_text) != r.station_sha256) {
    throw changed_record(
        "run " + std::to_string(r.id) + ": its stored station file (runs.station_text)", location);
  }
}

}  // namespace

std::vector<long> Store::import_runs(std::span<const ImportedRun> runs) {
  std::vector<ImportedRun> out(runs.begin(), runs.end());
  for (auto& r : out) r.run = stamped(std::move(r.run));
  const std::vector<long> ids = backend_->import_runs(out);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    audit("run.import", "run " + std::to_string(ids[i]), "unit " + out[i].run.unit,
          out[i].run.source_sha256);
  }
  return ids;
}

void Store::backup(const std::string& path) const {
  backend_->backup(path);
}

long Store::create_run(const RunRecord& run) {
  const RunRecord r = stamped(run);
  const long id = backend_->create_run(r);
  audit("run.start", "run " + std::to_string(id), "unit " + r.unit + ", plan " + r.plan_file,
        r.plan_sha256);
  return id;
}
void Store::add_readings(long run_id, std::span<const Reading> readings) {
  backend_->add_readings(run_id, readings);
}
void Store::set_status(long run_id, RunStatus status, const std::string& reason) {
  backend_->set_status(run_id, status, reason);
  audit(std::string("run.") + to_string(status), "run " + std::to_string(run_id), reason);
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
  auto r = backend_->run(run_id);
  if (r) verify_run(*r, location_);
  if (r && r->status == RunStatus::running)
    r = with_lease_status(std::move(*r), backend_->leases());
  if (r) {
    for (RunVoid& v : backend_->voids()) {
      if (v.run_id == r->id) r->voided = std::move(v);
    }
  }
  return r;
}
std::vector<RunRecord> Store::runs() const {
  std::vector<RunRecord> out = backend_->runs();
  for (const RunRecord& r : out) verify_run(r, location_);
  const std::vector<Lease> leases = backend_->leases();
  for (RunRecord& r : out) r = with_lease_status(std::move(r), leases);
  const std::vector<RunVoid> voids = backend_->voids();
  for (RunRecord& r : out) {
    for (const RunVoid& v : voids) {
      if (v.run_id == r.id) r.voided = v;
    }
  }
  return out;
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
  auto stored = backend_->result(run_id, kind);
  if (!stored) return std::nullopt;
  if (!stored->second.empty() && file::sha256_hex(stored->first) != stored->second) {
    throw changed_record("run " + std::to_string(run_id) + ": its stored result '" + kind + "'",
                         location_);
  }
  return std::move(stored->first);
}
std::vector<std::pair<std::string, std::string>> Store::instruments(long run_id) const {
  return backend_->instruments(run_id);
}
std::vector<std::string> Store::units() const {
  return backend_->units();
}

Certificate Store::issue_certificate(Certificate c,
                                     const std::function<std::string(long)>& number_of,
                                     const std::function<void(Certificate&)>& complete) {
  const SourceLocation where{location_, 0, 0, ""};
  if (c.counter.empty()) throw Error("a certificate needs the counter its number counts in", where);
  if (!run(c.run_id)) {
    throw Error("no run " + std::to_string(c.run_id) + " to issue a certificate of", where);
  }
  if (!c.replaces.empty()) {
    const auto old = certificate(c.replaces);
    if (!old) {
      throw Error("certificate " + c.replaces + " to be replaced was never issued here", where);
    }
    if (old->run_id != c.run_id) {
      throw Error("certificate " + c.replaces + " is of run " + std::to_string(old->run_id) +
                      ", not of run " + std::to_string(c.run_id) +
                      ": an amendment replaces a certificate of the same run",
                  where);
    }
  }
  // The document's checksum is taken as it is stored, after the caller has completed it.
  const auto with_checksum = [&](Certificate& out) {
    if (complete) complete(out);
    out.document_sha256 = file::sha256_hex(out.document);
  };
  const Certificate issued = backend_->issue_certificate(c, number_of, with_checksum);
  audit("certificate.issue", "certificate " + issued.number,
        "run " + std::to_string(issued.run_id) +
            (issued.replaces.empty() ? "" : ", replaces " + issued.replaces),
        issued.sha256);
  return issued;
}

std::vector<Certificate> Store::certificates() const {
  return backend_->certificates();
}

std::optional<Certificate> Store::certificate(const std::string& number) const {
  return backend_->certificate(number);
}

std::optional<Certificate> Store::replacement_of(const std::string& number) const {
  return backend_->replacement_of(number);
}
std::string Store::integrity_check() const {
  std::string out = backend_->integrity_check();
  // The values themselves, against the checksum stored with each reading.
  std::string changed;
  try {
    // Checksums are kept from schema 3 on (a database that is not migrated has none).
    if (backend_->schema_version() != kSchemaVersion) return out;
    for (const RunRecord& r : backend_->runs()) {
      const auto note = [&](const Error& e) {
        changed += (changed.empty() ? "" : "; ") + e.message();
      };
      try {
        verify_run(r, location_);
      } catch (const Error& e) {
        note(e);
      }
      try {
        backend_->readings(r.id);
      } catch (const Error& e) {
        note(e);
      }
      for (const std::string& kind : backend_->result_kinds(r.id)) {
        try {
          (void)result(r.id, kind);
        } catch (const Error& e) {
          note(e);
        }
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
