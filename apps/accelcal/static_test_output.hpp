// The other static tests' results as tables for people (their JSON: accelcal/analysis/
// static_tests.hpp and turn_on.hpp).
#pragma once

#include <ostream>
#include <string>

#include "accelcal/analysis/analysis_json.hpp"

namespace accelcal::cli {

void print_turn_on(std::ostream& out, const analysis::Json& t);
/// A warm-up, bias stability or threshold document under its key.
void print_static_test(std::ostream& out, const std::string& key, const analysis::Json& doc);

}  // namespace accelcal::cli
