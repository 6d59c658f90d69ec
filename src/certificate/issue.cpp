#include "accelcal/certificate/issue.hpp"

#include <string>

#include "accelcal/analysis/last_calibration.hpp"
#include "accelcal/analysis/stored_run.hpp"
#include "accelcal/certificate/content.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"

namespace accelcal::certificate {

namespace {

// The run's latest certificate, which issuing it again amends; empty for a first issue.
std::string latest_of_run(const store::Store& db, long run_id) {
  std::string latest;
  for (const auto& c : db.certificates()) {
    if (c.run_id == run_id) latest = c.number;
  }
  return latest;
}

}  // namespace

Issued issue(store::Store& db, long run_id, const LabProfile& lab,
             const calibration::Catalogue& catalogue) {
  const analysis::StoredRun run = analysis::load_stored_run(db, run_id, catalogue);
  if (run.record.status != store::RunStatus::complete) {
    throw Error("run " + std::to_string(run_id) + " is " +
                    std::string(store::to_string(run.record.status)) +
                    ": a certificate states a complete calibration",
                SourceLocation{db.path(), 0, 0, "run"});
  }
  const calibration::Plan& plan = analysis::plan_of(run, db.path());
  const analysis::CalibrationAnalysis a =
      analysis::analyse_stored_run(db, run, &plan, {}, catalogue);
  Content content = gather(db, run.record, plan, a, lab);
  const int year = std::stoi(store::utc_now().substr(0, 4));
  store::Certificate c;
  c.counter = lab.counter(year);
  c.run_id = run_id;
  c.replaces = latest_of_run(db, run_id);
  Issued out;
  out.certificate = db.issue_certificate(
      c, [&](long seq) { return lab.numbering.format(year, seq); },
      [&](store::Certificate& s) {
        content.number = s.number;
        content.replaces = s.replaces;
        content.issued_utc = s.issued_utc;
        const Json d = document(content);
        s.document = d.dump();
        out.html = render_html(d);
        s.sha256 = file::sha256_hex(out.html);
      });
  return out;
}

std::string page_of(const store::Certificate& c) {
  return render_html(Json::parse(c.document));
}

}  // namespace accelcal::certificate
