// The lab's instruments and their calibrations (issue 18): what a certificate's traceability
// statement names for each instrument of a run ([ISO17025] §7.8.4.1, §6.5), read once from an
// inventory file (TOML, docs/lab-profile.md; examples/lab/instruments.toml).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace accelcal::certificate {

/// One instrument of the lab and its current calibration.
struct InventoryEntry {
  std::string role;  ///< dmm, level, encoder, thermometer, resistor: as a run records it
  /// For an instrument that answers *IDN?: its manufacturer, model and serial as it answers
  /// (the firmware field is not compared); else how people name it.
  std::string identity;
  std::string certificate;    ///< its calibration certificate's number
  std::string calibrated_by;  ///< the laboratory that issued that certificate
  std::string due;            ///< the date its calibration is due, YYYY-MM-DD
  /// Where the entry names the DCC of its calibration certificate (`dcc`): that file, and its
  /// SHA-256 (the certificate, its issuer and the due date were read from it).
  std::string dcc;
  std::string dcc_sha256;
  std::size_t line = 0;  ///< where it is in the file (messages)
};

struct Inventory {
  std::string file;
  std::vector<InventoryEntry> instruments;

  /// The entry for an instrument of `role` that a run recorded as `identity` (its *IDN?
  /// reply: manufacturer, model and serial must match, case and spaces aside), or, with an
  /// empty `identity`, the one entry of that role. Null when there is none.
  const InventoryEntry* find(const std::string& role, const std::string& identity) const;
};

/// Reads an inventory. Throws accelcal::Error naming the file, line and key for a missing or
/// malformed entry, an unknown key, a due date that is not a date, and two entries of one
/// instrument.
Inventory read_inventory(const std::string& path);
/// The same from text; `file` names it in messages.
Inventory parse_inventory(const std::string& text, const std::string& file);

/// Whether two *IDN? replies name the same instrument: their first three fields
/// (manufacturer, model, serial) equal, case and surrounding spaces aside.
bool same_instrument(const std::string& idn_a, const std::string& idn_b);

}  // namespace accelcal::certificate
