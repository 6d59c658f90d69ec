// Issuing a certificate of a stored run: analysed under its stored plan, numbered by the run
// database (Store::issue_certificate), rendered, and stored with its document and the page's
// SHA-256; issuing a run again is an amendment of its latest certificate ([ISO17025] §7.8.8).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/certificate/content.hpp"
#include "accelcal/certificate/lab_profile.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::certificate {

struct Issued {
  store::Certificate certificate;  ///< as stored (its document and the page's SHA-256)
  std::string html;                ///< the page, whose SHA-256 is certificate.sha256
  std::string dcc;  ///< its DCC, with options.with_dcc (SHA-256 certificate.dcc_sha256)
};

/// Throws accelcal::Error naming the database for a run that is not there or not complete,
/// one without a stored plan or without a result to state, an instrument missing from the
/// inventory or overdue (gather), or whatever the store refuses; nothing is stored then.
/// `stage`, when given, is called with the page and the DCC inside the issuing transaction,
/// before the number is committed: a front end writes its files there (file::StagedOutput), so
/// that a file that cannot be written (a missing directory, a full disk) leaves the number
/// unused instead of burnt.
Issued issue(store::Store& db, long run_id, const LabProfile& lab,
             const calibration::Catalogue& catalogue, const GatherOptions& options,
             const std::function<void(const Issued&)>& stage = {});

/// The page of a stored certificate, rendered again from its document: the bytes issued, unless
/// a later version of accelcal makes pages otherwise (their SHA-256 then differs from c.sha256).
std::string page_of(const store::Certificate& c);

/// The DCC of a stored certificate, written again from its document and page: the same bytes as
/// when it was issued. Throws accelcal::Error for a certificate issued without one, and when
/// the bytes written again are not those issued (another version of the writer).
std::string dcc_of(const store::Certificate& c);

/// What `db check` finds of the stored certificates: each whose document does not match its
/// checksum (document_of), one line each; empty when all are intact.
std::vector<std::string> changed_certificates(const store::Store& db);

/// `db check`: every check the database offers (SQLite's full integrity check, or on
/// PostgreSQL the store's own invariants) and, at the current schema, the stored certificates'
/// checksums. "ok", or the problems found joined by "; ".
std::string check_database(const store::Store& db);

/// The latest certificate issued for `run_id` (the one issuing it again amends), if any.
std::optional<store::Certificate> latest_of_run(const store::Store& db, long run_id);

}  // namespace accelcal::certificate
