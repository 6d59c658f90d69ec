// Options whose name carries their unit (--resistance-ohm) also take a value written with a
// unit, as people type it: 500, 500Ω, 500 ohm, 0.5 kOhm. The unit is read by UDUNITS-2
// (accelcal/units/unit.hpp, value_in) and the value converted to the option's unit; a unit of
// another quantity, or one that is not known, is refused with the option's unit named.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace accelcal::cli {

/// A CLI11 transformer: the option's text replaced by its value in `unit`
/// (units::value_in; the parser puts the option's name before a message).
CLI::Validator in_unit(const std::string& unit, const std::string& option);

}  // namespace accelcal::cli
