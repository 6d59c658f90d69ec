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

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "accelcal/core/error.hpp"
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

/// An uninitialised array of n trivially copyable T, backed by transparent huge pages where the
/// system offers them: on the machines accelcal runs on, first touch of small pages costs more
/// than computing the values that fill them.
template <class T>
class HugeArray {
 public:
  explicit HugeArray(std::size_t n) : n_(n) {
    constexpr std::size_t kHuge = std::size_t{2} << 20;
    const std::size_t bytes =
        std::max<std::size_t>(kHuge, (n * sizeof(T) + kHuge - 1) / kHuge * kHuge);
    void* p = std::aligned_alloc(kHuge, bytes);
    if (p == nullptr) {
      throw Error("cannot allocate " + std::to_string(bytes >> 20) + " MiB for Monte Carlo values");
    }
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, bytes, MADV_HUGEPAGE);
#endif
    data_.reset(static_cast<T*>(p));
  }
  T* data() {
    return data_.get();
  }
  const T* data() const {
    return data_.get();
  }
  std::size_t size() const {
    return n_;
  }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T, Free> data_;
  std::size_t n_;
};

/// [JCGM101] 7.7 intervals of y (all finite, between lo and hi) on `threads` threads.
CoverageIntervals intervals_of(std::span<const double> y, double p, double lo, double hi,
                               unsigned threads);

}  // namespace accelcal::uncertainty::detail
