#include "accelcal/core/gravity.hpp"

#include <cmath>

#include "accelcal/core/check.hpp"
#include "accelcal/core/constants.hpp"
#include "accelcal/core/units.hpp"

namespace accelcal::gravity {

namespace g80 = constants::grs80;

// [Moritz2000] Somigliana: gamma = gamma_e (1 + k sin^2 phi) / sqrt(1 - e^2 sin^2 phi).
double normal_gravity_on_ellipsoid_m_per_s2(double latitude_deg) {
  check::in_range(latitude_deg, -90.0, 90.0, "latitude_deg");
  const double s = std::sin(units::deg_to_rad(latitude_deg));
  const double s2 = s * s;
  return g80::normal_gravity_equator_m_per_s2 * (1.0 + g80::somigliana_k * s2) /
         std::sqrt(1.0 - g80::first_eccentricity_squared * s2);
}

// [HofmannWellenhofMoritz2006] §2.10, series for normal gravity above the ellipsoid:
// gamma_h = gamma [1 - (2/a)(1 + f + m - 2 f sin^2 phi) h + (3/a^2) h^2].
double normal_gravity_m_per_s2(double latitude_deg, double height_m) {
  check::in_range(height_m, -12000.0, 12000.0, "height_m");
  const double gamma = normal_gravity_on_ellipsoid_m_per_s2(latitude_deg);
  const double s = std::sin(units::deg_to_rad(latitude_deg));
  const double a = g80::semi_major_axis_m;
  const double f = g80::flattening;
  const double linear = (2.0 / a) * (1.0 + f + g80::m - 2.0 * f * s * s) * height_m;
  const double quadratic = 3.0 * height_m * height_m / (a * a);
  return gamma * (1.0 - linear + quadratic);
}

double normal_gravity_g(double latitude_deg, double height_m) {
  return units::m_per_s2_to_g(normal_gravity_m_per_s2(latitude_deg, height_m));
}

}  // namespace accelcal::gravity
