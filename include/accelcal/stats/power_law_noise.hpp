// Simulated power-law noise for testing the Allan family and for the station simulator: white
// noise filtered by the fractional difference (1 - z^-1)^(-beta/2) ([KasdinWalter1992]), whose
// one-sided PSD is 2 sigma_w^2 tau0 / (2 sin(pi f tau0))^beta, i.e. sigma_w^2 / (pi f) at low
// frequency for beta = 1 (flicker) and sigma_w^2 / (2 pi^2 f^2 tau0) for beta = 2 (random walk).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace accelcal::stats {

/// n samples of noise with PSD ~ 1/f^beta (beta in [0, 2]; 0 white, 1 flicker, 2 random walk),
/// from white noise of standard deviation sigma_w, reproducible from seed. The filter is applied
/// by FFT convolution over the whole record (Eigen's FFT).
std::vector<double> power_law_noise(std::size_t n, double beta, double sigma_w, std::uint64_t seed);

}  // namespace accelcal::stats
