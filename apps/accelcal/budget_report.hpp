// The evaluation behind `accelcal budget` and the seed paper's demo: per-run budgets from a
// plan, the repeatability test, and their output.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "accelcal/calibration/station_model.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/stats/variance_test.hpp"
#include "accelcal/uncertainty/monte_carlo.hpp"

namespace accelcal::cli {

struct RunBudget {
  std::string unit;
  long run = 0;
  calibration::RunReadings readings;
  uncertainty::PropagationResult result;  ///< all components (the absolute uncertainty)
  std::optional<uncertainty::MonteCarloResult> monte_carlo;  ///< at the run's readings, on request
};

struct SpreadResult {
  std::string unit;
  std::string coefficient;  ///< output name, e.g. K1
  std::string coefficient_unit;
  stats::VarianceTest test;
};

struct BudgetReport {
  std::string data_file;  ///< empty without --data
  uncertainty::PublishedK1Budget published;
  calibration::StationModel nominal_model;
  uncertainty::PropagationResult nominal;  ///< each quantity once, at nominal readings
  std::vector<RunBudget> runs;
  std::vector<SpreadResult> spread;
  std::optional<uncertainty::MonteCarloResult> monte_carlo;
};

/// Evaluates a plan at nominal readings, and at every run of `data` when given.
BudgetReport evaluate_budget(const calibration::Plan& plan, const io::TumbleData* data);

uncertainty::MonteCarloResult budget_monte_carlo(const calibration::Plan& plan,
                                                 const BudgetReport& report, std::uint64_t trials,
                                                 std::uint64_t seed);

/// Monte Carlo at every run's readings (each run seeded from `seed` and its index).
void add_run_monte_carlo(const calibration::Plan& plan, BudgetReport& report, std::uint64_t trials,
                         std::uint64_t seed);

nlohmann::ordered_json budget_json(const calibration::Plan& plan,
                                   const calibration::Catalogue& catalogue,
                                   const BudgetReport& report);

/// The published arithmetic in the record shape of `accelcal uncertainty --json`.
nlohmann::ordered_json published_budget_json(const uncertainty::PublishedK1Budget& b);

void print_budget_report(std::ostream& out, const calibration::Plan& plan,
                         const BudgetReport& report);

/// The repeatability table alone (used by the demo).
void print_spread_table(std::ostream& out, const BudgetReport& report);

}  // namespace accelcal::cli
