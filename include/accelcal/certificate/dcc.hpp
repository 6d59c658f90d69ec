// The Digital Calibration Certificate ([DCC312]): the machine-readable form of an issued
// certificate, an XML document of PTB's schema whose quantities are D-SI ([DSI210]) values with
// their expanded uncertainty, written beside the printed page with the same number and the same
// numbers, and read back, ours or another lab's (docs/certificate.md, "Digital Calibration
// Certificate").
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace accelcal::certificate {

/// A value of a D-SI quantity in one unit, with its expanded uncertainty where stated.
struct DccValue {
  std::string label;
  double value = 0.0;
  std::string unit;  ///< as D-SI writes it: `\ampere\second\tothe{2}\metre\tothe{-1}`, |mA/g
  std::optional<double> expanded_uncertainty;
  std::optional<double> coverage_factor;
  std::optional<double> coverage_probability;
};

/// One quantity of a measurement result: a D-SI real, or a hybrid of the same quantity in
/// several units (the first in SI where the writer followed D-SI), or a list's members.
struct DccQuantity {
  std::string result;    ///< the dcc:result's name
  std::string name;      ///< the quantity's own name, where it has one
  std::string ref_type;  ///< its refType attribute, where it has one
  std::vector<DccValue> values;
  std::string text;  ///< for a dcc:noQuantity or a result given as text
  int line = 0;      ///< where it is in the file
};

struct DccItem {
  std::string name, manufacturer, model;
  std::vector<std::pair<std::string, std::string>> identifications;  ///< name (or issuer), value
};

/// What `dcc read` reads from a DCC, texts in one language (the requested one where the
/// document has it, else the first).
struct Dcc {
  std::string file;
  std::string schema_version;
  std::string number;  ///< coreData/uniqueIdentifier
  std::string country;
  std::vector<std::string> languages;
  std::string begin_date, end_date;
  std::string laboratory;       ///< the calibration laboratory's name
  std::string customer;         ///< the customer's name
  std::string software;         ///< each dccSoftware name and release, "; " between them
  std::string replaces;         ///< coreData/previousReport's referralID, where it names one
  std::string replaces_sha256;  ///< and its hash value
  /// The date of a statement about the next calibration (a statement whose refType names
  /// "recalibration", with a dcc:date), where the document has one.
  std::string recalibration_date;
  std::vector<DccItem> items;
  std::vector<DccQuantity> quantities;
  std::string embedded_mime_type;  ///< dcc:document's, where it has one
  std::string embedded;            ///< its bytes, decoded
};

/// Reads a DCC, validating it against the schema first. Throws accelcal::Error naming `file`
/// and the line: not well-formed XML, or every problem the schema finds (its own messages).
Dcc read_dcc(std::string_view xml, const std::string& file, const std::string& language = "en");

/// Whether a certificate file is an XML document (a DCC) rather than a page.
bool is_xml(std::string_view text);

}  // namespace accelcal::certificate
