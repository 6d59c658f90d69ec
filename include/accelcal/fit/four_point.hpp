// The four-point tumble test: K1, K0, K2 and one misalignment from outputs at 0, 90, 180 and
// 270 degrees, in closed form, at any base level angle theta0.
//
// Sign conventions and the model are those of accelcal/model/static_model.hpp.
#pragma once

#include <string>
#include <vector>

#include "accelcal/model/static_model.hpp"

namespace accelcal::fit {

/// Output currents at the four nominal indexing angles, in A. A voltage E across a sampling
/// resistor R enters as E / R.
struct FourPointOutputs {
  double at_0_A = 0.0;
  double at_90_A = 0.0;
  double at_180_A = 0.0;
  double at_270_A = 0.0;
};

struct FourPointOptions {
  /// Base level angle theta0 (rad). Must satisfy |theta0| < pi/8: beyond that the readings
  /// would not belong to the positions they are labelled with. Default 0.
  double level_angle_rad = 0.0;
  /// Local gravity magnitude in units of g_n. Default 1 (K1 per local g).
  double gravity_g = 1.0;
  model::Mounting mounting = model::Mounting::output_axis_along_head;
  /// How far (deg) a recorded angle may be from 0/90/180/270 and still count as that position.
  /// The closed form uses the nominal angle; an angle error e (rad) biases the misalignment by
  /// about e and K1 by about e^2/2. Default 0.001 deg (3.6 arcsec).
  double angle_tolerance_deg = 1e-3;

  /// Throws accelcal::Error naming the field when an option is out of its domain.
  void validate() const;
};

struct FourPointResult {
  bool usable = false;
  std::string reason;  ///< why not usable; empty when usable
  model::Mounting mounting = model::Mounting::output_axis_along_head;
  double k1_A_per_g = 0.0;
  double k0_g = 0.0;
  double k2_g_per_g2 = 0.0;
  /// delta_o for the output-axis mounting, delta_p for the pendulous-axis mounting (rad).
  double misalignment_rad = 0.0;
  /// What four points fold together or cannot see, for the mounting used.
  std::vector<std::string> limitations;
};

/// Closed-form solution of the four model equations at 0/90/180/270 deg
/// ([YuXiong2018] eqs. (3)-(7); K0, K2 and the misalignment derived from the same equations,
/// see docs/conventions.md). Throws accelcal::Error on non-finite outputs or invalid options.
FourPointResult fit_four_point(const FourPointOutputs& outputs, const FourPointOptions& options);

/// Index 0..3 of the nominal position (0, 90, 180, 270 deg) that angle_deg lies within
/// tolerance_deg of, after reduction modulo 360 deg; -1 if none.
int four_point_position(double angle_deg, double tolerance_deg);

/// The limitations of a four-point tumble in a mounting (also put into every result).
std::vector<std::string> four_point_limitations(model::Mounting mounting);

}  // namespace accelcal::fit
