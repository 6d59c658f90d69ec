// Monte Carlo kernels: uniform generation, the vector sine, batch evaluation of the seed's K1
// model, and the coverage-interval search. Whole-process figures: bench/mc_side_by_side.sh.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "accelcal/uncertainty/monte_carlo.hpp"
#include "accelcal/uncertainty/random.hpp"
#include "uncertainty/batch_eval.hpp"
#include "uncertainty/batch_math.hpp"

namespace {

using namespace accelcal::uncertainty;

void BM_UniformX8(benchmark::State& state) {
  Xoshiro256ppX8 g(1);
  std::vector<double> u(1024);
  for (auto _ : state) {
    g.fill_uniform(u.data(), u.size());
    benchmark::DoNotOptimize(u.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(u.size()));
}
BENCHMARK(BM_UniformX8);

void BM_BatchSin(benchmark::State& state) {
  std::vector<double> x(1024), y(1024);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 1e-3 * static_cast<double>(i) - 0.5;
  for (auto _ : state) {
    batch::sin(x.data(), y.data(), x.size());
    benchmark::DoNotOptimize(y.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(x.size()));
}
BENCHMARK(BM_BatchSin);

// The K1 model of examples/yu-xiong-2018/k1-proper.toml over one chunk of trials.
void BM_EvaluateK1Model(benchmark::State& state) {
  const auto e = Expression::parse(
      "(cos(t0) * (E90 - E270) - sin(t0) * (E180 - E0)) / (g * R * (cos(t0) * (cos(t0 + d90) + "
      "cos(t0 + d270)) + sin(t0) * (sin(t0 + d180) + sin(t0 + d0))))");
  const std::size_t n = BatchEvaluator::kChunk;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> d(-1e-5, 1e-5);
  std::vector<std::vector<double>> x(e.names().size(), std::vector<double>(n));
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (auto& v : x[i])
      v = d(rng) + (e.names()[i] == "R" ? 500.0 : e.names()[i] == "g" ? 1.0 : 0.1);
  }
  std::vector<const double*> ptr;
  for (auto& v : x) ptr.push_back(v.data());
  std::vector<double> out(n);
  BatchEvaluator be(e);
  for (auto _ : state) {
    be.evaluate(ptr, out.data(), n);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n));
}
BENCHMARK(BM_EvaluateK1Model);

void BM_CoverageIntervals(benchmark::State& state) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> nd;
  std::vector<double> y(static_cast<std::size_t>(state.range(0)));
  for (auto& v : y) v = nd(rng);
  const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
  for (auto _ : state) {
    auto iv = coverage_intervals(y, 0.95, *lo, *hi);
    benchmark::DoNotOptimize(iv);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CoverageIntervals)->Arg(1'000'000)->Arg(10'000'000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
