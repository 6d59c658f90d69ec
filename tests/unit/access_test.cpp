// Passwords, roles and the audit trail's filters (accelcal::access).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "accelcal/access/access.hpp"
#include "accelcal/core/error.hpp"

namespace accelcal::access {
namespace {

using store::AuditEntry;
using store::Role;

// libsodium's Argon2id string (RFC 9106): self-describing, salted (two hashes of one password
// differ), matched by the password alone.
TEST(Access, PasswordsAreArgon2idHashes) {
  const std::string h = hash_password("correct horse");
  EXPECT_EQ(h.rfind("$argon2id$", 0), 0u) << h;
  EXPECT_NE(h, hash_password("correct horse"));
  EXPECT_TRUE(password_matches(h, "correct horse"));
  EXPECT_FALSE(password_matches(h, "correct horsE"));
  EXPECT_FALSE(password_matches("not a hash", "correct horse"));
  EXPECT_THROW(check_new_password("7 chars"), Error);
  EXPECT_NO_THROW(check_new_password("8 chars!"));
}

TEST(Access, RolesAreWrittenWithCommas) {
  EXPECT_EQ(parse_roles("technician, approver,technician"),
            (std::vector<Role>{Role::technician, Role::approver}));
  EXPECT_THROW(parse_roles("technician,signer"), Error);
  EXPECT_THROW(parse_roles(""), Error);
}

// A run's filter keeps its own entries and its certificates', not those of run 12 for run 1.
TEST(Access, AuditFilterOfARunIsThatRunAlone) {
  const std::vector<AuditEntry> trail{
      {1, "", "u", "run.start", "run 1", "unit A", "", "", ""},
      {2, "", "u", "run.start", "run 12", "unit B", "", "", ""},
      {3, "", "u", "certificate.issue", "certificate C-1", "run 1", "", "", ""},
      {4, "", "u", "certificate.issue", "certificate C-2", "run 12, replaces C-0", "", "", ""},
      {5, "", "u", "certificate.issue", "certificate C-3", "run 1, replaces C-1", "", "", ""},
  };
  AuditFilter f;
  f.run = 1;
  std::vector<long> ids;
  for (const auto& e : audit_of(trail, f)) ids.push_back(e.id);
  EXPECT_EQ(ids, (std::vector<long>{1, 3, 5}));
}

}  // namespace
}  // namespace accelcal::access
