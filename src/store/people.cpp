#include "accelcal/store/people.hpp"

#include <pwd.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdlib>

#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/store/store.hpp"
#include "schema.hpp"

namespace accelcal::store {

namespace {

constexpr std::array<std::pair<Role, std::string_view>, 4> kRoles{{
    {Role::technician, "technician"},
    {Role::reviewer, "reviewer"},
    {Role::approver, "approver"},
    {Role::administrator, "administrator"},
}};

}  // namespace

std::string_view code(Role r) {
  for (const auto& [role, text] : kRoles) {
    if (role == r) return text;
  }
  return "technician";
}

std::optional<Role> parse_role(std::string_view text) {
  for (const auto& [role, name] : kRoles) {
    if (name == text) return role;
  }
  return std::nullopt;
}

std::string roles_text(const std::vector<Role>& roles, std::string_view separator) {
  std::string out;
  for (Role r : roles) out += (out.empty() ? "" : std::string(separator)) + std::string(code(r));
  return out;
}

std::optional<std::vector<Role>> parse_roles_text(std::string_view text, std::string& bad) {
  std::vector<Role> roles;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    std::string_view word = text.substr(from, comma - from);
    while (!word.empty() && word.front() == ' ') word.remove_prefix(1);
    while (!word.empty() && word.back() == ' ') word.remove_suffix(1);
    const auto role = parse_role(word);
    if (!role) {
      bad = std::string(word);
      return std::nullopt;
    }
    if (std::find(roles.begin(), roles.end(), *role) == roles.end()) roles.push_back(*role);
    from = comma + 1;
  }
  return roles;
}

bool User::has(Role r) const {
  return std::find(roles.begin(), roles.end(), r) != roles.end();
}

std::string audit_seal(const AuditEntry& e) {
  std::string text;
  for (const std::string* field : {&e.time_utc, &e.user, &e.action, &e.object, &e.detail,
                                   &e.content_sha256, &e.previous_sha256}) {
    text += std::to_string(field->size()) + ':' + *field + '\n';
  }
  return file::sha256_hex(std::to_string(e.id) + '\n' + text);
}

AuditCheck check_audit_chain(const std::vector<AuditEntry>& entries) {
  AuditCheck c;
  std::string previous;
  long expected_id = 1;
  for (const AuditEntry& e : entries) {
    ++c.entries;
    std::string problem;
    if (e.id != expected_id) {
      problem = "comes after entry " + std::to_string(expected_id - 1) + ": " +
                (e.id > expected_id ? "an entry before it was taken out" : "ids out of order");
    } else if (e.previous_sha256 != previous) {
      problem = "does not follow the entry before it (its previous seal differs)";
    } else if (audit_seal(e) != e.sha256) {
      problem = "was changed after it was written (its seal does not match its fields)";
    }
    if (!problem.empty()) {
      c.ok = false;
      c.first_bad_id = e.id;
      c.problem = problem;
      return c;
    }
    previous = e.sha256;
    expected_id = e.id + 1;
  }
  return c;
}

namespace detail {

AuditEntry seal_next(AuditEntry entry, const std::optional<AuditEntry>& last) {
  entry.id = last ? last->id + 1 : 1;
  entry.previous_sha256 = last ? last->sha256 : "";
  entry.time_utc = utc_now();
  entry.sha256 = audit_seal(entry);
  return entry;
}

std::vector<Role> roles_of(const std::string& stored, const std::string& user,
                           const std::string& location) {
  std::string bad;
  if (auto roles = parse_roles_text(stored, bad)) return *roles;
  throw Error("user " + user + ": the stored roles '" + stored +
                  "' are not technician, reviewer, approver or administrator (the database "
                  "was damaged or changed outside accelcal)",
              SourceLocation{location, 0, 0, "users"});
}

}  // namespace detail

}  // namespace accelcal::store

namespace accelcal::store {

namespace {

// The operating system account this process runs as, for the audit entries of a database
// that has no users yet.
std::string system_account() {
  if (const passwd* pw = ::getpwuid(::geteuid()); pw != nullptr && pw->pw_name != nullptr) {
    return std::string("os:") + pw->pw_name;
  }
  return "os:uid " + std::to_string(::geteuid());
}

}  // namespace

std::string Store::actor() const {
  return actor_.empty() ? system_account() : actor_;
}

std::vector<User> Store::users() const {
  return backend_->users();
}

std::optional<User> Store::user(const std::string& name) const {
  for (User& u : backend_->users()) {
    if (u.name == name) return std::move(u);
  }
  return std::nullopt;
}

void Store::save_user(const User& u, bool create, const std::string& action,
                      const std::string& detail) {
  const SourceLocation where{location_, 0, 0, "users"};
  const bool exists = user(u.name).has_value();
  if (create && exists) {
    throw Error("there is a user " + u.name + " already (a name is never given twice)", where);
  }
  if (!create && !exists) throw Error("no user " + u.name + " in the database", where);
  AuditEntry e;
  e.user = actor();
  e.action = action;
  e.object = "user " + u.name;
  e.detail = detail;
  backend_->save_user(u, create, e);
}

AuditEntry Store::audit(const std::string& action, const std::string& object,
                        const std::string& detail, const std::string& content_sha256) {
  AuditEntry e;
  e.user = actor();
  e.action = action;
  e.object = object;
  e.detail = detail;
  e.content_sha256 = content_sha256;
  return backend_->append_audit(e);
}

Withdrawal Store::withdraw_certificate(const std::string& number, const std::string& reason) {
  const SourceLocation where{location_, 0, 0, "certificates"};
  if (reason.find_first_not_of(" \t\n") == std::string::npos) {
    throw Error("certificate " + number +
                    ": say why it is withdrawn (--reason), as the "
                    "customer and an assessor will read it",
                where);
  }
  if (!certificate(number)) throw Error("certificate " + number + " was never issued here", where);
  if (const auto later = replacement_of(number)) {
    throw Error("certificate " + number + " is replaced by " + later->number +
                    ", the one in force: withdraw that one",
                where);
  }
  if (const auto before = withdrawal_of(number)) {
    throw Error("certificate " + number + " was withdrawn on " + before->withdrawn_utc +
                    " already (" + before->reason + ")",
                where);
  }
  const Withdrawal w{number, utc_now(), actor(), reason};
  AuditEntry e;
  e.user = w.user;
  e.action = "certificate.withdraw";
  e.object = "certificate " + number;
  e.detail = reason;
  backend_->withdraw(w, e);
  return w;
}

RunVoid Store::void_run(long run_id, const std::string& reason) {
  const SourceLocation where{location_, 0, 0, "runs"};
  const std::string name = "run " + std::to_string(run_id);
  if (reason.find_first_not_of(" \t\n") == std::string::npos) {
    throw Error(name + ": say why it is void (--reason), as its history will show it", where);
  }
  const auto r = run(run_id);
  if (!r) throw Error("no " + name + " in the database", where);
  if (r->voided) {
    throw Error(name + " was made void on " + r->voided->voided_utc + " already (" +
                    r->voided->reason + ")",
                where);
  }
  const RunVoid v{run_id, utc_now(), actor(), reason};
  AuditEntry e;
  e.user = v.user;
  e.action = "run.void";
  e.object = name;
  e.detail = reason;
  backend_->void_run(v, e);
  return v;
}

std::optional<Withdrawal> Store::withdrawal_of(const std::string& number) const {
  return backend_->withdrawal(number);
}

std::vector<AuditEntry> Store::audit_trail() const {
  return backend_->audit_entries();
}

Store::AuditStart Store::audit_start() const {
  AuditStart a;
  if (const auto run = backend_->meta("audit_first_run")) {
    char* end = nullptr;
    const long first = std::strtol(run->c_str(), &end, 10);
    if (end == run->c_str() || *end != '\0' || first < 1) {
      throw Error("the stored start of the audit trail '" + *run +
                      "' is not a run number (the database was changed outside accelcal)",
                  SourceLocation{location_, 0, 0, "meta"});
    }
    a.first_run = first;
  }
  a.began_utc = backend_->meta("audit_began_utc").value_or("");
  return a;
}

}  // namespace accelcal::store
