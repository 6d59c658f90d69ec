// Figures published in [YuXiong2018], kept to be shown beside what accelcal computes. They are
// the paper's stated values, never inputs to a fit.
#pragma once

namespace accelcal::seed::paper {

// §3: bounds of the four sources (each taken as rectangular by the paper).
inline constexpr double level_bound_rad = 5e-6;              // §3.1, NT-11, (1 + 200 * 2 %) * 0.2"
inline constexpr double dmm_bound_V = 1.1e-5;                // §3.2, 34401A 1 V range at 0.1 V
inline constexpr double encoder_ruling_arcsec = 10.0;        // §3.3
inline constexpr double encoder_count_arcsec = 0.36;         // §3.3, +-1 pulse of 5000 lines x 720
inline constexpr double resistor_dmm_bound_ohm = 0.06;       // §3.4, 34401A 1 kOhm range
inline constexpr double resistor_tempco_bound_ohm = 0.0375;  // §3.4, 15 ppm/degC x 5 degC

// §3: the standard uncertainties as printed (rounded).
inline constexpr double u_level_rad = 2.9e-6;     // eq. (8)
inline constexpr double u_output_V = 6.4e-6;      // eq. (10)
inline constexpr double u_angle_rad = 2.8e-5;     // eq. (12), 5.8"
inline constexpr double u_resistance_ohm = 0.04;  // eq. (16)
inline constexpr double resistance_ohm = 500.0;   // §3.4, RX70 nominal

// The paper's institute, Beijing 100095 (Haidian): a site near it for the demo's per-g_n figures
// (the paper does not state its site's gravity; these are illustrative, not the paper's).
inline constexpr double site_latitude_deg = 40.05;
inline constexpr double site_height_m = 60.0;

// §3.5: the result.
inline constexpr double u_c_A_per_g = 2.6e-8;
inline constexpr double expanded_mA_per_g = 5.2e-5;  // k = 2

// §4: repeatability of K1 over 8 runs, mA/g.
struct UnitRepeatability {
  const char* unit;
  double range_mA_per_g;
  double std_deviation_mA_per_g;
};
inline constexpr UnitRepeatability repeatability[] = {
    {"001", 1.0e-5, 3.0e-6},
    {"002", 1.2e-5, 4.3e-6},
};

}  // namespace accelcal::seed::paper
