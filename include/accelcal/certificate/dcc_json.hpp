// The DCC written from a certificate's document, read into JSON (`dcc read --json`), and
// verified against the document it carries.
#pragma once

#include <string>

#include "accelcal/certificate/content_json.hpp"
#include "accelcal/certificate/dcc.hpp"

namespace accelcal::certificate {

/// The DCC of an issued certificate: from its document (content_json.hpp, document()) and the
/// page rendered from it, which it carries as its dcc:document. Every text element is written in
/// English and in Chinese. Validated against the schema before it is returned: a document that
/// does not validate is a defect of this library (std::logic_error), never written. Throws
/// accelcal::Error when the document lacks what a DCC must state: the lab's country ([lab]
/// country in the lab profile).
std::string dcc_xml(const Json& document, const std::string& html);

/// `dcc read --json` (docs/json.md).
nlohmann::ordered_json dcc_json(const Dcc& d);

/// A DCC read back: valid, its page intact (verify_html), and the DCC written again from that
/// page's document and the page the same bytes as the file.
Verification verify_dcc(const std::string& xml);

}  // namespace accelcal::certificate
