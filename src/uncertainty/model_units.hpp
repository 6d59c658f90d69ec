// Dimensional analysis of a model's equations (docs/uncertainty-file.md, "Units").
#pragma once

#include <string>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/uncertainty/expression.hpp"
#include "accelcal/units/unit.hpp"

namespace accelcal::uncertainty::detail {

struct UnitChecked {
  Expression expression;  ///< with the conversion factors in place
  units::Unit unit;       ///< of the expression's value
};

/// Checks that `e` is dimensionally consistent when its variable slot i is in units
/// `variable_units[i]`, and returns it with conversion factors inserted: the terms of a sum
/// (and the arguments of min, max and atan2) converted to the first term's unit, and the
/// arguments of sin, cos, tan, exp, log and the other functions converted to a pure number.
/// Throws accelcal::Error at `where` (column advanced to the offending operator) naming the
/// terms and their units.
UnitChecked check_units(const Expression& e, const std::vector<units::Unit>& variable_units,
                        const std::string& output, const SourceLocation& where);

}  // namespace accelcal::uncertainty::detail
