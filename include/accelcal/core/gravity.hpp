// Local gravity for a test site: normal gravity from latitude and height, or a measured value.
//
// A tumble test measures the scale factor against the local gravity vector, so K1 in A/g is
// "per local g" unless the local magnitude is entered. accelcal carries local gravity in units
// of standard gravity g_n (docs/conventions.md); 1.0 means "local g taken as g_n".
#pragma once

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

}  // namespace accelcal::gravity
