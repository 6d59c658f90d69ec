// The calibration report: one self-contained HTML file (inline SVG charts and style, no
// scripts, fonts or images from anywhere) in the spirit of a calibration certificate
// (JJF 2084-2023 Annex B): identification of the unit and the station, conditions, method,
// results with their expanded uncertainty and coverage factor, the budget, the charts an
// engineer looks at first, and the validation verdicts. The file is well-formed XML as well
// as HTML, so it can be checked by any XML parser.
//
// It is rendered from one JSON document (docs/json.md, "report"), the same numbers
// `accelcal report --json` writes; the document is also embedded in the file, in a
// <script type="application/json" id="accelcal-report-data"> element, for machines.
#pragma once

#include <string>

namespace accelcal::report {

/// `value` and its expanded uncertainty `U`, both to the decimal place of U's second
/// significant digit (JCGM 100 7.2.6, by accelcal/core/rounding.hpp): (0.1998352, 3.33e-5)
/// gives {"0.199835", "0.000033"}.
struct Rounded {
  std::string value, uncertainty;
};
Rounded round_to_uncertainty(double value, double U);

/// `v` to `digits` significant digits, in fixed notation where that is short enough.
std::string significant(double v, int digits);

/// A unit as printed: ug → µg, ug/g2 → µg/g², urad → µrad, others unchanged.
std::string pretty_unit(const std::string& unit);

}  // namespace accelcal::report
