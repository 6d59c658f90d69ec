#include "quantity_option.hpp"

#include <fmt/format.h>

#include "accelcal/core/error.hpp"
#include "accelcal/units/unit.hpp"

namespace accelcal::cli {

CLI::Validator in_unit(const std::string& unit, const std::string& option) {
  return CLI::Validator(
      [unit, option](std::string& s) -> std::string {
        try {
          s = fmt::format("{:.17g}", units::value_in(s, unit, option));
          return {};
        } catch (const Error& e) {
          return e.message();
        }
      },
      "", "");
}

}  // namespace accelcal::cli
