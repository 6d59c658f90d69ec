// Two results of one quantity compared with their expanded uncertainties.
#pragma once

namespace accelcal::stats {

/// The expanded uncertainty of x − X: sqrt(U_x² + U_X² − 2 shared), `shared` being
/// k_x k_X cov(x, X), what the two results have in common ([JCGM100] eq. (13) for a difference);
/// 0 where rounding would make it negative.
double difference_uncertainty(double U_x, double U_ref, double shared = 0.0);

/// [ISO13528] §9.7: E_n = (x − X) / U(x − X), U by difference_uncertainty (sqrt(U_x² + U_X²)
/// for independent results), both U at about 95 %; |E_n| <= 1 says the two agree. Infinite
/// (signed) when that U is 0 and the values differ, 0 when they do not.
double normalised_error(double x, double U_x, double x_ref, double U_ref, double shared = 0.0);

}  // namespace accelcal::stats
