// Coefficients against temperature: a polynomial of chosen degree through (T, value) pairs of
// runs at several chamber temperatures, its value and slope at a reference temperature with their
// uncertainties, and the thermal hysteresis between rising and falling temperature sequences.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "accelcal/fit/polynomial.hpp"

namespace accelcal::fit {

struct TemperatureCurve {
  bool usable = false;
  std::string reason;
  PolynomialFit fit;  ///< value = B0 + B1 T + ... (T in degC)
  double reference_C = 0.0;
  double value = 0.0;        ///< at the reference temperature
  double u_value = 0.0;      ///< from the fit's covariance
  double slope_per_C = 0.0;  ///< d value / dT at the reference temperature
  double u_slope_per_C = 0.0;
};

/// Fits value(T). Needs more distinct temperatures than the degree; throws accelcal::Error for
/// non-finite input or mismatched lengths.
TemperatureCurve temperature_curve(std::span<const double> temperature_C,
                                   std::span<const double> value, int degree, double reference_C);

/// Thermal hysteresis from runs in the order they were made: runs taken while the temperature
/// rose are paired with runs taken while it fell at the same temperature (within match_C); the
/// result is the largest |rising - falling| and where it was. Empty if no pair exists.
struct Hysteresis {
  double temperature_C = 0.0;
  double rising = 0.0;
  double falling = 0.0;
  double difference = 0.0;  ///< rising - falling, the largest in magnitude
};
std::optional<Hysteresis> thermal_hysteresis(std::span<const double> temperature_C,
                                             std::span<const double> value, double match_C = 0.5);

}  // namespace accelcal::fit
