// The four-point closed form and the tumble CSV reader.
#include <benchmark/benchmark.h>

#include <numbers>
#include <sstream>
#include <string>

#include "accelcal/fit/four_point.hpp"
#include "accelcal/io/tumble_data.hpp"

namespace {

using accelcal::fit::FourPointOptions;
using accelcal::fit::FourPointOutputs;

void BM_FourPointFit(benchmark::State& state) {
  FourPointOptions options;
  options.level_angle_rad = 1e-4;
  FourPointOutputs out{0.0601e-3 / 500, 99.9047e-3 / 500, -0.1018e-3 / 500, -99.9304e-3 / 500};
  for (auto _ : state) {
    benchmark::DoNotOptimize(out);
    auto r = accelcal::fit::fit_four_point(out, options);
    benchmark::DoNotOptimize(r.k1_A_per_g);
  }
}
BENCHMARK(BM_FourPointFit);

// A wide-form file of N runs, parsed from memory (no disk in the measurement).
std::string wide_file(int runs) {
  std::string s = "unit,run,E0_mV,E90_mV,E180_mV,E270_mV\n";
  for (int i = 0; i < runs; ++i) {
    s += "U" + std::to_string(i / 8) + "," + std::to_string(i % 8 + 1) +
         ",0.0601,99.9047,-0.1018,-99.9304\n";
  }
  return s;
}

void BM_ReadWideCsv(benchmark::State& state) {
  const std::string text = wide_file(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    std::istringstream in(text);
    auto d = accelcal::io::read_tumble_csv(in, "bench.csv");
    benchmark::DoNotOptimize(d.runs.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_ReadWideCsv)->Arg(16)->Arg(10000);

}  // namespace

BENCHMARK_MAIN();
