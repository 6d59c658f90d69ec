#include "accelcal/certificate/issue.hpp"

#include <string>

#include "accelcal/analysis/last_calibration.hpp"
#include "accelcal/analysis/stored_run.hpp"
#include "accelcal/certificate/content.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"

namespace accelcal::certificate {

Issued issue(store::Store& db, long run_id, const LabProfile& lab,
             const calibration::Catalogue& catalogue, const GatherOptions& options) {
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
  Content content = gather(db, run.record, plan, a, lab, options);
  const int year = std::stoi(store::utc_now().substr(0, 4));
  store::Certificate c;
  c.counter = lab.counter(year);
  c.run_id = run_id;
  if (const auto latest = latest_of_run(db, run_id)) c.replaces = latest->number;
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

std::optional<store::Certificate> latest_of_run(const store::Store& db, long run_id) {
  std::optional<store::Certificate> latest;
  for (auto& c : db.certificates()) {  // in order of issue
    if (c.run_id == run_id) latest = std::move(c);
  }
  return latest;
}

Json record_json(const store::Certificate& c) {
  return Json{{"number", c.number},
              {"run_id", c.run_id},
              {"replaces", c.replaces.empty() ? Json(nullptr) : Json(c.replaces)},
              {"issued_utc", c.issued_utc},
              {"sha256", c.sha256}};
}

Verification verify(const std::string& html, const store::Store* db) {
  Verification v = verify_html(html);
  if (!v.intact || db == nullptr) return v;
  const auto stored = db->certificate(v.number);
  if (!stored) {
    v.intact = false;
    v.reason = "certificate " + v.number + " was never issued in " + db->path();
  } else if (stored->sha256 != file::sha256_hex(html)) {
    v.intact = false;
    v.reason = "the file is not the page issued as " + v.number + " (its SHA-256 differs)";
  }
  return v;
}

}  // namespace accelcal::certificate
