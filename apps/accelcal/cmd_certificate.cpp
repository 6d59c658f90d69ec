// `accelcal certificate issue|list|show|verify`: calibration certificates of stored runs, issued
// under a lab profile, numbered and kept by the run database (docs/certificate.md).
#include <fmt/format.h>

#include "accelcal/certificate/issue_files.hpp"
#include "accelcal/certificate/issue_json.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/store/store.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct CertificateArgs {
  std::string db = "accelcal.db";
  certificate::IssueFilesOptions issue;
  certificate::ShowOptions show;
  std::string catalogue;
  std::string file;       ///< verify: the page or DCC
  std::string verify_db;  ///< verify: the database to compare with (none by default)
  std::string decision_rule;
  bool json = false;
};

int certificate_issue(CertificateArgs a) {
  a.issue.database = a.db;
  a.issue.catalogue = catalogue_directory(a.catalogue);
  if (!a.decision_rule.empty()) {
    a.issue.gather.decision_rule = a.decision_rule == "guarded"
                                       ? certificate::DecisionRule::guarded_acceptance
                                       : certificate::DecisionRule::simple_acceptance;
  }
  const certificate::IssueFilesResult r = certificate::issue_to_files(a.issue);
  if (a.json) {
    print_json(certificate::issued_files_json(r));
  } else {
    certificate::print_issued(std::cout, r);
  }
  if (!r.usable()) {
    std::cerr << fmt::format(
        "accelcal: certificate {} is issued and its HTML is in {}, but no PDF was written: "
        "{}\n",
        r.certificate.number, r.html, r.pdf_reason);
    return 1;
  }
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
  return v.intact ? 0 : 1;
}

}  // namespace

void add_certificate_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<CertificateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "certificate", "Calibration certificates of stored runs: issue, list, show, verify");
  cmd->require_subcommand(1);
  auto add_db = [&](CLI::App* c) {
    c->add_option("--db", args->db,
                  "Run database: an SQLite file (default accelcal.db) or a postgresql:// URL");
  };
  CLI::App* issue = cmd->add_subcommand(
      "issue", "Issue the next certificate of a complete run (again: an amendment)");
  add_db(issue);
  issue->add_option("--run", args->issue.run, "The run")->required();
  issue->add_option("--lab", args->issue.lab, "The issuing lab's profile (docs/lab-profile.md)")
      ->required();
  issue->add_option("--html", args->issue.html, "Write the certificate's page to this file");
  issue->add_option("--dcc", args->issue.dcc,
                    "Also write its Digital Calibration Certificate (PTB DCC 3.1.2 XML, "
                    "validated, registered with it) to this file");
  issue->add_option("--pdf", args->issue.pdf,
                    "Also print it to this PDF (A4, headless Chromium; with no --html the page "
                    "goes beside it as .html)");
  issue
      ->add_option("--lang", args->issue.gather.language,
                   "Language of the certificate (default: the lab's)")
      ->check(CLI::IsMember({"en", "zh"}));
  issue->add_option("--inventory", args->issue.inventory,
                    "The lab's instruments and their calibrations (default: the lab profile's)");
  issue->add_flag("--allow-overdue", args->issue.gather.allow_overdue,
                  "Issue although an instrument was past its calibration due date (stated)");
  issue->add_flag("--per-local-g", args->issue.gather.allow_local_g,
                  "Issue results per local g when the plan does not state the site's gravity "
                  "(taken as g_n, not measured): the certificate says that they are not per g_n");
  issue
      ->add_option("--decision-rule", args->decision_rule,
                   "simple (w = 0) or guarded (w = U); default: the lab's")
      ->check(CLI::IsMember({"simple", "guarded"}));
  issue->add_option("--manufacturer", args->issue.gather.item.manufacturer,
                    "The item's manufacturer");
  issue->add_option("--model", args->issue.gather.item.model, "The item's model");
  issue->add_option("--serial", args->issue.gather.item.serial,
                    "The item's serial number: the measured unit's (the plan's [item] or the "
                    "run's unit) unless --serial-correction says why not");
  issue->add_option("--serial-correction", args->issue.gather.serial_correction,
                    "Why --serial differs from the unit recorded for the run (e.g. \"label "
                    "misread at receipt\"): stated on the certificate as a deviation");
  issue->add_option("--clock-deviation", args->issue.gather.clock_deviation,
                    "Why readings whose times go backwards or lie in the future may be "
                    "certified (e.g. \"station clock set back at 14:02, dates checked against "
                    "the log\"): stated on the certificate as a deviation");
  issue->add_option("--description", args->issue.gather.item.description, "What the item is");
  issue->add_option("--customer", args->issue.gather.customer.name, "The customer's name");
  issue->add_option("--customer-address", args->issue.gather.customer.address,
                    "The customer's address");
  issue->add_option("--catalogue", args->catalogue, "Instrument catalogue for the analysis");
  issue->add_flag("--force", args->issue.force, "Replace an existing --html, --pdf or --dcc file");
  issue->add_flag("--json", args->json, "Write JSON instead of text");
  issue->footer(
      "The plan's [item] and [customer] are the defaults of the item and customer options.\n"
      "Example:\n  accelcal certificate issue --run 1 --db lab.db --lab examples/lab/lab.toml "
      "--pdf certificate.pdf --dcc certificate.xml --lang zh");
  issue->callback([args, &action] { action = [args] { return certificate_issue(*args); }; });
  CLI::App* list = cmd->add_subcommand("list", "The issued certificates, in order of issue");
  add_db(list);
  list->add_flag("--json", args->json, "Write JSON instead of a table");
  list->footer("Example:\n  accelcal certificate list --db lab.db");
  list->callback([args, &action] { action = [args] { return certificate_list(*args); }; });
  CLI::App* show = cmd->add_subcommand("show", "One issued certificate: its record and document");
  add_db(show);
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
      "Check a certificate's page or DCC: intact (exit 0) or changed after issue (exit 1)");
  verify->add_option("FILE", args->file, "The certificate's HTML page or its DCC (XML)")
      ->required();
  verify->add_option("--db", args->verify_db,
                     "Also compare the file with the page stored when it was issued");
  verify->add_flag("--json", args->json, "Write JSON instead of text");
  verify->footer(
      "Examples:\n  accelcal certificate verify certificate.html --db lab.db\n"
      "  accelcal certificate verify certificate.xml --db lab.db");
  verify->callback([args, &action] { action = [args] { return certificate_verify(*args); }; });
}

}  // namespace accelcal::cli
