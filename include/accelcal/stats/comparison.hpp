// Two results of one quantity compared with their expanded uncertainties.
#pragma once

namespace accelcal::stats {

/// [ISO13528] §9.7: E_n = (x − X) / sqrt(U_x² + U_X²), both U at about 95 %; |E_n| <= 1 says
/// the two agree. Infinite (signed) when both U are 0 and the values differ, 0 when they do not.
double normalised_error(double x, double U_x, double x_ref, double U_ref);

}  // namespace accelcal::stats
