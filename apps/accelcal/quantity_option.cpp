#include "quantity_option.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "accelcal/core/error.hpp"
#include "accelcal/units/unit.hpp"

namespace accelcal::cli {

namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

}  // namespace

double quantity_in(const std::string& text, const std::string& unit, const std::string& option) {
  const std::string t = trimmed(text);
  const char* first = t.data();
  const char* last = t.data() + t.size();
  if (first != last && *first == '+') ++first;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc()) {
    throw Error("'" + text + "' is not a number (give e.g. " + option + " 500, or " + option +
                " '500 " + unit + "')");
  }
  const std::string written = trimmed(std::string(end, last));
  // A bare number is the option's own (NaN and infinity too: the option's check refuses them).
  if (written.empty()) return value;
  const auto from = units::Unit::try_parse(written);
  const units::Unit to = units::Unit::parse(unit);
  if (!from || !from->is_linear()) {
    throw Error("'" + written + "' in '" + text + "' is not a unit: give the number in " + unit +
                " (the unit in the option's name), or with a unit such as " + unit);
  }
  if (!from->commensurable(to)) {
    throw Error("'" + text + "' is in " + written + ", which does not measure what " + unit +
                " does: give the number in " + unit);
  }
  return from->convert(value, to);
}

CLI::Validator in_unit(const std::string& unit, const std::string& option) {
  return CLI::Validator(
      [unit, option](std::string& s) -> std::string {
        try {
          s = fmt::format("{:.17g}", quantity_in(s, unit, option));
          return {};
        } catch (const Error& e) {
          return e.message();
        }
      },
      "", "");
}

}  // namespace accelcal::cli
