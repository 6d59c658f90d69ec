#include "accelcal/certificate/issue_files.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "accelcal/access/access.hpp"
#include "accelcal/certificate/inventory.hpp"
#include "accelcal/certificate/issue_json.hpp"
#include "accelcal/certificate/lab_profile.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/io/table.hpp"
#include "accelcal/report/pdf.hpp"

namespace accelcal::certificate {

namespace {

using Json = nlohmann::ordered_json;

file::OutputOptions output_options(const IssueFilesOptions& o) {
  file::OutputOptions out;
  out.force = o.force;
  out.inputs = {o.database, o.lab};
  return out;
}

// The HTML beside the PDF when only a PDF is asked for: printed from it, and kept when no PDF
// could be made.
std::string html_file_of(const IssueFilesOptions& o) {
  if (!o.html.empty() || o.pdf.empty()) return o.html;
  std::filesystem::path p(o.pdf);
  return p.replace_extension(".html").string();
}

// Before anything is numbered: outputs that would overwrite each other, an input or an
// existing file are refused.
void check_outputs(const IssueFilesOptions& o, const std::string& html) {
  file::check_distinct_outputs({{o.html.empty() ? "the HTML beside --pdf" : "--html", html},
                                {"--pdf", o.pdf},
                                {"--dcc", o.dcc}});
  for (const std::string* f : {&html, &o.pdf, &o.dcc}) {
    if (!f->empty()) file::check_output(*f, output_options(o));
  }
}

Inventory inventory_of(const IssueFilesOptions& o, const LabProfile& lab) {
  const std::string file = o.inventory.empty() ? lab.inventory : o.inventory;
  if (file.empty()) {
    throw Error(
        "no instrument inventory: the lab profile names none ([lab] inventory) and "
        "--inventory was not given; a certificate states each instrument's calibration",
        SourceLocation{o.lab, 0, 0, "lab.inventory"});
  }
  return read_inventory(file);
}

}  // namespace

IssueFilesResult issue_to_files(const IssueFilesOptions& o) {
  const std::string html = html_file_of(o);
  check_outputs(o, html);
  const LabProfile lab = read_lab_profile(o.lab);
  const Inventory inventory = inventory_of(o, lab);
  store::Store db(o.database, store::Access::existing);
  access::authorise(db, o.user, o.password, access::Action::issue);
  const calibration::Catalogue catalogue(o.catalogue);
  GatherOptions gather = o.gather;
  gather.inventory = &inventory;
  gather.with_dcc = !o.dcc.empty();
  // Written before the number is committed, put in place after: a file that cannot be written
  // leaves the number unused.
  std::vector<std::unique_ptr<file::StagedOutput>> staged;
  const auto stage = [&](const Issued& i) {
    if (!html.empty())
      staged.push_back(std::make_unique<file::StagedOutput>(html, i.html, output_options(o)));
    if (!o.dcc.empty())
      staged.push_back(std::make_unique<file::StagedOutput>(o.dcc, i.dcc, output_options(o)));
  };
  const Issued issued = issue(db, o.run, lab, catalogue, gather, stage);
  for (auto& s : staged) s->commit();
  IssueFilesResult out;
  out.certificate = issued.certificate;
  out.html = html;
  out.dcc = o.dcc;
  out.pdf_asked = !o.pdf.empty();
  if (out.pdf_asked) {
    const report::PdfResult pdf = report::print_pdf(html, o.pdf, {});
    if (pdf.written) out.pdf = o.pdf;
    out.pdf_reason = pdf.reason;
  }
  return out;
}

Json issued_files_json(const IssueFilesResult& r) {
  Json j = record_json(r.certificate);
  j["html"] = r.html.empty() ? Json(nullptr) : Json(r.html);
  j["pdf"] = r.pdf.empty() ? Json(nullptr) : Json(r.pdf);
  j["dcc"] = r.dcc.empty() ? Json(nullptr) : Json(r.dcc);
  return j;
}

void print_issued(std::ostream& out, const IssueFilesResult& r) {
  std::vector<std::string> files;
  for (const std::string* f : {&r.html, &r.dcc, &r.pdf}) {
    if (!f->empty()) files.push_back(*f);
  }
  const store::Certificate& c = r.certificate;
  out << fmt::format(
      "certificate {} issued for run {}{}{}\n", c.number, c.run_id,
      c.replaces.empty() ? "" : ", replacing " + c.replaces,
      files.empty() ? "" : ", written to " + fmt::format("{}", fmt::join(files, ", ")));
}

void print_certificate_list(std::ostream& out, const std::vector<store::Certificate>& all) {
  io::Table t;
  t.column("number", io::Align::left)
      .column("run")
      .column("issued (UTC)", io::Align::left)
      .column("replaces", io::Align::left);
  for (const auto& c : all) t.row({c.number, std::to_string(c.run_id), c.issued_utc, c.replaces});
  io::print_text(out, t);
}

void print_verification(std::ostream& out, const std::string& file, const Verification& v) {
  if (v.intact && !v.replaced_by.empty()) {
    out << fmt::format(
        "{}: certificate {} is intact (document SHA-256 {}) but NOT in force: replaced by {}, "
        "issued {}\n",
        file, v.number, v.document_sha256, v.replaced_by, v.replaced_utc);
  } else if (v.intact && v.withdrawn) {
    out << fmt::format(
        "{}: certificate {} is intact (document SHA-256 {}) but NOT in force: withdrawn {} by "
        "{}: {}\n",
        file, v.number, v.document_sha256, v.withdrawn->withdrawn_utc, v.withdrawn->user,
        v.withdrawn->reason);
  } else if (v.intact) {
    out << fmt::format("{}: certificate {} is intact (document SHA-256 {})\n", file, v.number,
                       v.document_sha256);
  } else {
    out << fmt::format("{}: NOT intact: {}\n", file, v.reason);
  }
}

Json verification_json(const std::string& file, const Verification& v) {
  return Json{{"file", file},
              {"number", v.number},
              {"intact", v.intact},
              {"document_sha256", v.document_sha256},
              {"reason", v.intact ? Json(nullptr) : Json(v.reason)},
              {"in_force", v.in_force()},
              {"replaced_by", v.replaced_by.empty() ? Json(nullptr) : Json(v.replaced_by)},
              {"replaced_utc", v.replaced_utc.empty() ? Json(nullptr) : Json(v.replaced_utc)},
              {"withdrawn", v.withdrawn ? Json{{"utc", v.withdrawn->withdrawn_utc},
                                               {"user", v.withdrawn->user},
                                               {"reason", v.withdrawn->reason}}
                                        : Json(nullptr)}};
}

}  // namespace accelcal::certificate
