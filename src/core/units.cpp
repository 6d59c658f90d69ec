#include "accelcal/core/units.hpp"

#include <array>

namespace accelcal::units {

namespace {
constexpr std::array<ElectricalUnit, 6> kElectricalUnits{{
    {OutputKind::voltage, 1.0, "V"},
    {OutputKind::voltage, milli, "mV"},
    {OutputKind::voltage, micro, "uV"},
    {OutputKind::current, 1.0, "A"},
    {OutputKind::current, milli, "mA"},
    {OutputKind::current, micro, "uA"},
}};
}  // namespace

std::optional<ElectricalUnit> parse_electrical_unit(std::string_view symbol) {
  for (const auto& u : kElectricalUnits) {
    if (u.symbol == symbol) return u;
  }
  return std::nullopt;
}

std::string_view electrical_unit_symbols() {
  return "V, mV, uV, A, mA, uA";
}

}  // namespace accelcal::units
