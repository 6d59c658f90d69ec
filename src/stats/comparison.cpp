#include "accelcal/stats/comparison.hpp"

#include <algorithm>
#include <cmath>

namespace accelcal::stats {

// [JCGM100] eq. (13) for y = x − X.
double difference_uncertainty(double U_x, double U_ref, double shared) {
  return std::sqrt(std::max(0.0, U_x * U_x + U_ref * U_ref - 2.0 * shared));
}

// [ISO13528] §9.7.
double normalised_error(double x, double U_x, double x_ref, double U_ref, double shared) {
  const double d = x - x_ref;
  const double U = difference_uncertainty(U_x, U_ref, shared);
  if (U > 0.0) return d / U;
  return d == 0.0 ? 0.0 : std::copysign(INFINITY, d);
}

}  // namespace accelcal::stats
