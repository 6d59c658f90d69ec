// Local gravity for a test site: normal gravity from latitude and height, or a measured value.
//
// A tumble test measures the unit's response to the local gravity vector. accelcal states every
// coefficient per g = g_n = 9.80665 m/s² (docs/conventions.md): the input acceleration of a
// position is (g_local / g_n) sin φ in units of g_n, so the site's gravity is an input of every
// fit, with an uncertainty of its own. Only a site whose gravity is *assumed* to be g_n (the
// seed paper's way) gives coefficients per local g, and every output then says so.
#pragma once

#include <optional>
#include <string>

#include "accelcal/core/constants.hpp"

namespace accelcal::gravity {

/// Normal gravity on the GRS80 ellipsoid at geodetic latitude phi, m/s^2.
/// Somigliana's closed formula with the GRS80 constants [Moritz2000].
double normal_gravity_on_ellipsoid_m_per_s2(double latitude_deg);

/// Normal gravity at ellipsoidal height h above the ellipsoid, m/s^2: the ellipsoid value with
/// the second-order free-air series [HofmannWellenhofMoritz2006]. Valid for |h| up to a few km
/// (the truncated terms are below 1e-9 relative there). This is normal gravity: it departs from
/// the true local gravity by the gravity anomaly (up to a few 1e-4 m/s^2); labs that need better
/// enter a measured value.
double normal_gravity_m_per_s2(double latitude_deg, double height_m);

/// Same, in units of standard gravity g_n.
double normal_gravity_g(double latitude_deg, double height_m);

/// The normal-gravity formulas a computed site value may use.
enum class Formula {
  grs80,    ///< Somigliana closed form, GRS80 constants, second-order height series
  wgs84,    ///< the same closed form with the WGS84 constants [NIMA2000]
  igf1980,  ///< the International Gravity Formula 1980 series, free-air -3.086e-6 s^-2 h
};
const char* to_string(Formula f);
std::optional<Formula> parse_formula(const std::string& name);

/// Normal gravity at latitude and ellipsoidal height by `formula`, m/s^2.
double normal_gravity_m_per_s2(double latitude_deg, double height_m, Formula formula);

/// The Bouguer plate's attraction of terrain of density rho and thickness h, m/s^2:
/// 2 pi G rho h ([HofmannWellenhofMoritz2006] §3.3). Subtracted from normal gravity at h for a
/// site on land of that height (the free-air value alone suits a site in the open air).
double bouguer_plate_m_per_s2(double density_kg_per_m3, double height_m);

/// The default standard uncertainty of a computed value: what normal gravity omits, the gravity
/// anomaly, taken as 50 mGal (5e-4 m/s^2, 5e-5 relative): free-air anomalies are tens of mGal
/// over most of the continents, more in mountains ([HofmannWellenhofMoritz2006] §8,
/// docs/conventions.md).
inline constexpr double default_anomaly_u_m_per_s2 = 5e-4;

/// The range a site's gravity may take on the Earth's surface (9.78 at the equator to 9.83 at
/// the poles, with room for heights and anomalies), m/s^2.
inline constexpr double lowest_m_per_s2 = 9.76;
inline constexpr double highest_m_per_s2 = 9.84;

/// How a site's gravity is known.
enum class Origin {
  measured,  ///< a gravimeter survey or a gravity network point, with its certificate
  computed,  ///< normal gravity at the site's latitude and height
  assumed,   ///< taken as g_n without being measured: coefficients are then per local g
};
const char* to_string(Origin o);

/// A site's gravity as a plan or a station file states it (docs/plan-file.md, [gravity]).
struct SiteGravity {
  Origin origin = Origin::assumed;
  double value_m_per_s2 = constants::standard_gravity_m_per_s2;
  double std_uncertainty_m_per_s2 = 0.0;
  std::string site;    ///< the site's name, where stated
  std::string source;  ///< measured: survey and certificate; computed: formula and inputs
  std::optional<double> latitude_deg;  ///< computed: the site's latitude ...
  std::optional<double> height_m;      ///< ... and ellipsoidal height

  /// In units of g_n: the gravity magnitude the fit's input accelerations are made of.
  double value_g() const { return value_m_per_s2 / constants::standard_gravity_m_per_s2; }
  double std_uncertainty_g() const {
    return std_uncertainty_m_per_s2 / constants::standard_gravity_m_per_s2;
  }
  /// true when results are per g_n (the site's gravity measured or computed); false when per
  /// local g (assumed).
  bool per_standard_gravity() const { return origin != Origin::assumed; }
};

/// Gravity assumed to be g_n: the coefficients are per local g.
SiteGravity assumed_standard();

/// A measured value. Throws accelcal::Error for a value outside [lowest, highest] or a negative
/// or non-finite uncertainty.
SiteGravity measured(double value_m_per_s2, double std_uncertainty_m_per_s2, std::string source,
                     std::string site = {});

/// What a computed value is made of.
struct ComputedSpec {
  double latitude_deg = 0.0;
  double height_m = 0.0;
  Formula formula = Formula::grs80;
  /// When given, the Bouguer plate of this density over the height is subtracted.
  std::optional<double> terrain_density_kg_per_m3;
  double std_uncertainty_m_per_s2 = default_anomaly_u_m_per_s2;
  std::string site;
};

/// Normal gravity at the site with the uncertainty of what it omits. Throws accelcal::Error for a
/// latitude outside [-90, 90], a height beyond 12 km, a density <= 0 or a result out of range.
SiteGravity computed(const ComputedSpec& spec);

/// A scale factor per local g as per g_n: K1 g_n / g_L, since the unit's input was g_L sin phi,
/// not g_n sin phi (a bias per local g would be multiplied by g_L / g_n).
double k1_per_standard_gravity(double k1_per_local_g, double local_gravity_m_per_s2);

/// One line for people: "local gravity 9.7941675 m/s² ± 0.0005 m/s² (standard uncertainty,
/// computed: GRS80 normal gravity at ...) at SITE", or "local gravity not measured: taken as g_n".
std::string describe(const SiteGravity& g);

/// What the coefficients are per, for people: "g = g_n = 9.80665 m/s²" or "g = local g (local
/// gravity not measured)".
std::string basis_text(const SiteGravity& g);

}  // namespace accelcal::gravity
