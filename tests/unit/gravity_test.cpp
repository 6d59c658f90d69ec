#include <gtest/gtest.h>

#include <cmath>

#include "accelcal/core/error.hpp"
#include "accelcal/core/gravity.hpp"

namespace accelcal {
namespace {

// GRS80 normal gravity at the equator and the pole, m/s^2 [Moritz2000]. Somigliana's formula
// must reproduce both (the pole value is not an input of the closed form: it checks k and e^2).
TEST(Gravity, Grs80EquatorAndPole) {
  EXPECT_NEAR(gravity::normal_gravity_on_ellipsoid_m_per_s2(0.0), 9.7803267715, 1e-10);
  EXPECT_NEAR(gravity::normal_gravity_on_ellipsoid_m_per_s2(90.0), 9.8321863685, 1e-9);
  EXPECT_NEAR(gravity::normal_gravity_on_ellipsoid_m_per_s2(-90.0), 9.8321863685, 1e-9);
}

// GRS80 normal gravity at 45 deg, 9.806199203 m/s^2 ([Moritz2000], table of normal gravity).
TEST(Gravity, Grs80At45Degrees) {
  EXPECT_NEAR(gravity::normal_gravity_on_ellipsoid_m_per_s2(45.0), 9.806199203, 1e-9);
}

// WGS84 normal gravity at the equator and the pole, 9.7803253359 and 9.8321849378 m/s^2
// ([NIMA2000] table 3.4); the closed form's pole value checks its k and e^2.
TEST(Gravity, Wgs84EquatorAndPole) {
  using gravity::Formula;
  EXPECT_NEAR(gravity::normal_gravity_m_per_s2(0.0, 0.0, Formula::wgs84), 9.7803253359, 1e-10);
  EXPECT_NEAR(gravity::normal_gravity_m_per_s2(90.0, 0.0, Formula::wgs84), 9.8321849378, 1e-9);
}

// The 1980 series ([Moritz2000]) agrees with the closed form to about 1e-6 m/s^2 and has the
// free-air gradient -3.086e-6 s^-2 exactly.
TEST(Gravity, Igf1980SeriesAgreesWithTheClosedForm) {
  using gravity::Formula;
  for (double lat : {0.0, 20.0, 31.2, 45.0, 60.0, 90.0}) {
    EXPECT_NEAR(gravity::normal_gravity_m_per_s2(lat, 0.0, Formula::igf1980),
                gravity::normal_gravity_on_ellipsoid_m_per_s2(lat), 1.5e-6)
        << lat;
  }
  EXPECT_NEAR(gravity::normal_gravity_m_per_s2(45.0, 0.0, Formula::igf1980) -
                  gravity::normal_gravity_m_per_s2(45.0, 100.0, Formula::igf1980),
              3.086e-4, 1e-12);
}

// The Bouguer plate of 2670 kg/m^3 attracts 0.1119 mGal per metre (the standard reduction
// density; 2 pi G rho = 1.1197e-6 s^-2 with G of [CODATA2018]).
TEST(Gravity, BouguerPlate) {
  EXPECT_NEAR(gravity::bouguer_plate_m_per_s2(2670.0, 1.0), 1.1197e-6, 0.0001e-6);
  EXPECT_THROW(gravity::bouguer_plate_m_per_s2(0.0, 10.0), Error);
}

// Shanghai, 31.2 deg and 10 m: 9.794167534556 m/s^2 (the closed form and the height series
// evaluated independently in Python), 0.998727 g_n, with the anomaly's default 50 mGal.
TEST(Gravity, ComputedSiteWithTheAnomalysUncertainty) {
  gravity::ComputedSpec spec;
  spec.latitude_deg = 31.2;
  spec.height_m = 10.0;
  const gravity::SiteGravity g = gravity::computed(spec);
  EXPECT_EQ(g.origin, gravity::Origin::computed);
  EXPECT_TRUE(g.per_standard_gravity());
  EXPECT_NEAR(g.value_m_per_s2, 9.794167534556, 1e-9);
  EXPECT_NEAR(g.value_g(), 0.998727142761, 1e-11);
  EXPECT_DOUBLE_EQ(g.std_uncertainty_m_per_s2, 5e-4);
  spec.terrain_density_kg_per_m3 = 2670.0;
  EXPECT_NEAR(gravity::computed(spec).value_m_per_s2, 9.794167534556 - 10 * 1.11970e-6, 1e-9);
}

TEST(Gravity, MeasuredValuesOnTheEarthOnly) {
  const gravity::SiteGravity g = gravity::measured(9.7941, 1e-7, "survey");
  EXPECT_EQ(g.origin, gravity::Origin::measured);
  EXPECT_THROW(gravity::measured(9.70, 1e-7, "survey"), Error);
  EXPECT_THROW(gravity::measured(1.0, 0.0, "in g_n by mistake"), Error);
  EXPECT_THROW(gravity::measured(9.80, -1e-7, "survey"), Error);
  EXPECT_FALSE(gravity::assumed_standard().per_standard_gravity());
  EXPECT_DOUBLE_EQ(gravity::assumed_standard().value_g(), 1.0);
}

// K1 per local g at a site of g_L is K1 g_n / g_L per g_n: Shanghai's 1 273 ppm.
TEST(Gravity, ScaleFactorPerStandardGravity) {
  EXPECT_NEAR(gravity::k1_per_standard_gravity(0.199581, 9.794167534556) / 0.199581 - 1.0,
              1.2745e-3, 1e-6);
}

// The free-air gradient of normal gravity is about -0.3086 mGal/m = -3.086e-6 s^-2 at mid
// latitudes (the value used in the "0.3086 mGal/m" free-air reduction).
TEST(Gravity, FreeAirGradient) {
  const double g0 = gravity::normal_gravity_m_per_s2(45.0, 0.0);
  const double g100 = gravity::normal_gravity_m_per_s2(45.0, 100.0);
  EXPECT_NEAR((g100 - g0) / 100.0, -3.086e-6, 0.002e-6);
  EXPECT_DOUBLE_EQ(g0, gravity::normal_gravity_on_ellipsoid_m_per_s2(45.0));
}

TEST(Gravity, InUnitsOfStandardGravity) {
  EXPECT_NEAR(gravity::normal_gravity_g(45.0, 0.0), 9.806199203 / 9.80665, 1e-9);
}

TEST(Gravity, RejectsImpossibleSites) {
  EXPECT_THROW(gravity::normal_gravity_m_per_s2(91.0, 0.0), Error);
  EXPECT_THROW(gravity::normal_gravity_m_per_s2(40.0, 1e6), Error);
  EXPECT_THROW(gravity::normal_gravity_m_per_s2(std::nan(""), 0.0), Error);
}

}  // namespace
}  // namespace accelcal
