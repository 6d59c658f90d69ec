// Allan deviation and the N-position fit. Whole-process figures: docs/performance.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "accelcal/fit/n_position.hpp"
#include "accelcal/stats/allan.hpp"

namespace {

using namespace accelcal;

std::vector<double> white(std::size_t n) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> d;
  std::vector<double> y(n);
  for (auto& v : y) v = d(rng);
  return y;
}

void BM_Allan(benchmark::State& state, stats::AllanKind kind) {
  const auto y = white(static_cast<std::size_t>(state.range(0)));
  const auto m = stats::allan_factors("octave", y.size(), kind);
  for (auto _ : state) {
    auto a = stats::allan_deviation(y, 100.0, kind, m);
    benchmark::DoNotOptimize(a.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK_CAPTURE(BM_Allan, oadev, stats::AllanKind::oadev)
    ->Arg(1 << 20)
    ->Arg(1 << 24)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Allan, mdev, stats::AllanKind::mdev)
    ->Arg(1 << 20)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Allan, totdev, stats::AllanKind::totdev)
    ->Arg(1 << 20)
    ->Unit(benchmark::kMillisecond);

// One unit's 24-position tumble, the batch case.
void BM_NPositionFit24(benchmark::State& state) {
  std::vector<double> angles, current;
  for (int k = 0; k < 24; ++k) {
    const double th = 15.0 * k * std::numbers::pi / 180.0;
    angles.push_back(15.0 * k);
    current.push_back(1.2e-3 * (50e-6 + std::sin(th) - 100e-6 * std::cos(th)));
  }
  for (auto _ : state) {
    auto r = fit::fit_n_position(angles, current, {});
    benchmark::DoNotOptimize(r.terms.data());
  }
}
BENCHMARK(BM_NPositionFit24);

}  // namespace

BENCHMARK_MAIN();
