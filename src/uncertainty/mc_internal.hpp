// Pieces the Monte Carlo sources share: a thread pool loop, large buffers, the interval search.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/core/huge_array.hpp"
#include "accelcal/uncertainty/monte_carlo.hpp"

namespace accelcal::uncertainty::detail {

inline constexpr std::uint64_t kBlock = 65536;  // trials per random stream and per segment

/// Runs task(i, thread_id) for i in [0, n) on `threads` threads; each index once, in any order.
template <class Task>
void parallel_for(std::uint64_t n, unsigned threads, Task&& task) {
  std::atomic<std::uint64_t> next{0};
  auto worker = [&](unsigned id) {
    for (std::uint64_t i = next++; i < n; i = next++) task(i, id);
  };
  std::vector<std::thread> pool;
  const auto used =
      static_cast<unsigned>(std::max<std::uint64_t>(1, std::min<std::uint64_t>(threads, n)));
  for (unsigned t = 1; t < used; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& th : pool) th.join();
}

using accelcal::HugeArray;

/// The fine histogram that finds the coverage intervals' tails: kFineBins equal bins from the
/// smallest value lo to the largest, scale = kFineBins / (hi - lo). Made only for M of at least
/// kMinFineValues (fewer values are sorted whole).
inline constexpr std::size_t kFineBins = 65536;
inline constexpr std::size_t kMinFineValues = 4 * kFineBins;
inline std::size_t fine_bin(double v, double lo, double scale) {
  const double b = (v - lo) * scale;  // >= 0: v >= lo
  return b >= static_cast<double>(kFineBins - 1)
             ? kFineBins - 1
             : static_cast<std::size_t>(static_cast<std::int64_t>(b));
}

/// [JCGM101] 7.7 intervals of y (all finite, between lo and hi) on `threads` threads. `fine`,
/// when not empty, is y's fine histogram already counted, released once read (kFineBins counts; at
/// most 2^32 - 1 values, as Monte Carlo's 2e9 trials are).
CoverageIntervals intervals_of(std::span<const double> y, double p, double lo, double hi,
                               unsigned threads, std::vector<std::uint32_t> fine = {});

}  // namespace accelcal::uncertainty::detail
