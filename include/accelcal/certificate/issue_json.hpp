// Stored certificates' documents and records as JSON (docs/certificate.md), and the check of a
// file against them.
#pragma once

#include <ostream>
#include <string>

#include "accelcal/certificate/content_json.hpp"
#include "accelcal/certificate/issue.hpp"
#include "accelcal/certificate/issue_files.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::certificate {

/// The certificate's stored document, checked first against the SHA-256 stored with it (schema
/// 8; a certificate without one, through the page it renders). Throws accelcal::Error naming
/// the certificate and `database` when it does not match: the document was changed in the
/// database after issue.
nlohmann::ordered_json document_of(const store::Certificate& c, const std::string& database = "");

/// A certificate's record as `certificate issue|list|show --json` write it (docs/certificate.md).
nlohmann::ordered_json record_json(const store::Certificate& c);

/// verify_html for a page, verify_dcc for a DCC (is_xml); with `db` also whether the file is
/// the page or the DCC stored when it was issued (its SHA-256): that finds a file forged with a
/// recomputed document hash too.
Verification verify(const std::string& html, const store::Store* db);

/// `certificate issue --json`: the record with the files written.
nlohmann::ordered_json issued_files_json(const IssueFilesResult& result);

/// "FILE: certificate N is intact (document SHA-256 ...)" or "FILE: NOT intact: why".
void print_verification(std::ostream& out, const std::string& file, const Verification& v);

/// `certificate verify --json`.
nlohmann::ordered_json verification_json(const std::string& file, const Verification& v);

}  // namespace accelcal::certificate
