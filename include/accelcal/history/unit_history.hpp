// A unit's history read from the run database: every complete run of the unit (by its serial:
// the run's unit, or the serial of its plan's [item]) analysed under its own stored plan, in
// date order, each coefficient followed across them (history.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/core/gravity.hpp"
#include "accelcal/history/history.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::history {

struct Calibration {
  long run_id = 0;
  std::string date_utc;  ///< the last reading's time
  std::string plan;      ///< the plan's file name
  /// What its coefficients are per: "g_n", or "local_g" (the site's gravity assumed). A run
  /// converted (HistoryOptions::convert_local_g) is "g_n" with a note.
  std::string gravity_per = "g_n";
  gravity::SiteGravity gravity;  ///< the site's gravity it was analysed with
};

struct UnitHistory {
  std::string serial;
  std::vector<Calibration> calibrations;  ///< in date order
  std::vector<CoefficientHistory> coefficients;
  std::vector<std::string> notes;  ///< runs left out, and why
  /// Other spellings of the unit's name in the database (case, width, white space), each
  /// group as store::describe words it.
  std::vector<std::string> possible_duplicates;
  /// The earliest recommended next calibration over the coefficients with an interval.
  std::string next_calibration_utc;
  std::string next_calibration_basis;  ///< which coefficient decides it, or why there is none
};

/// Throws accelcal::Error naming the database when it holds no complete run of `serial`.
UnitHistory unit_history(const store::Store& db, const std::string& serial,
                         const calibration::Catalogue& catalogue, const HistoryOptions& options);

/// The history as a self-contained HTML page: per coefficient its values with U bars against
/// the date, the drift line with its prediction band, the tolerance limits and the recommended
/// date; the JSON of history_json embedded.
std::string history_html(const UnitHistory& h, const HistoryOptions& options);

}  // namespace accelcal::history
