// Options whose name carries their unit (--resistance-ohm) also take a value written with a
// unit, as people type it: 500, 500Ω, 500 ohm, 0.5 kOhm. The unit is read by UDUNITS-2
// (accelcal/units/unit.hpp) and the value converted to the option's unit; a unit of another
// quantity, or one that is not known, is refused with the option's unit named.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace accelcal::cli {

/// The value of option `option` in `unit` (a UDUNITS-2 unit: "ohm", "rad", "Hz", "degC", ...).
/// Throws accelcal::Error saying what was wrong and what would be right (the message does not
/// repeat the option's name at its start: the command line's parser puts it there).
double quantity_in(const std::string& text, const std::string& unit, const std::string& option);

/// A CLI11 transformer: the option's text replaced by its value in `unit`.
CLI::Validator in_unit(const std::string& unit, const std::string& option);

}  // namespace accelcal::cli
