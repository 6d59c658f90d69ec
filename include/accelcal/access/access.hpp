// Who may do what: passwords kept as Argon2id hashes ([RFC9106], by libsodium), signing in,
// and the roles each recorded action needs ([ISO17025] §6.2.6: the personnel authorised for
// each activity). A database with no users works as before users existed, every action
// recorded under the operating system account; once it has one, every recorded action needs a
// signed-in user whose role allows it (docs/users.md).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "accelcal/store/people.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::access {

/// The Argon2id hash of `password` in libsodium's crypto_pwhash_str form (salt and parameters
/// included: 64 MiB, 2 passes, libsodium's "interactive" limits). Throws accelcal::Error when
/// the machine lacks the memory.
std::string hash_password(std::string_view password);

/// Whether `password` is the one `hash` was made of.
bool password_matches(const std::string& hash, std::string_view password);

/// Throws accelcal::Error saying why `password` may not be a user's: fewer than 8 characters
/// ([SP800-63B] §5.1.1.2), or more than 256.
void check_new_password(std::string_view password);

/// The actions that need a role.
enum class Action {
  run,           ///< start or resume a campaign
  import,        ///< import readings
  issue,         ///< issue a certificate
  withdraw,      ///< withdraw a certificate
  void_run,      ///< make a run void
  manage_users,  ///< add, disable, enable a user; set another user's password
};

/// The roles that allow `a` (any one of them).
std::vector<store::Role> roles_for(Action a);
/// "issue a certificate": what `a` is, for messages.
std::string_view describe(Action a);

/// The user `name` signed in with `password`: it must exist, be active and the password match.
/// Throws accelcal::Error naming the user and what is wrong (the same message for an unknown
/// name and a wrong password, so that a message does not tell which names exist).
store::User sign_in(const store::Store& db, const std::string& name, std::string_view password);

/// Before `a` is recorded in `db`: with no users in the database, nothing is needed and `name`
/// must be empty; else `name` signs in (its password from `password`, asked only then) and
/// must hold a role that allows `a`, and db's actor becomes that user. Throws accelcal::Error
/// saying what is missing. Returns the signed-in user (none without users).
std::optional<store::User> authorise(store::Store& db, const std::string& name,
                                     const std::function<std::string()>& password, Action a);

// Users, changed by the actor of `db` (authorise first); each change is in the audit trail.

/// Adds a user. The database's first user must be an administrator (added by the operating
/// system account, as recorded); a name is a letter or digit, then letters, digits and . _ -
/// (at most 64). Throws accelcal::Error saying what is wrong.
void add_user(store::Store& db, const std::string& name, const std::string& full_name,
              const std::vector<store::Role>& roles, std::string_view password);
/// Disables (active false) or enables a user; the last active administrator is never disabled.
void set_active(store::Store& db, const std::string& name, bool active);
/// Sets a user's password (checked by check_new_password).
void set_password(store::Store& db, const std::string& name, std::string_view password);
/// Before a password is set: `acting` is the user `target` itself (any role, signed in with
/// its password) or an administrator. With no users, nothing to change. Throws accelcal::Error.
void authorise_password_change(store::Store& db, const std::string& acting,
                               const std::function<std::string()>& password,
                               const std::string& target);

/// The roles written as the CLI takes them ("technician,approver"); throws accelcal::Error
/// naming a word that is no role.
std::vector<store::Role> parse_roles(const std::string& text);

/// Which entries `audit_of` keeps: those of a run, a certificate or a user (all when empty).
struct AuditFilter {
  std::optional<long> run;
  std::string certificate;
  std::string user;
};
std::vector<store::AuditEntry> audit_of(const std::vector<store::AuditEntry>& entries,
                                        const AuditFilter& filter);

/// The audit trail checked: its chain (store::check_audit_chain), and every issued
/// certificate and every run with the entry that records it (an entry taken off the end of
/// the trail breaks no chain, but leaves a record without its entry).
struct AuditVerification {
  store::AuditCheck chain;
  std::vector<std::string> unrecorded;  ///< "certificate ACC-2026-0001", "run 3"
  bool ok() const { return chain.ok && unrecorded.empty(); }
};
AuditVerification verify_audit(const store::Store& db);

/// The password from the file ACCELCAL_PASSWORD_FILE names (its first line), else typed on the
/// terminal after `prompt` without echo. Throws accelcal::Error when neither is possible (no
/// terminal, as in a script: set ACCELCAL_PASSWORD_FILE).
std::string read_password(const std::string& prompt);

/// A new password: from the file `file` (its first line) when given, else typed twice on the
/// terminal. Checked by check_new_password.
std::string read_new_password(const std::string& file, const std::string& whose);

}  // namespace accelcal::access
