// Physical and geodetic constants, each with its source (keys in docs/references.md).
#pragma once

#include <numbers>

namespace accelcal::constants {

/// Standard acceleration of gravity g_n, m/s^2 (exact by definition; 3rd CGPM 1901, [SI2019]).
inline constexpr double standard_gravity_m_per_s2 = 9.80665;

inline constexpr double pi = std::numbers::pi;

/// Geodetic Reference System 1980 [Moritz2000]: defining and derived constants.
namespace grs80 {
inline constexpr double semi_major_axis_m = 6378137.0;                   // a, defining
inline constexpr double flattening = 1.0 / 298.257222101;                // f, derived
inline constexpr double normal_gravity_equator_m_per_s2 = 9.7803267715;  // gamma_e
inline constexpr double normal_gravity_pole_m_per_s2 = 9.8321863685;     // gamma_p
inline constexpr double somigliana_k = 0.001931851353;  // (b gamma_p)/(a gamma_e) - 1
inline constexpr double first_eccentricity_squared = 0.00669438002290;  // e^2
inline constexpr double m = 0.00344978600308;                           // omega^2 a^2 b / GM
}  // namespace grs80

/// World Geodetic System 1984 [NIMA2000] §3-4: Somigliana's closed form with these constants.
namespace wgs84 {
inline constexpr double semi_major_axis_m = 6378137.0;                   // a, defining
inline constexpr double flattening = 1.0 / 298.257223563;                // f, defining
inline constexpr double normal_gravity_equator_m_per_s2 = 9.7803253359;  // gamma_e
inline constexpr double somigliana_k = 0.00193185265241;
inline constexpr double first_eccentricity_squared = 0.00669437999013;  // e^2
inline constexpr double m = 0.00344978650684;                           // omega^2 a^2 b / GM
}  // namespace wgs84

/// Newtonian constant of gravitation, m^3 kg^-1 s^-2 ([CODATA2018]).
inline constexpr double gravitational_constant = 6.67430e-11;

}  // namespace accelcal::constants
