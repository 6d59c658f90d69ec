// `accelcal audit [verify]`: the audit trail of a run database, and its check (docs/users.md).
#include "accelcal/access/access.hpp"
#include "accelcal/access/people_json.hpp"
#include "accelcal/access/people_text.hpp"
#include "accelcal/store/store.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct AuditArgs {
  std::string db = "accelcal.db";
  access::AuditFilter filter;
  bool json = false;
};

int audit_list(const AuditArgs& a) {
  const store::Store db(a.db, store::Access::existing);
  const auto entries = access::audit_of(db.audit_trail(), a.filter);
  if (a.json) {
    print_json(access::audit_json(entries));
  } else {
    access::print_audit(std::cout, entries);
  }
  return 0;
}

int audit_verify(const AuditArgs& a) {
  const store::Store db(a.db, store::Access::existing);
  const access::AuditVerification v = access::verify_audit(db);
  if (a.json) {
    print_json(access::audit_verification_json(db.path(), v));
  } else {
    access::print_audit_verification(std::cout, db.path(), v);
  }
  return v.ok() ? 0 : 1;
}

}  // namespace

void add_audit_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<AuditArgs>();
  CLI::App* cmd = app.add_subcommand(
      "audit", "Who did what: the database's audit trail (and `audit verify`, its check)");
  add_db_option(cmd, args->db);
  cmd->add_option("--run", args->filter.run, "Only the entries of this run");
  cmd->add_option("--certificate", args->filter.certificate, "Only those of this certificate");
  cmd->add_option("--user", args->filter.user, "Only those by or of this user");
  cmd->add_flag("--json", args->json, "Write JSON instead of a table");
  cmd->footer(
      "Examples:\n  accelcal audit --db lab.db --run 1\n  accelcal audit verify --db lab.db");
  cmd->callback([args, &action, cmd] {
    if (cmd->get_subcommands().empty()) action = [args] { return audit_list(*args); };
  });
  CLI::App* verify = cmd->add_subcommand(
      "verify", "Check the trail: exit 1 naming the first entry changed or taken out");
  add_db_option(verify, args->db);
  verify->add_flag("--json", args->json, "Write JSON instead of text");
  verify->footer("Example:\n  accelcal audit verify --db lab.db");
  verify->callback([args, &action] { action = [args] { return audit_verify(*args); }; });
}

}  // namespace accelcal::cli
