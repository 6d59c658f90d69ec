#include "accelcal/access/people_text.hpp"

#include "accelcal/io/table.hpp"

namespace accelcal::access {

void print_users(std::ostream& out, const std::vector<store::User>& users) {
  if (users.empty()) {
    out << "no users: every action is recorded under the operating system account (accelcal "
           "user add NAME --role administrator adds the first)\n";
    return;
  }
  io::Table t;
  t.column("name", io::Align::left)
      .column("full name", io::Align::left)
      .column("roles", io::Align::left)
      .column("active", io::Align::left)
      .column("since (UTC)", io::Align::left);
  for (const auto& u : users) {
    t.row({u.name, u.full_name, store::roles_text(u.roles), std::string(u.active ? "yes" : "no"),
           u.created_utc});
  }
  io::print_text(out, t, "");
}

void print_audit(std::ostream& out, const std::vector<store::AuditEntry>& entries) {
  io::Table t;
  t.column("entry")
      .column("time (UTC)", io::Align::left)
      .column("user", io::Align::left)
      .column("action", io::Align::left)
      .column("object", io::Align::left)
      .column("detail", io::Align::left);
  for (const auto& e : entries) {
    t.row({static_cast<double>(e.id), e.time_utc, e.user, e.action, e.object, e.detail});
  }
  io::print_text(out, t, "");
  out << entries.size() << " entr" << (entries.size() == 1 ? "y" : "ies") << '\n';
}

void print_audit_verification(std::ostream& out, const std::string& database,
                              const AuditVerification& v) {
  out << "audit trail of " << database << ": " << v.chain.entries << " entries";
  if (v.ok()) {
    out << ", intact: each follows the one before and matches its seal\n";
    return;
  }
  out << '\n';
  if (!v.chain.ok) {
    out << "  entry " << v.chain.first_bad_id << " " << v.chain.problem << '\n';
  }
  for (const auto& r : v.unrecorded) {
    out << "  " << r << " has no entry (entries were taken off the end of the trail?)\n";
  }
}

}  // namespace accelcal::access
