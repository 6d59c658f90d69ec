// Elementwise math over arrays for Monte Carlo, written so the compiler vectorises the loops.
#pragma once

#include <cstddef>

namespace accelcal::uncertainty::batch {

/// y[i] = sin(x[i]) and y[i] = cos(x[i]): Cody-Waite reduction by pi/2 in three parts and the
/// minimax polynomials of Cephes sin.c [Moshier1989] on [-pi/4, pi/4]. Within 2 ulp of the
/// correctly rounded result for |x| <= 1e6 (tested); larger |x| falls back to std::sin/cos.
/// x and y must not overlap.
void sin(const double* x, double* y, std::size_t n);
void cos(const double* x, double* y, std::size_t n);

}  // namespace accelcal::uncertainty::batch
