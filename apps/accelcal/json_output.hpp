// Every --json document the program prints carries the version that produced it (issue 24:
// a result names the exact software, [ISO17025] §7.11).
#pragma once

#include <iostream>

#include "accelcal/core/version.hpp"

namespace accelcal::cli {

/// Prints `doc` indented, with "accelcal_version" (version and commit) added to an object.
template <class Json>
void print_json(Json doc, std::ostream& out = std::cout) {
  if (doc.is_object()) doc["accelcal_version"] = version_line();
  out << doc.dump(2) << '\n';
}

}  // namespace accelcal::cli
