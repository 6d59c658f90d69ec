// Temperature coefficients of a unit from runs at several temperatures: K1 and K0 against the
// runs' mean temperature as polynomials in (T - T_ref), with thermal hysteresis, as
// `accelcal tempco` shows them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/analysis/tumble_fit.hpp"
#include "accelcal/fit/temperature.hpp"
#include "accelcal/io/tumble_data.hpp"

namespace accelcal::analysis {

struct TempcoOptions {
  int degree = 1;  ///< of the polynomial in (T - reference_C)
  double reference_C = 25.0;
};

struct UnitCurves {
  std::string unit;
  std::vector<double> temperature_C, k1_mA_per_g, k0_ug;  ///< per usable run
  fit::TemperatureCurve k1, k0;
  std::optional<fit::Hysteresis> k1_hysteresis, k0_hysteresis;
};

/// A curve's slope relative to its value at the reference, per degC, and the slope's standard
/// uncertainty relative to the same value (the value's own uncertainty is left out: it is far
/// smaller): of K1's curve, the scale-factor temperature coefficient. Empty for a curve that is
/// not usable.
struct RelativeSlope {
  double per_C = 0.0;
  double u_per_C = 0.0;
};
std::optional<RelativeSlope> relative_slope(const fit::TemperatureCurve& curve);

/// K1's thermal hysteresis relative to K1 at the reference; empty without a hysteresis or a
/// usable K1 curve.
std::optional<double> k1_relative_hysteresis(const UnitCurves& unit);

/// The curves of every unit of `data`, fitted (`fits`, fit_tumble_data of `data`). Throws
/// accelcal::Error naming the run for a run without temperatures.
std::vector<UnitCurves> temperature_curves(const io::TumbleData& data, const FitResult& fits,
                                           const TempcoOptions& options);

}  // namespace accelcal::analysis
