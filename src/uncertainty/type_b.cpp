#include "accelcal/uncertainty/type_b.hpp"

#include <cmath>

#include "accelcal/core/check.hpp"

namespace accelcal::uncertainty {

// [JCGM100] 4.3.7, eq. (7): a rectangular distribution of half-width a has variance a^2 / 3.
double rectangular_std_uncertainty(double half_width) {
  check::non_negative(half_width, "half_width");
  return half_width / std::sqrt(3.0);
}

double root_sum_of_squares(double a, double b) {
  return std::hypot(a, b);
}

}  // namespace accelcal::uncertainty
