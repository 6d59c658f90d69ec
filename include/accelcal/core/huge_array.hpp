// An uninitialised array of n trivially copyable T, backed by transparent huge pages where the
// system offers them: on the machines accelcal runs on, first touch of small pages costs more
// than computing the values that fill them (Monte Carlo values, Allan phase data).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <string>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "accelcal/core/error.hpp"

namespace accelcal {

template <class T>
class HugeArray {
 public:
  explicit HugeArray(std::size_t n) : n_(n) {
    constexpr std::size_t kHuge = std::size_t{2} << 20;
    const std::size_t bytes = std::max(kHuge, (n * sizeof(T) + kHuge - 1) / kHuge * kHuge);
    void* p = std::aligned_alloc(kHuge, bytes);
    if (p == nullptr) throw Error("cannot allocate " + std::to_string(bytes >> 20) + " MiB");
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
  T operator[](std::size_t i) const {
    return data_.get()[i];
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

}  // namespace accelcal
