// Test helpers: outputs from the forward model, and the synthetic case of docs/reference-values.md
// §2.
#pragma once

#include <numbers>

#include "accelcal/model/static_model.hpp"

namespace accelcal::testing {

/// Output current (A) at indexing angle deg (degrees).
inline double current_at(const model::Coefficients& c, model::Mounting m, double deg,
                         double theta0_rad, double g) {
  return model::output_current_A(
      c, model::gravity_components(m, deg * std::numbers::pi / 180.0, theta0_rad, g));
}

/// docs/reference-values.md §2: K1 = 1.2 mA/g, K0 = 50 ug, K2 = 10 ug/g^2, K3 = 2 ug/g^3,
/// Kip = 20 ug/g^2, Kpp = 0, delta_o = 100 urad.
inline model::Coefficients standards_notes_case() {
  model::Coefficients c;
  c.k1_A_per_g = 1.2e-3;
  c.k0_g = 50e-6;
  c.k2_g_per_g2 = 10e-6;
  c.k3_g_per_g3 = 2e-6;
  c.kip_g_per_g2 = 20e-6;
  c.delta_o_rad = 100e-6;
  return c;
}

}  // namespace accelcal::testing
