// The K1 uncertainty budget of [YuXiong2018] §3, reproduced as published.
//
// This is the paper's arithmetic, kept to show it side by side with a proper evaluation: fixed
// multiplicities (2, 4, 4, 2) in eq. (18) whatever the sensitivities, sensitivities at nominal
// outputs, the resistor counted twice, no correlation. See docs/yu-xiong-2018.md for where it is
// loose.
#pragma once

#include <string>
#include <vector>

namespace accelcal::seed {

struct PublishedK1Inputs {
  // Nominal values the paper substitutes (§3.5).
  double e0_V = 0.0;
  double e90_V = 0.1;
  double e180_V = 0.0;
  double e270_V = -0.1;
  double resistance_ohm = 500.0;
  double level_angle_rad = 0.0;
  double gravity_g = 1.0;
  // Standard uncertainties of the four sources (eqs. (8), (10), (12), (16)).
  double u_level_angle_rad = 0.0;
  double u_output_V = 0.0;
  double u_indexing_angle_rad = 0.0;
  double u_resistance_ohm = 0.0;
  double coverage_factor = 2.0;
};

struct PublishedK1Term {
  std::string source;                 ///< e.g. "theta0, base level"
  std::string equation;               ///< the paper's equation for the term, e.g. "eq. (9)"
  double u_input = 0.0;               ///< standard uncertainty of the source, in its own unit
  std::string input_unit;             ///< rad, V, ohm
  double sensitivity = 0.0;           ///< dK1/dx as the paper writes it, (A/g) per input unit
  int multiplicity = 0;               ///< the factor eq. (18) puts on the term's square
  double contribution_A_per_g = 0.0;  ///< |sensitivity| * u_input
};

struct PublishedK1Budget {
  std::vector<PublishedK1Term> terms;
  double u_c_A_per_g = 0.0;
  double coverage_factor = 2.0;
  double expanded_A_per_g = 0.0;
};

/// [YuXiong2018] eqs. (9), (11), (15), (17) and (18). The denominators (a90 - a270) and
/// (a180 - a0) of the paper are read as 2g (seed digest §7.2): with a0 = a180 = 0 as printed the
/// theta0 term would be 0/0. Throws accelcal::Error on non-finite inputs or R <= 0.
PublishedK1Budget published_k1_budget(const PublishedK1Inputs& in);

}  // namespace accelcal::seed
