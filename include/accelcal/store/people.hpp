// The people who work in a lab and what they did: users with their roles, and the audit trail,
// an append-only list of every action that created or changed a record, each entry sealed
// with the hash of the one before ([ISO17025] §7.5 technical records, §7.11.3 data integrity).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace accelcal::store {

/// What a user may be authorised to do. A user may hold several roles (a small lab's
/// technician may also approve); the permissions are accelcal::access's.
enum class Role {
  technician,     ///< runs campaigns, imports readings, drafts certificates
  reviewer,       ///< checks a draft
  approver,       ///< authorises and issues certificates: a signatory of the lab
  administrator,  ///< users, the lab profile, the inventory
};

std::string_view code(Role r);
std::optional<Role> parse_role(std::string_view code);
/// "technician, approver": the roles joined by `separator` (the database stores them with ",").
std::string roles_text(const std::vector<Role>& roles, std::string_view separator = ", ");
/// The roles of "technician, approver" (blanks around each word ignored, a role named twice
/// kept once); none, with `bad` set to the word, where a word is no role.
std::optional<std::vector<Role>> parse_roles_text(std::string_view text, std::string& bad);

struct User {
  std::string name;       ///< the sign-in name, e.g. "wang.li"
  std::string full_name;  ///< as a certificate prints it
  std::vector<Role> roles;
  /// Argon2id, in libsodium's self-describing crypto_pwhash_str form; never printed or logged.
  std::string password_hash;
  bool active = true;
  std::string created_utc;

  bool has(Role r) const;
};

/// One entry of the audit trail. `sha256` seals every other field with `previous_sha256`, the
/// entry before's seal: an entry changed or taken out breaks the chain at that place.
struct AuditEntry {
  long id = 0;           ///< from 1, in the order written
  std::string time_utc;  ///< when it was written
  /// Who: a user's name, or "os:LOGIN" (the operating system account) in a database that has
  /// no users yet.
  std::string user;
  std::string action;          ///< e.g. "run.start", "certificate.issue", "user.add"
  std::string object;          ///< what it acted on, e.g. "run 3", "user wang.li"
  std::string detail;          ///< what people need to know of it (a reason, the new roles)
  std::string content_sha256;  ///< of what it wrote, where that has a hash (a certificate)
  std::string previous_sha256;
  std::string sha256;
};

/// A certificate withdrawn without a replacement ([ISO17025] §7.8.8): it stays in the database,
/// no longer in force.
struct Withdrawal {
  std::string number;
  std::string withdrawn_utc;
  std::string user;  ///< who withdrew it (the actor)
  std::string reason;
};

/// The seal of `e`: SHA-256 of its id, time, user, action, object, detail, content hash and
/// previous seal, each length-prefixed so that no two entries share a text.
std::string audit_seal(const AuditEntry& e);

/// Where an audit trail does not follow from its start: the first entry whose seal does not
/// match its fields, whose previous_sha256 is not the seal before, or whose id is not one more
/// than the one before (an entry taken out).
struct AuditCheck {
  bool ok = true;
  long entries = 0;  ///< how many were read
  long first_bad_id = 0;
  std::string problem;
};

AuditCheck check_audit_chain(const std::vector<AuditEntry>& entries);

}  // namespace accelcal::store
