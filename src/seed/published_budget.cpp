#include "accelcal/seed/published_budget.hpp"

#include <cmath>

#include "accelcal/core/check.hpp"

namespace accelcal::seed {

PublishedK1Budget published_k1_budget(const PublishedK1Inputs& in) {
  check::finite(in.e0_V, "e0_V");
  check::finite(in.e90_V, "e90_V");
  check::finite(in.e180_V, "e180_V");
  check::finite(in.e270_V, "e270_V");
  check::positive(in.resistance_ohm, "resistance_ohm");
  check::finite(in.level_angle_rad, "level_angle_rad");
  check::positive(in.gravity_g, "gravity_g");
  check::non_negative(in.u_level_angle_rad, "u_level_angle_rad");
  check::non_negative(in.u_output_V, "u_output_V");
  check::non_negative(in.u_indexing_angle_rad, "u_indexing_angle_rad");
  check::non_negative(in.u_resistance_ohm, "u_resistance_ohm");
  check::positive(in.coverage_factor, "coverage_factor");

  const double c0 = std::cos(in.level_angle_rad);
  const double s0 = std::sin(in.level_angle_rad);
  const double g = in.gravity_g;
  const double r = in.resistance_ohm;
  const double d90 = in.e90_V - in.e270_V;  // E90 - E270
  const double d180 = in.e180_V - in.e0_V;  // E180 - E0
  const double two_g = 2.0 * g;             // a90 - a270 and a180 - a0, read as 2g

  // eq. (9): dK1/dtheta0.
  const double c_theta0 = -s0 * d90 / (two_g * r) - c0 * d180 / (two_g * r);
  // eq. (11): dK1/dE for one reading.
  const double c_e = c0 / (two_g * r) - s0 / (two_g * r);
  // eq. (15): dK1/da times g (a = g sin theta, at the positions where cos theta = 1).
  const double c_theta = -c0 * d90 / (two_g * two_g * r) * g + s0 * d180 / (two_g * two_g * r) * g;
  // eq. (17): dK1/dR.
  const double c_r = -(c0 * d90 / (two_g * r * r) - s0 * d180 / (two_g * r * r));

  PublishedK1Budget b;
  b.coverage_factor = in.coverage_factor;
  auto add = [&b](std::string source, std::string eq, double u, std::string unit, double c,
                  int mult) {
    b.terms.push_back(
        {std::move(source), std::move(eq), u, std::move(unit), c, mult, std::abs(c) * u});
  };
  add("theta0, base level angle", "eqs. (8), (9)", in.u_level_angle_rad, "rad", c_theta0, 2);
  add("E, output voltage (DMM)", "eqs. (10), (11)", in.u_output_V, "V", c_e, 4);
  add("a, input acceleration (indexing angle)", "eqs. (12), (15)", in.u_indexing_angle_rad, "rad",
      c_theta, 4);
  add("R, sampling resistor", "eqs. (16), (17)", in.u_resistance_ohm, "ohm", c_r, 2);

  // eq. (18): u_c = sqrt(2 u^2(theta0) + 4 u^2(E) + 4 u^2(a) + 2 u^2(R)), each u the term's
  // sensitivity-weighted contribution.
  double sum = 0.0;
  for (const auto& t : b.terms)
    sum += t.multiplicity * t.contribution_A_per_g * t.contribution_A_per_g;
  b.u_c_A_per_g = std::sqrt(sum);
  b.expanded_A_per_g = b.coverage_factor * b.u_c_A_per_g;
  return b;
}

}  // namespace accelcal::seed
