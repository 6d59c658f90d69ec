// The overlapping ADEV's and total deviation's sums of squared second differences, every tau
// in one sweep of the phase, and the phase values the noise identification reads, gathered in
// the same sweep. Internal to stats (src/stats/allan.cpp).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace accelcal::stats::detail {

// Sums of squared second differences (p_t[i + 2m_t] - 2 p_t[i + m_t] + p_t[i])^2 over
// i < n_t for every tau t in one sweep: the phase is taken a block of 65536 terms at a time and
// every tau's terms of that block are summed before the next, so that the short-tau terms come
// from cache and, for octave tau, the long-tau streams (offsets m and 2m) are shared between
// neighbouring tau (measured: 64 Ki terms beat 4 Ki and 16 Ki on this project's machines, see
// docs/performance.md). Per (block, tau) 8 lanes of double, the block sums added in long double
// in a fixed order, whichever thread made them, so the result does not depend on the machine.
struct SecondDifferenceSeries {
  const double* base;  ///< p_t
  std::size_t m;
  std::size_t terms;  ///< n_t
};

// Phase values at multiples of m, gathered while the sums' sweep has them in cache: at[j] =
// x[j m] for j < at.size() (the noise identification's, identify_noise_alpha_at). At factors
// of 8 and more each is a cache line of its own, and read by itself after the sweep they were
// most of the identification's time.
struct PhaseSamples {
  std::size_t m = 1;
  std::span<double> at;
};

// The sums of every series, and `gathers` from the phase x of nx values (block b's share of
// them, x[b B, (b + 1) B) and the rest of x for the last block, as block b is summed).
std::vector<long double> fused_second_difference_sums(std::span<const SecondDifferenceSeries> ts,
                                                      std::span<PhaseSamples> gathers = {},
                                                      const double* x = nullptr,
                                                      std::size_t nx = 0);

}  // namespace accelcal::stats::detail
