#include "accelcal/certificate/issue.hpp"

#include <fmt/format.h>

#include <string>

#include "accelcal/campaign/last_calibration.hpp"
#include "accelcal/campaign/stored_run.hpp"
#include "accelcal/certificate/content.hpp"
#include "accelcal/certificate/content_json.hpp"
#include "accelcal/certificate/dcc.hpp"
#include "accelcal/certificate/dcc_json.hpp"
#include "accelcal/certificate/issue_json.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/history/unit_history.hpp"

namespace accelcal::certificate {

namespace {

// The unit's history as it stood at this calibration ([ILACG24] method 2 on its drift line,
// history::unit_history): its recommended next date, where it gives one.
void add_next_calibration(const store::Store& db, Content& content,
                          const calibration::Catalogue& catalogue) {
  history::HistoryOptions o;
  o.until_utc = content.calibrated_to_utc;
  try {
    const history::UnitHistory h = history::unit_history(db, content.item.serial, catalogue, o);
    if (h.next_calibration_utc.empty()) return;
    content.next_calibration_utc = h.next_calibration_utc;
    content.next_calibration_basis = fmt::format(
        "from the unit's {} calibrations: {}, ILAC-G24 method 2 on the drift line, {:g} % "
        "one-sided",
        h.calibrations.size(), h.next_calibration_basis, 100.0 * o.confidence);
  } catch (const Error&) {
    // No history of this serial to speak of (the run under another unit name): no date.
  }
}

}  // namespace

Issued issue(store::Store& db, long run_id, const LabProfile& lab,
             const calibration::Catalogue& catalogue, const GatherOptions& options,
             const std::function<void(const Issued&)>& stage) {
  const campaign::StoredRun run = campaign::load_stored_run(db, run_id, catalogue);
  if (run.record.status != store::RunStatus::complete) {
    throw Error("run " + std::to_string(run_id) + " is " +
                    std::string(store::to_string(run.record.status)) +
                    ": a certificate states a complete calibration",
                SourceLocation{db.path(), 0, 0, "run"});
  }
  if (const auto& v = run.record.voided) {
    throw Error("run " + std::to_string(run_id) + " was made void on " + v->voided_utc + " by " +
                    v->user + " (" + v->reason + "): a void run is never certified",
                SourceLocation{db.path(), 0, 0, "run"});
  }
  const calibration::Plan& plan = campaign::plan_of(run, db.path());
  const analysis::CalibrationResult a = campaign::analyse_stored_run(db, run, &plan, {}, catalogue);
  Content content = gather(db, run.record, plan, a, lab, options);
  add_next_calibration(db, content, catalogue);
  const int year = std::stoi(store::utc_now().substr(0, 4));
  store::Certificate c;
  c.counter = lab.counter(year);
  c.run_id = run_id;
  c.replaces_latest = true;  // found in the issuing transaction: concurrent issuers chain
  Issued out;
  out.certificate = db.issue_certificate(
      c, [&](long seq) { return lab.numbering.format(year, seq); },
      [&](store::Certificate& s) {
        content.number = s.number;
        content.replaces = s.replaces;
        content.replaces_sha256 = s.replaced_sha256;
        content.issued_utc = s.issued_utc;
        const Json d = document(content);
        s.document = d.dump();
        out.html = render_html(d);
        s.sha256 = file::sha256_hex(out.html);
        if (options.with_dcc) {
          out.dcc = dcc_xml(d, out.html);
          s.dcc_sha256 = file::sha256_hex(out.dcc);
        }
        if (stage) stage(out);  // the files on disk before the number is committed
      });
  return out;
}

// A document whose checksum (schema 8) does not match, or that no longer makes the page issued
// (a certificate without one: checked through its page, as before schema 8).
Json document_of(const store::Certificate& c, const std::string& database) {
  const auto changed = [&](const std::string& how) {
    return Error("certificate " + c.number + ": its stored document " + how +
                     ": the database was changed after the certificate was issued; restore it "
                     "from a backup, or give the customer the file issued",
                 SourceLocation{database, 0, 0, "certificates"});
  };
  if (!c.document_sha256.empty() && file::sha256_hex(c.document) != c.document_sha256) {
    throw changed("does not match the checksum stored with it");
  }
  Json d;
  try {
    d = Json::parse(c.document);
    if (!c.document_sha256.empty() || file::sha256_hex(render_html(d)) == c.sha256) return d;
  } catch (const std::exception&) {
    // Not JSON, or not a document the page can be rendered from: changed all the same.
  }
  throw changed(c.document_sha256.empty() ? "does not make the page issued (its SHA-256 was "
                                            "recorded at issue)"
                                          : "is not a certificate's document");
}

std::string page_of(const store::Certificate& c) {
  return render_html(document_of(c));
}

std::string dcc_of(const store::Certificate& c) {
  if (c.dcc_sha256.empty()) {
    throw Error("certificate " + c.number +
                " was issued without a DCC: issue the run again with --dcc (an amendment)");
  }
  std::string dcc = dcc_xml(document_of(c), page_of(c));
  // Written by another version of the writer, the bytes would differ: not the DCC issued.
  if (file::sha256_hex(dcc) != c.dcc_sha256) {
    throw Error("the DCC of certificate " + c.number + " written again is not the one issued " +
                "(SHA-256 " + c.dcc_sha256 + "): it was issued by another version of accelcal; " +
                "give the customer the file issued");
  }
  return dcc;
}

std::string check_database(const store::Store& db) {
  std::string result = db.integrity_check();
  if (db.schema_version() == store::kSchemaVersion) {
    for (const std::string& problem : changed_certificates(db)) {
      result = result == "ok" ? problem : result + "; " + problem;
    }
  }
  return result;
}

std::vector<std::string> changed_certificates(const store::Store& db) {
  std::vector<std::string> out;
  for (const auto& c : db.certificates()) {
    try {
      (void)document_of(c, db.path());
    } catch (const Error& e) {
      out.push_back(e.message());
    }
  }
  return out;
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
              {"sha256", c.sha256},
              {"dcc_sha256", c.dcc_sha256.empty() ? Json(nullptr) : Json(c.dcc_sha256)}};
}

Verification verify(const std::string& text, const store::Store* db) {
  const bool dcc = is_xml(text);
  Verification v = dcc ? verify_dcc(text) : verify_html(text);
  if (!v.intact || db == nullptr) return v;
  const auto stored = db->certificate(v.number);
  const std::string sha = file::sha256_hex(text);
  if (!stored) {
    v.intact = false;
    v.reason = "certificate " + v.number + " was never issued in " + db->path();
  } else if (dcc && stored->dcc_sha256.empty()) {
    v.intact = false;
    v.reason = "certificate " + v.number + " was issued without a DCC";
  } else if ((dcc ? stored->dcc_sha256 : stored->sha256) != sha) {
    v.intact = false;
    v.reason = std::string("the file is not the ") + (dcc ? "DCC" : "page") + " issued as " +
               v.number + " (its SHA-256 differs)";
  }
  if (!v.intact) return v;
  if (const auto later = db->replacement_of(v.number)) {
    v.replaced_by = later->number;
    v.replaced_utc = later->issued_utc;
  }
  v.withdrawn = db->withdrawal_of(v.number);
  return v;
}

}  // namespace accelcal::certificate
