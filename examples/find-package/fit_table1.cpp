// Fits the seed paper's Table 1 under its plan with the installed accelcal library and prints,
// per unit, the mean K1 of its runs with the mean's expanded uncertainty: the numbers
// `accelcal fit TABLE --plan PLAN` shows, from a program of its own.
//
//   fit_table1 TABLE.csv PLAN.toml CATALOGUE_DIR
#include <cstdio>
#include <exception>

#include "accelcal/analysis/calibration.hpp"
#include "accelcal/io/tumble_data.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: fit_table1 TABLE.csv PLAN.toml CATALOGUE_DIR\n");
    return 2;
  }
  try {
    const accelcal::calibration::Catalogue catalogue(argv[3]);
    const auto plan = accelcal::calibration::read_plan(argv[2], catalogue);
    const auto data = accelcal::io::read_tumble_csv_file(argv[1]);
    const auto result = accelcal::analysis::analyse(data, &plan, {});
    for (const auto& s : result.fit.summaries) {
      if (s.coefficient != accelcal::model::Coefficient::k1 || !s.mean) continue;
      std::printf("unit %s: K1 = %.7f mA/g over %zu runs, U = %.2g mA/g (k = %.2f)\n",
                  s.unit.c_str(), s.summary.mean, s.summary.n, s.mean->expanded_uncertainty,
                  s.mean->coverage_factor);
    }
    return result.usable() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fit_table1: %s\n", e.what());
    return 2;
  }
}
