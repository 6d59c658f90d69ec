#include "accelcal/access/people_json.hpp"

namespace accelcal::access {

Json users_json(const std::vector<store::User>& users) {
  Json list = Json::array();
  for (const auto& u : users) {
    Json roles = Json::array();
    for (store::Role r : u.roles) roles.push_back(std::string(store::code(r)));
    list.push_back({{"name", u.name},
                    {"full_name", u.full_name},
                    {"roles", roles},
                    {"active", u.active},
                    {"created_utc", u.created_utc}});
  }
  return Json{{"users", list}};
}

Json audit_json(const std::vector<store::AuditEntry>& entries) {
  Json list = Json::array();
  for (const auto& e : entries) {
    list.push_back({{"id", e.id},
                    {"time_utc", e.time_utc},
                    {"user", e.user},
                    {"action", e.action},
                    {"object", e.object},
                    {"detail", e.detail},
                    {"content_sha256", e.content_sha256},
                    {"previous_sha256", e.previous_sha256},
                    {"sha256", e.sha256}});
  }
  return Json{{"audit", list}};
}

Json audit_verification_json(const std::string& database, const AuditVerification& v) {
  Json j{{"database", database}, {"ok", v.ok()}, {"entries", v.chain.entries}};
  if (!v.chain.ok) {
    j["first_bad_entry"] = {{"id", v.chain.first_bad_id}, {"problem", v.chain.problem}};
  }
  j["unrecorded"] = v.unrecorded;
  return j;
}

}  // namespace accelcal::access
