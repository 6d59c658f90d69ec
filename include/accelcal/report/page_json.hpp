// The calibration report rendered from its JSON document (docs/json.md, "report"), and the
// document as the data island every page embeds.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace accelcal::report {

/// The report for the document `doc` (keys: report, identification, fit, budget, allan; every
/// one but report and fit may be null).
std::string report_html(const nlohmann::ordered_json& doc);

/// A document as the text of a `<script type="application/json">` element: its compact JSON
/// with `<`, `>` and `&` written as `\u` escapes, so that no string in it can end the element.
std::string data_island(const nlohmann::ordered_json& doc);

}  // namespace accelcal::report
