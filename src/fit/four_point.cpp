#include "accelcal/fit/four_point.hpp"

#include <cmath>
#include <numbers>

#include "accelcal/core/check.hpp"

namespace accelcal::fit {

void FourPointOptions::validate() const {
  check::finite(level_angle_rad, "level_angle_rad");
  if (!(std::abs(level_angle_rad) < std::numbers::pi / 8)) {
    throw Error("level_angle_rad must satisfy |theta0| < pi/8 rad (22.5 deg), got " +
                format_number(level_angle_rad));
  }
  check::positive(gravity_g, "gravity_g");
  if (!(angle_tolerance_deg >= 0.0 && angle_tolerance_deg < 45.0)) {
    throw Error("angle_tolerance_deg must lie in [0, 45) deg, got " +
                format_number(angle_tolerance_deg));
  }
}

std::vector<std::string> four_point_limitations(model::Mounting mounting) {
  if (mounting == model::Mounting::output_axis_along_head) {
    return {
        "K3 folds into K1: at theta0 = 0 the reported K1 is K1 (1 + K3 g^2)",
        "Kpp folds into K0 and K2: at theta0 = 0 the reported K0 is K0 + Kpp g^2 and K2 is K2 - "
        "Kpp",
        "Kip is not observed at theta0 = 0 (sin 2 theta is zero at the four positions)",
    };
  }
  return {
      "K3 folds into K1: at theta0 = 0 the reported K1 is K1 (1 + K3 g^2)",
      "Koo folds into K0 and K2: at theta0 = 0 the reported K0 is K0 + Koo g^2 and K2 is K2 - Koo",
      "Kio is not observed at theta0 = 0 (sin 2 theta is zero at the four positions)",
  };
}

// [YuXiong2018] eqs. (3)-(6) are the model at the four positions; eq. (7) solves them for K1,
// with its denominators (a90 - a270) and (a180 - a0) read as 2g (seed digest §7.2). With
// c = cos theta0, s = sin theta0, D1 = I90 - I270, D2 = I180 - I0 the same four equations give
//   K1      = (c D1 - s D2) / (2 g)
//   delta_o = (s D1 + c D2) / (2 g K1)        (output-axis mounting; delta_p = -delta_o form)
//   K2      = (I90 + I270 - I0 - I180) / (2 g^2 K1 cos 2 theta0)
//   K0      = (I0 + I180) / (2 K1) - K2 g^2 s^2
FourPointResult fit_four_point(const FourPointOutputs& out, const FourPointOptions& options) {
  options.validate();
  check::finite(out.at_0_A, "output at 0 deg");
  check::finite(out.at_90_A, "output at 90 deg");
  check::finite(out.at_180_A, "output at 180 deg");
  check::finite(out.at_270_A, "output at 270 deg");

  FourPointResult r;
  r.mounting = options.mounting;
  r.limitations = four_point_limitations(options.mounting);

  const double g = options.gravity_g;
  const double c = std::cos(options.level_angle_rad);
  const double s = std::sin(options.level_angle_rad);
  const double d1 = out.at_90_A - out.at_270_A;
  const double d2 = out.at_180_A - out.at_0_A;

  r.k1_A_per_g = (c * d1 - s * d2) / (2.0 * g);
  if (!(std::abs(r.k1_A_per_g) > 0.0)) {
    r.reason =
        "the outputs at 90 and 270 deg do not differ: K1 is zero and K0, K2 and the "
        "misalignment are undefined";
    return r;
  }
  const double misalignment_o = (s * d1 + c * d2) / (2.0 * g * r.k1_A_per_g);
  r.misalignment_rad = options.mounting == model::Mounting::output_axis_along_head
                           ? misalignment_o
                           : -misalignment_o;
  const double cos_2t0 = std::cos(2.0 * options.level_angle_rad);
  r.k2_g_per_g2 = (out.at_90_A + out.at_270_A - out.at_0_A - out.at_180_A) /
                  (2.0 * g * g * r.k1_A_per_g * cos_2t0);
  r.k0_g = (out.at_0_A + out.at_180_A) / (2.0 * r.k1_A_per_g) - r.k2_g_per_g2 * g * g * s * s;
  r.usable = true;
  return r;
}

int four_point_position(double angle_deg, double tolerance_deg) {
  if (!std::isfinite(angle_deg)) return -1;
  double reduced = std::fmod(angle_deg, 360.0);
  if (reduced < 0.0) reduced += 360.0;
  for (int k = 0; k <= 4; ++k) {
    if (std::abs(reduced - 90.0 * k) <= tolerance_deg) return k % 4;
  }
  return -1;
}

}  // namespace accelcal::fit
