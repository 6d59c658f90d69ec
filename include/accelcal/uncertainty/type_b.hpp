// Type B standard uncertainties from bounds ([JCGM100] 4.3).
#pragma once

namespace accelcal::uncertainty {

/// Rectangular distribution of half-width a: u = a / sqrt(3) ([JCGM100] 4.3.7, eq. (7)).
/// Throws accelcal::Error if a is negative or not finite.
double rectangular_std_uncertainty(double half_width);

/// Root sum of squares of independent standard uncertainties ([JCGM100] eq. (10) with unit
/// sensitivities).
double root_sum_of_squares(double a, double b);

}  // namespace accelcal::uncertainty
