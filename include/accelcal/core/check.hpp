// NaN-safe checks for values that cross a boundary. Each comparison is written so that a NaN
// fails it: `!(x > 0)` is true for NaN, `x <= 0` is not.
#pragma once

#include <cmath>
#include <string>
#include <string_view>

#include "accelcal/core/error.hpp"

namespace accelcal::check {

inline void finite(double value, std::string_view name) {
  if (!std::isfinite(value)) {
    throw Error(std::string(name) + " must be a finite number, got " + format_number(value));
  }
}

inline void positive(double value, std::string_view name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw Error(std::string(name) + " must be a finite number > 0, got " + format_number(value));
  }
}

inline void non_negative(double value, std::string_view name) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw Error(std::string(name) + " must be a finite number >= 0, got " + format_number(value));
  }
}

/// Checks lo <= value <= hi (closed interval).
inline void in_range(double value, double lo, double hi, std::string_view name) {
  if (!(value >= lo && value <= hi)) {
    throw Error(std::string(name) + " must lie in [" + format_number(lo) + ", " +
                format_number(hi) + "], got " + format_number(value));
  }
}

}  // namespace accelcal::check
