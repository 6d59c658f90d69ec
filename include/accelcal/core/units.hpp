// Unit conversions used at the boundaries (files, command line, reports).
//
// Inside accelcal every quantity is held in one unit per kind: volts, amperes, ohms, radians,
// and accelerations in g (units of standard gravity g_n). Scale factors are A/g, bias g,
// second-order coefficient g/g^2. Conversions happen only where values enter or leave.
#pragma once

#include <optional>
#include <string_view>

#include "accelcal/core/constants.hpp"

namespace accelcal::units {

inline constexpr double milli = 1e-3;
inline constexpr double micro = 1e-6;

inline constexpr double rad_per_deg = constants::pi / 180.0;
inline constexpr double rad_per_arcsec = constants::pi / 648000.0;

constexpr double deg_to_rad(double angle_deg) {
  return angle_deg * rad_per_deg;
}
constexpr double rad_to_deg(double angle_rad) {
  return angle_rad / rad_per_deg;
}
constexpr double arcsec_to_rad(double angle_arcsec) {
  return angle_arcsec * rad_per_arcsec;
}
constexpr double rad_to_arcsec(double angle_rad) {
  return angle_rad / rad_per_arcsec;
}
constexpr double rad_to_urad(double angle_rad) {
  return angle_rad / micro;
}
constexpr double urad_to_rad(double angle_urad) {
  return angle_urad * micro;
}

constexpr double g_to_ug(double accel_g) {
  return accel_g / micro;
}
constexpr double ug_to_g(double accel_ug) {
  return accel_ug * micro;
}
constexpr double g_to_m_per_s2(double accel_g) {
  return accel_g * constants::standard_gravity_m_per_s2;
}
constexpr double m_per_s2_to_g(double accel_m_per_s2) {
  return accel_m_per_s2 / constants::standard_gravity_m_per_s2;
}

constexpr double relative_to_ppm(double ratio) {
  return ratio * 1e6;  // as the JSON's ppm were always made (dividing by micro rounds apart)
}
constexpr double A_per_g_to_mA_per_g(double k1_A_per_g) {
  return k1_A_per_g / milli;
}
constexpr double mA_per_g_to_A_per_g(double k1_mA_per_g) {
  return k1_mA_per_g * milli;
}

/// What an accelerometer output was measured as.
enum class OutputKind { voltage, current };

/// An electrical unit accepted in file headers: its kind and its factor to the SI unit.
struct ElectricalUnit {
  OutputKind kind;
  double to_si;  ///< multiply a value in this unit by to_si to get V or A
  std::string_view symbol;
};

/// Parses "V", "mV", "uV", "A", "mA", "uA" (case-sensitive, as in SI). Empty if unknown.
std::optional<ElectricalUnit> parse_electrical_unit(std::string_view symbol);

/// The list of accepted symbols, for error messages.
std::string_view electrical_unit_symbols();

}  // namespace accelcal::units
