#include "accelcal/core/gravity.hpp"

#include <fmt/format.h>

#include <cmath>

#include "accelcal/core/check.hpp"
#include "accelcal/core/constants.hpp"
#include "accelcal/core/units.hpp"

namespace accelcal::gravity {

namespace {

struct Ellipsoid {
  double gamma_e, k, e2, a, f, m;
};
constexpr Ellipsoid kGrs80{constants::grs80::normal_gravity_equator_m_per_s2,
                           constants::grs80::somigliana_k,
                           constants::grs80::first_eccentricity_squared,
                           constants::grs80::semi_major_axis_m,
                           constants::grs80::flattening,
                           constants::grs80::m};
constexpr Ellipsoid kWgs84{constants::wgs84::normal_gravity_equator_m_per_s2,
                           constants::wgs84::somigliana_k,
                           constants::wgs84::first_eccentricity_squared,
                           constants::wgs84::semi_major_axis_m,
                           constants::wgs84::flattening,
                           constants::wgs84::m};

double sin2_latitude(double latitude_deg) {
  check::in_range(latitude_deg, -90.0, 90.0, "latitude_deg");
  const double s = std::sin(units::deg_to_rad(latitude_deg));
  return s * s;
}

// [Moritz2000] Somigliana: gamma = gamma_e (1 + k sin^2 phi) / sqrt(1 - e^2 sin^2 phi).
double somigliana(const Ellipsoid& e, double latitude_deg) {
  const double s2 = sin2_latitude(latitude_deg);
  return e.gamma_e * (1.0 + e.k * s2) / std::sqrt(1.0 - e.e2 * s2);
}

// [HofmannWellenhofMoritz2006] §2.10, series for normal gravity above the ellipsoid:
// gamma_h = gamma [1 - (2/a)(1 + f + m - 2 f sin^2 phi) h + (3/a^2) h^2].
double above_ellipsoid(const Ellipsoid& e, double latitude_deg, double height_m) {
  check::in_range(height_m, -12000.0, 12000.0, "height_m");
  const double gamma = somigliana(e, latitude_deg);
  const double s2 = sin2_latitude(latitude_deg);
  const double linear = (2.0 / e.a) * (1.0 + e.f + e.m - 2.0 * e.f * s2) * height_m;
  const double quadratic = 3.0 * height_m * height_m / (e.a * e.a);
  return gamma * (1.0 - linear + quadratic);
}

// [Moritz2000] the series form of GRS80 normal gravity (the International Gravity Formula 1980):
// gamma = 9.780327 (1 + 0.0053024 sin^2 phi - 0.0000058 sin^2 2 phi) m/s^2, good to about
// 1e-6 m/s^2, with the mean free-air gradient -3.086e-6 s^-2 for the height.
double igf1980(double latitude_deg, double height_m) {
  check::in_range(height_m, -12000.0, 12000.0, "height_m");
  const double s2 = sin2_latitude(latitude_deg);
  const double sin_2phi = std::sin(2.0 * units::deg_to_rad(latitude_deg));
  return 9.780327 * (1.0 + 0.0053024 * s2 - 0.0000058 * sin_2phi * sin_2phi) - 3.086e-6 * height_m;
}

void check_site_value(double value_m_per_s2, const char* what) {
  if (!(value_m_per_s2 >= lowest_m_per_s2 && value_m_per_s2 <= highest_m_per_s2)) {
    throw Error(
        fmt::format("{} {} m/s^2 is not gravity on the Earth's surface: it lies between "
                    "{} and {} m/s^2 (9.78 at the equator, 9.83 at the poles)",
                    what, format_number(value_m_per_s2), lowest_m_per_s2, highest_m_per_s2));
  }
}

}  // namespace

double normal_gravity_on_ellipsoid_m_per_s2(double latitude_deg) {
  return somigliana(kGrs80, latitude_deg);
}

double normal_gravity_m_per_s2(double latitude_deg, double height_m) {
  return above_ellipsoid(kGrs80, latitude_deg, height_m);
}

double normal_gravity_g(double latitude_deg, double height_m) {
  return units::m_per_s2_to_g(normal_gravity_m_per_s2(latitude_deg, height_m));
}

const char* to_string(Formula f) {
  switch (f) {
    case Formula::grs80:
      return "grs80";
    case Formula::wgs84:
      return "wgs84";
    case Formula::igf1980:
      return "igf1980";
  }
  return "grs80";
}

std::optional<Formula> parse_formula(const std::string& name) {
  for (Formula f : {Formula::grs80, Formula::wgs84, Formula::igf1980}) {
    if (name == to_string(f)) return f;
  }
  return std::nullopt;
}

double normal_gravity_m_per_s2(double latitude_deg, double height_m, Formula formula) {
  switch (formula) {
    case Formula::grs80:
      return above_ellipsoid(kGrs80, latitude_deg, height_m);
    case Formula::wgs84:
      return above_ellipsoid(kWgs84, latitude_deg, height_m);
    case Formula::igf1980:
      return igf1980(latitude_deg, height_m);
  }
  return above_ellipsoid(kGrs80, latitude_deg, height_m);
}

// [HofmannWellenhofMoritz2006] §3.3, the Bouguer plate: A_B = 2 pi G rho h.
double bouguer_plate_m_per_s2(double density_kg_per_m3, double height_m) {
  check::positive(density_kg_per_m3, "terrain_density_kg_per_m3");
  check::finite(height_m, "height_m");
  return 2.0 * constants::pi * constants::gravitational_constant * density_kg_per_m3 * height_m;
}

const char* to_string(Origin o) {
  switch (o) {
    case Origin::measured:
      return "measured";
    case Origin::computed:
      return "computed";
    case Origin::assumed:
      return "assumed";
  }
  return "assumed";
}

SiteGravity assumed_standard() {
  SiteGravity g;
  g.source = "not measured: taken as g_n";
  return g;
}

SiteGravity measured(double value_m_per_s2, double std_uncertainty_m_per_s2, std::string source,
                     std::string site) {
  check_site_value(value_m_per_s2, "the measured gravity");
  check::non_negative(std_uncertainty_m_per_s2, "the gravity's standard uncertainty");
  SiteGravity g;
  g.origin = Origin::measured;
  g.value_m_per_s2 = value_m_per_s2;
  g.std_uncertainty_m_per_s2 = std_uncertainty_m_per_s2;
  g.source = std::move(source);
  g.site = std::move(site);
  return g;
}

SiteGravity computed(const ComputedSpec& spec) {
  check::non_negative(spec.std_uncertainty_m_per_s2, "the gravity's standard uncertainty");
  SiteGravity g;
  g.origin = Origin::computed;
  g.value_m_per_s2 = normal_gravity_m_per_s2(spec.latitude_deg, spec.height_m, spec.formula);
  std::string how = fmt::format("{} normal gravity at latitude {} deg, height {} m",
                                spec.formula == Formula::igf1980 ? "IGF 1980"
                                : spec.formula == Formula::wgs84 ? "WGS84"
                                                                 : "GRS80",
                                format_number(spec.latitude_deg), format_number(spec.height_m));
  if (spec.terrain_density_kg_per_m3) {
    g.value_m_per_s2 -= bouguer_plate_m_per_s2(*spec.terrain_density_kg_per_m3, spec.height_m);
    how += fmt::format(", less the Bouguer plate of {} kg/m^3",
                       format_number(*spec.terrain_density_kg_per_m3));
  }
  check_site_value(g.value_m_per_s2, "the computed gravity");
  g.std_uncertainty_m_per_s2 = spec.std_uncertainty_m_per_s2;
  g.source = how;
  g.site = spec.site;
  g.latitude_deg = spec.latitude_deg;
  g.height_m = spec.height_m;
  return g;
}

double k1_per_standard_gravity(double k1_per_local_g, double local_gravity_m_per_s2) {
  return k1_per_local_g * constants::standard_gravity_m_per_s2 / local_gravity_m_per_s2;
}

std::string describe(const SiteGravity& g) {
  if (!g.per_standard_gravity()) return "local gravity not measured: taken as g_n";
  std::string s = fmt::format("local gravity {:.7f} m/s² ± {:.2g} m/s² (standard uncertainty, {}",
                              g.value_m_per_s2, g.std_uncertainty_m_per_s2, to_string(g.origin));
  if (!g.source.empty()) s += ": " + g.source;
  s += ")";
  if (!g.site.empty()) s += " at " + g.site;
  return s;
}

std::string basis_text(const SiteGravity& g) {
  return g.per_standard_gravity() ? "g = g_n = 9.80665 m/s²"
                                  : "g = local g (local gravity not measured)";
}

}  // namespace accelcal::gravity
