// Stored certificates shown again, as `accelcal certificate list|show` do, and the database
// check's result (issue_json.hpp, issue_files.hpp).
#include <fmt/format.h>

#include <string>

#include "accelcal/certificate/issue_json.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"

namespace accelcal::certificate {

namespace {

using Json = nlohmann::ordered_json;

store::Certificate named_certificate(const store::Store& db, const ShowOptions& o) {
  const auto c = o.number.empty() ? latest_of_run(db, o.run) : db.certificate(o.number);
  if (!c) {
    throw Error((o.number.empty() ? "no certificate of run " + std::to_string(o.run)
                                  : "no certificate " + o.number) +
                    " was issued here (certificate list shows them)",
                SourceLocation{db.path(), 0, 0, ""});
  }
  return *c;
}

}  // namespace

Json certificates_json(const std::vector<store::Certificate>& all) {
  Json j = Json::array();
  for (const auto& c : all) j.push_back(record_json(c));
  return j;
}

ShowResult show_to_files(const store::Store& db, const ShowOptions& o) {
  ShowResult r;
  r.record = named_certificate(db, o);
  r.document = document_of(r.record, db.path());
  file::OutputOptions output;
  output.force = o.force;
  output.inputs = {db.path()};
  if (!o.html.empty()) {
    const std::string page = render_html(r.document);
    file::write_output(o.html, page, output);
    if (file::sha256_hex(page) != r.record.sha256) {
      r.note = o.html +
               " is the certificate's document (as issued) on a page of this version of "
               "accelcal, whose presentation differs from the page issued (SHA-256 " +
               r.record.sha256 + ")";
    }
  }
  if (!o.dcc.empty()) file::write_output(o.dcc, dcc_of(r.record), output);
  return r;
}

Json shown_json(const ShowResult& shown) {
  Json j = record_json(shown.record);
  j["document"] = shown.document;
  return j;
}

Json database_check_json(const store::Store& db, const std::string& result) {
  return Json{{"database", db.path()},
              {"backend", db.backend()},
              {"result", result},
              {"ok", result == "ok"}};
}

void print_database_check(std::ostream& out, const store::Store& db, const std::string& result) {
  out << fmt::format("{} ({}): {}\n", db.path(), db.backend(), result);
}

}  // namespace accelcal::certificate
