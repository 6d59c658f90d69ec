// A certificate's content as the document embedded in it (docs/certificate.md), the page
// rendered from that document, and what `certificate verify` finds in a page.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "accelcal/certificate/content.hpp"
#include "accelcal/store/people.hpp"

namespace accelcal::certificate {

using Json = nlohmann::ordered_json;

/// The document embedded in the certificate (docs/certificate.md).
Json document(const Content& c);

/// The certificate as a self-contained HTML page for A4 in the document's language (labels.hpp):
/// the number, "Page x of y" and the document's SHA-256 on every printed page, the document
/// embedded (script type application/json).
std::string render_html(const Json& document);

/// SHA-256 of the document as embedded (its compact JSON text).
std::string document_sha256(const Json& document);

/// What `certificate verify` finds in a certificate file.
struct Verification {
  bool intact = false;
  std::string number;
  std::string document_sha256;
  std::string reason;  ///< why not intact
  Json document;       ///< the embedded document, where it could be read
  /// Compared with the database (verify with a Store): the certificate that replaces this one
  /// ([ISO17025] §7.8.8), and when it was issued. The file is then intact but not in force.
  std::string replaced_by;
  std::string replaced_utc;
  /// Compared with the database: withdrawn without a replacement, when, by whom and why.
  std::optional<store::Withdrawal> withdrawn;
  /// Intact, and neither replaced nor withdrawn as far as the check could tell.
  bool in_force() const { return intact && replaced_by.empty() && !withdrawn; }
};

/// The embedded document read back from `html`, the page rendered again from it and compared
/// with the file byte for byte: any change to a shown number or to the document breaks it.
Verification verify_html(const std::string& html);

}  // namespace accelcal::certificate
