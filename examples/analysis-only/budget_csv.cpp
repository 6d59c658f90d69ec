// Fits a CSV of four-point tumbles under a plan and prints the station's budget of K1 at the
// unit's own mean readings: U(K1), where it was evaluated, and the inputs that contribute most.
// It links accelcal::analysis alone (and what that needs), so a program that only analyses
// files carries no database, station or certificate code.
//
//   budget_csv DATA.csv PLAN.toml CATALOGUE_DIR
#include <algorithm>
#include <cstdio>
#include <exception>
#include <vector>

#include "accelcal/analysis/calibration.hpp"
#include "accelcal/io/tumble_data.hpp"

namespace {

// The budget's component rows of one output, largest contribution first.
std::vector<accelcal::uncertainty::BudgetRow> largest_components(
    const accelcal::uncertainty::OutputResult& out, std::size_t n) {
  using Row = accelcal::uncertainty::BudgetRow;
  std::vector<Row> rows;
  for (const Row& r : out.budget) {
    if (r.kind == Row::Kind::component) rows.push_back(r);
  }
  std::sort(rows.begin(), rows.end(),
            [](const Row& a, const Row& b) { return a.percent > b.percent; });
  if (rows.size() > n) rows.resize(n);
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: budget_csv DATA.csv PLAN.toml CATALOGUE_DIR\n");
    return 2;
  }
  try {
    const accelcal::calibration::Catalogue catalogue(argv[3]);
    const auto plan = accelcal::calibration::read_plan(argv[2], catalogue);
    const auto data = accelcal::io::read_tumble_csv_file(argv[1]);
    const auto budget = accelcal::analysis::station_budget(data, plan, {});
    const auto& k1 = budget.nominal.outputs.at(0);  // the station model's first output is K1
    std::printf("K1 = %.7f %s, U = %.2g %s (k = %.2f) at %s\n", k1.value, k1.unit.c_str(),
                k1.expanded_uncertainty, k1.unit.c_str(), k1.coverage_factor,
                budget.evaluated_at.c_str());
    for (const auto& r : largest_components(k1, 3)) {
      std::printf("  %5.1f %%  %s%s%s\n", r.percent, r.input.c_str(),
                  r.component.empty() ? "" : ", ", r.component.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "budget_csv: %s\n", e.what());
    return 2;
  }
}
