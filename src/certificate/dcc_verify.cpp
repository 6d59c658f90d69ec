// Checking a DCC as a certificate file, and the DCC's writer and reader from their back end
// (dcc_module.hpp) where the program links it.
#include <string>

#include "accelcal/certificate/content_json.hpp"
#include "accelcal/certificate/dcc.hpp"
#include "accelcal/certificate/dcc_json.hpp"
#include "accelcal/core/error.hpp"
#include "backend.hpp"
#include "dcc_module.hpp"

namespace accelcal::certificate {

namespace {

const detail::DccModule& module() {
  if (accelcal_certificate_dcc_module == nullptr) {
    throw Error(
        accelcal::detail::missing_backend("Digital Calibration Certificate writer and reader",
                                          "certificate_dcc", "ACCELCAL_WITH_DCC"));
  }
  return *accelcal_certificate_dcc_module();
}

}  // namespace

std::string dcc_xml(const Json& document, const std::string& html) {
  return module().write(document, html);
}

Dcc read_dcc(std::string_view xml, const std::string& file, const std::string& language) {
  return module().read(xml, file, language);
}

bool is_xml(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  return first != std::string_view::npos && text.substr(first, 1) == "<" &&
         text.substr(first, 9) != "<!DOCTYPE" && text.substr(first, 9) != "<!doctype" &&
         text.substr(first, 5) != "<html";
}

Verification verify_dcc(const std::string& text) {
  Verification v;
  Dcc d;
  try {
    d = read_dcc(text, "the DCC");
  } catch (const Error& e) {
    v.reason = e.message();
    return v;
  }
  v.number = d.number;
  if (d.embedded_mime_type != "text/html" || d.embedded.empty()) {
    v.reason = "the DCC carries no certificate page (dcc:document): not a DCC accelcal issued";
    return v;
  }
  const Verification page = verify_html(d.embedded);
  if (!page.intact) {
    v.reason = "the certificate page it carries is not intact: " + page.reason;
    return v;
  }
  v.document_sha256 = page.document_sha256;
  v.document = page.document;
  std::string again;
  try {
    again = dcc_xml(page.document, d.embedded);
  } catch (const std::exception& e) {
    v.reason = std::string("the DCC cannot be written again from its certificate: ") + e.what();
    return v;
  }
  if (again != text) {
    v.reason =
        "the DCC differs from the one its certificate's document makes: it was changed after "
        "issue";
    return v;
  }
  v.intact = true;
  return v;
}

}  // namespace accelcal::certificate
