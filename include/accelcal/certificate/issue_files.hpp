// Issuing a certificate to files, as `accelcal certificate issue` does: its page, DCC and PDF
// checked before anything is numbered, written inside the issuing transaction (so that a file
// that cannot be written leaves the number unused), the PDF printed from the page after.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "accelcal/certificate/content.hpp"
#include "accelcal/certificate/issue.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::certificate {

struct IssueFilesOptions {
  std::string database;   ///< the run database: a file (never overwritten) or a postgresql:// URL
  long run = 0;           ///< the run to certify
  std::string catalogue;  ///< the instrument catalogue's directory
  std::string lab;        ///< the lab profile's file (docs/lab-profile.md)
  std::string inventory;  ///< the instrument inventory's file; empty: the lab profile's
  std::string html;       ///< the page's file; empty: none, or beside `pdf` as .html
  std::string pdf;        ///< printed from the page by headless Chromium; empty: none
  std::string dcc;        ///< the DCC's file; empty: none
  bool force = false;     ///< replace existing files
  /// Who issues: in a database with users, an approver signed in with `password` (asked only
  /// then; accelcal::access::authorise). Empty in a database without users.
  std::string user;
  std::function<std::string()> password;
  GatherOptions gather;  ///< its inventory and with_dcc are set from the files above
};

struct IssueFilesResult {
  store::Certificate certificate;
  std::string html;        ///< the page's file; empty: none written
  std::string dcc;         ///< the DCC's file; empty: none written
  std::string pdf;         ///< the PDF's file when written
  bool pdf_asked = false;  ///< a PDF was asked for
  std::string pdf_reason;  ///< why it was not written
  bool usable() const { return !pdf_asked || !pdf.empty(); }
};

/// Throws accelcal::Error before anything is numbered for outputs that would overwrite each
/// other, an input or an existing file (without force), a lab profile, an inventory, a
/// database or a catalogue that cannot be read (in that order), and whatever `issue` refuses.
/// A PDF that could not be printed is not an error: the certificate is issued and its page
/// written, and the result says why.
IssueFilesResult issue_to_files(const IssueFilesOptions& options);

/// "certificate N issued for run R[, replacing M][, written to FILES]".
void print_issued(std::ostream& out, const IssueFilesResult& result);

/// The issued certificates in order of issue: number, run, date, what each replaces.
void print_certificate_list(std::ostream& out, const std::vector<store::Certificate>& all);

/// "DATABASE (BACKEND): RESULT", check_database's result as `db check` prints it.
void print_database_check(std::ostream& out, const store::Store& db, const std::string& result);

}  // namespace accelcal::certificate
