// libFuzzer target: the Allan family on a record of arbitrary float64 samples (as the binary
// reader maps them), every kind at octave tau.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/stats/allan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<double> y(size / 8);
  if (!y.empty()) std::memcpy(y.data(), data, y.size() * 8);
  namespace st = accelcal::stats;
  for (auto kind : {st::AllanKind::oadev, st::AllanKind::mdev, st::AllanKind::totdev}) {
    try {
      const auto m = st::allan_factors("octave", y.size(), kind);
      const auto points = st::allan_deviation(y, 10.0, kind, m);
      (void)st::noise_terms(points);
    } catch (const accelcal::Error&) {
    }
  }
  return 0;
}
