#include "accelcal/stats/comparison.hpp"

#include <cmath>

namespace accelcal::stats {

// [ISO13528] §9.7.
double normalised_error(double x, double U_x, double x_ref, double U_ref) {
  const double d = x - x_ref;
  const double U = std::hypot(U_x, U_ref);
  if (U > 0.0) return d / U;
  return d == 0.0 ? 0.0 : std::copysign(INFINITY, d);
}

}  // namespace accelcal::stats
