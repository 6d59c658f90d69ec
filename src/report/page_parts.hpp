// Internal to the report module: what the certificate's sections share, and the chart
// sections (page_charts.cpp). Each section takes the report document (page.hpp)
// and returns its HTML.
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace accelcal::report::detail {

using Json = nlohmann::ordered_json;

std::string esc(const std::string& s);
/// An element id from free text (a serial number): letters, digits and '-' only.
std::optional<double> number(const Json& j, const char* key);
std::string text(const Json& j, const char* key, const std::string& otherwise = "—");
/// doc[key], or null when it is absent or null.
const Json* section(const Json& doc, const char* key);
/// The budget output (value, U, k) of one run, when the budget has it.
const Json* run_output(const Json* budget, const std::string& unit, long run, const char* name);
/// The budget at the first unit's own mean readings when the document has it (unit_monte_carlo),
/// else the one at the plan's nominal readings; unit_output: one of its outputs.
const Json& unit_budget(const Json& budget);
const Json* unit_output(const Json* budget, const char* name);
/// Where unit_budget was evaluated, in words.
std::string readings_text(const Json& budget);
std::vector<std::string> units_of(const Json& fits);
std::string row(std::initializer_list<std::string> cells, bool header = false);
std::string figure(const std::string& svg, const std::string& caption);

extern const char* const kColors[8];

std::string residual_chart(const Json& doc);
std::string run_charts(const Json& doc, const Json* budget);
std::string monte_carlo_chart(const Json* budget);
std::string allan_chart(const Json& doc);
std::string temperature_chart_section(const Json& doc);
/// One static test's part of section 11 (static_test_charts.cpp has the others).
std::string turn_on_part(const Json& turn_on);
/// The static tests the document has (turn-on, warm-up, bias stability, threshold), each under
/// an <h3>; empty when it has none.
std::string static_tests_parts(const Json& doc);
/// Section 11: the other static tests of the run, or that there are none, and where the
/// linearity is.
std::string static_tests_section(const Json& doc);

}  // namespace accelcal::report::detail
