// Test helper: the message of the accelcal::Error a call throws.
#pragma once

#include <string>

#include "accelcal/core/error.hpp"

namespace accelcal::testing {

/// Calls f; returns what() of the accelcal::Error it throws, or "" when it throws none (so a
/// comparison with the expected message fails visibly).
template <class F>
std::string error_message(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace accelcal::testing
