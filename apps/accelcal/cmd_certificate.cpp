// `accelcal certificate issue|list|show|verify`: calibration certificates of stored runs, issued
// under a lab profile, numbered and kept by the run database (docs/certificate.md).
#include "accelcal/certificate/issue_files.hpp"
#include "accelcal/certificate/issue_json.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/store/store.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct CertificateArgs {
  std::string db = "accelcal.db";
  certificate::ShowOptions show;
  std::string file;       ///< verify: the page or DCC
  std::string verify_db;  ///< verify: the database to compare with (none by default)
  std::string number;     ///< withdraw: the certificate
  std::string reason;     ///< withdraw: why
  std::string user;       ///< withdraw: an approver, in a database with users
  bool json = false;
};

int certificate_withdraw(const CertificateArgs& a) {
  store::Store db(a.db, store::Access::existing);
  authorise(db, a.user, access::Action::withdraw);
  const store::Withdrawal w = db.withdraw_certificate(a.number, a.reason);
  std::cout << "certificate " << w.number << " withdrawn " << w.withdrawn_utc << " by " << w.user
            << ": " << w.reason << '\n';
  return 0;
}

int certificate_list(const CertificateArgs& a) {
  const store::Store db(a.db, store::Access::existing);
  if (a.json) {
    print_json(certificate::certificates_json(db.certificates()));
  } else {
    certificate::print_certificate_list(std::cout, db.certificates());
  }
  return 0;
}

int certificate_show(const CertificateArgs& a) {
  const store::Store db(a.db, store::Access::existing);
  const certificate::ShowResult r = certificate::show_to_files(db, a.show);
  if (!r.note.empty()) std::cerr << "accelcal certificate: note: " << r.note << '\n';
  if (a.json || (a.show.html.empty() && a.show.dcc.empty())) {
    print_json(certificate::shown_json(r));
  }
  return 0;
}

int certificate_verify(const CertificateArgs& a) {
  const std::string text = file::read_text(a.file);
  std::optional<store::Store> db;
  if (!a.verify_db.empty()) db.emplace(a.verify_db, store::Access::existing);
  const certificate::Verification v = certificate::verify(text, db ? &*db : nullptr);
  if (a.json) {
    print_json(certificate::verification_json(a.file, v));
  } else {
    certificate::print_verification(std::cout, a.file, v);
  }
  return v.in_force() ? 0 : 1;
}

}  // namespace

void add_certificate_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<CertificateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "certificate",
      "Calibration certificates of stored runs: issue, list, show, verify, withdraw");
  cmd->require_subcommand(1);
  add_certificate_issue(*cmd, action);
  CLI::App* list = cmd->add_subcommand("list", "The issued certificates, in order of issue");
  add_db_option(list, args->db);
  list->add_flag("--json", args->json, "Write JSON instead of a table");
  list->footer("Example:\n  accelcal certificate list --db lab.db");
  list->callback([args, &action] { action = [args] { return certificate_list(*args); }; });
  CLI::App* show = cmd->add_subcommand("show", "One issued certificate: its record and document");
  add_db_option(show, args->db);
  auto* number = show->add_option("NUMBER", args->show.number, "The certificate's number");
  auto* of_run = show->add_option("--run", args->show.run, "Or the latest certificate of this run");
  number->excludes(of_run);
  show->add_option("--html", args->show.html,
                   "Write its page again (the bytes issued) to this file");
  show->add_option("--dcc", args->show.dcc, "Write its DCC again (the bytes issued) to this file");
  show->add_flag("--force", args->show.force, "Replace an existing --html or --dcc file");
  show->add_flag("--json", args->json, "Write JSON (also when --html or --dcc is given)");
  show->footer("Example:\n  accelcal certificate show --run 1 --db lab.db --json");
  show->callback([args, &action, number, of_run] {
    if (number->count() + of_run->count() == 0) {
      throw CLI::ValidationError("NUMBER", "name the certificate: NUMBER, or --run N");
    }
    action = [args] { return certificate_show(*args); };
  });
  CLI::App* verify = cmd->add_subcommand(
      "verify",
      "Check a certificate's page or DCC: intact (exit 0), or changed after issue or (with "
      "--db) replaced (exit 1)");
  verify->add_option("FILE", args->file, "The certificate's HTML page or its DCC (XML)")
      ->required();
  verify->add_option("--db", args->verify_db,
                     "Also compare the file with the page stored when it was issued");
  verify->add_flag("--json", args->json, "Write JSON instead of text");
  verify->footer(
      "Examples:\n  accelcal certificate verify certificate.html --db lab.db\n"
      "  accelcal certificate verify certificate.xml --db lab.db");
  verify->callback([args, &action] { action = [args] { return certificate_verify(*args); }; });
  CLI::App* withdraw = cmd->add_subcommand(
      "withdraw",
      "Withdraw a certificate without a replacement, with the reason (kept, not in force)");
  withdraw->add_option("NUMBER", args->number, "The certificate's number")->required();
  withdraw->add_option("--reason", args->reason, "Why, as the customer will read it")->required();
  add_db_option(withdraw, args->db);
  add_user_option(withdraw, args->user, "An approver (in a database with users)");
  withdraw->footer(
      "Example:\n  accelcal certificate withdraw ACC-2026-0001 --reason \"the unit's serial was "
      "misread\" --db lab.db");
  withdraw->callback([args, &action] { action = [args] { return certificate_withdraw(*args); }; });
}

}  // namespace accelcal::cli
