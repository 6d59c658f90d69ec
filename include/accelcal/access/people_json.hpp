// The users and the audit trail as JSON documents (docs/json.md, "Users and the audit trail").
// A user's password hash is never in them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "accelcal/access/access.hpp"

namespace accelcal::access {

using Json = nlohmann::ordered_json;

Json users_json(const std::vector<store::User>& users);
Json audit_json(const std::vector<store::AuditEntry>& entries);
Json audit_verification_json(const std::string& database, const AuditVerification& v);

}  // namespace accelcal::access
