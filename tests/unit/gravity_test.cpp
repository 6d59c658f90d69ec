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
  EXPECT_NEAR(gravity::normal_gravity_on_ellipsoid_m_per_s2(45.0), 9.806199203, 2e-9);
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
