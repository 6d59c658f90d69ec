// The optional back ends (decision 0027): a module declares its back end's entry point weak,
// so that it is null in a program that does not link the back end, and says so in words.
// Internal.
#pragma once

#include <string>

namespace accelcal::detail {

/// "the PostgreSQL back end is not in this program: link accelcal::store_postgresql (a build
/// of accelcal has it unless configured with -DACCELCAL_WITH_POSTGRESQL=OFF)"
inline std::string missing_backend(const std::string& what, const std::string& target,
                                   const std::string& option) {
  return "the " + what + " is not in this program: link accelcal::" + target +
         " (a build of accelcal has it unless configured with -D" + option + "=OFF)";
}

}  // namespace accelcal::detail
