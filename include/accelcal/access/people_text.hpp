// The users and the audit trail as tables for people (accelcal/access/people_json.hpp for
// machines).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "accelcal/access/access.hpp"

namespace accelcal::access {

void print_users(std::ostream& out, const std::vector<store::User>& users);
void print_audit(std::ostream& out, const std::vector<store::AuditEntry>& entries);
/// "audit trail of DB: N entries, intact" or the first entry that breaks it and the records
/// without their entry.
void print_audit_verification(std::ostream& out, const std::string& database,
                              const AuditVerification& v);

}  // namespace accelcal::access
