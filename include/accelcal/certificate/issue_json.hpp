// Stored certificates' documents and records as JSON (docs/certificate.md), and the check of a
// file against them.
#pragma once

#include <ostream>
#include <string>
#include <vector>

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

/// `certificate list --json`: record_json of each, in order of issue.
nlohmann::ordered_json certificates_json(const std::vector<store::Certificate>& all);

/// Which issued certificate to show, and the files to write it to again.
struct ShowOptions {
  std::string number;  ///< the certificate's number; empty: the latest of `run`
  long run = 0;
  std::string html;  ///< its page, rendered again from the document as issued; empty: none
  std::string dcc;   ///< its DCC, the bytes issued; empty: none
  bool force = false;
};

struct ShowResult {
  store::Certificate record;
  nlohmann::ordered_json document;  ///< document_of the record: checked before any file
  /// Set when the page written differs from the page issued (another version's presentation
  /// of the same document): what a front end says about it.
  std::string note;
};

/// Throws accelcal::Error naming the database when no such certificate was issued there,
/// when the stored document was changed after issue, and for a file that cannot be written.
ShowResult show_to_files(const store::Store& db, const ShowOptions& options);

/// `certificate show --json`: the record with its document.
nlohmann::ordered_json shown_json(const ShowResult& shown);

/// `db check --json` of check_database's `result`: database, backend, result, ok.
nlohmann::ordered_json database_check_json(const store::Store& db, const std::string& result);

/// "FILE: certificate N is intact (document SHA-256 ...)" or "FILE: NOT intact: why".
void print_verification(std::ostream& out, const std::string& file, const Verification& v);

/// `certificate verify --json`.
nlohmann::ordered_json verification_json(const std::string& file, const Verification& v);

}  // namespace accelcal::certificate
