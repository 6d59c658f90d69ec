// `accelcal certificate issue`: the next certificate of a complete run under a lab profile, its
// page, DCC and PDF (docs/certificate.md).
#include <fmt/format.h>

#include "accelcal/certificate/issue_files.hpp"
#include "accelcal/certificate/issue_json.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct IssueArgs {
  std::string db = "accelcal.db";
  certificate::IssueFilesOptions issue;
  std::string catalogue;
  std::string decision_rule;  ///< simple or guarded; empty: the lab's
  bool json = false;
};

int certificate_issue(IssueArgs a) {
  a.issue.database = a.db;
  a.issue.catalogue = catalogue_directory(a.catalogue);
  const std::string user = a.issue.user;
  a.issue.password = [user] { return access::read_password("Password for " + user + ": "); };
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

}  // namespace

void add_certificate_issue(CLI::App& certificate, Action& action) {
  auto args = std::make_shared<IssueArgs>();
  CLI::App* issue = certificate.add_subcommand(
      "issue", "Issue the next certificate of a complete run (again: an amendment)");
  add_db_option(issue, args->db);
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
  add_catalogue_option(issue, args->catalogue);
  add_user_option(issue, args->issue.user, "An approver (in a database with users)");
  issue->add_flag("--force", args->issue.force, "Replace an existing --html, --pdf or --dcc file");
  issue->add_flag("--json", args->json, "Write JSON instead of text");
  issue->footer(
      "The plan's [item] and [customer] are the defaults of the item and customer options.\n"
      "Example:\n  accelcal certificate issue --run 1 --db lab.db --lab examples/lab/lab.toml "
      "--pdf certificate.pdf --dcc certificate.xml --lang zh");
  issue->callback([args, &action] { action = [args] { return certificate_issue(*args); }; });
}

}  // namespace accelcal::cli
