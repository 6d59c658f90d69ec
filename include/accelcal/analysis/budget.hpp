// The station's uncertainty budget from a plan: each quantity once at nominal readings, every
// run at its own readings (the fit's evaluation, not a second one), Monte Carlo on request, and
// per unit and set point the repeatability test of the runs' spread against the random
// components.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/analysis/tumble_fit.hpp"
#include "accelcal/calibration/station_model.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/stats/variance_test.hpp"
#include "accelcal/uncertainty/monte_carlo.hpp"

namespace accelcal::analysis {

struct RunBudget {
  std::string unit;
  long run = 0;
  std::optional<double> temperature_C;
  calibration::RunReadings readings;
  uncertainty::PropagationResult result;  ///< all components (the absolute uncertainty)
  std::optional<uncertainty::MonteCarloResult> monte_carlo;  ///< at the run's readings, on request
};

struct SpreadResult {
  std::string unit;
  std::optional<double> temperature_C;  ///< the set point (RunGroup::temperature_C)
  std::string coefficient;              ///< output name, e.g. K1
  std::string coefficient_unit;
  stats::VarianceTest test;
};

struct BudgetResult {
  std::string data_file;  ///< empty without data
  /// The station's budget, each quantity once: at the plan's nominal readings without data;
  /// with data at the first unit's mean readings, so that no result names the uncertainty of
  /// another unit (the plan's nominal one) beside the unit measured.
  calibration::StationModel nominal_model;
  uncertainty::PropagationResult nominal;
  std::string evaluated_at = "the plan's nominal readings";  ///< which readings, in words
  std::vector<RunBudget> runs;
  std::vector<SpreadResult> spread;
  std::optional<uncertainty::MonteCarloResult> monte_carlo;  ///< of `nominal`, at its readings
};

/// A plan at nominal readings alone (no data).
BudgetResult evaluate_budget(const calibration::Plan& plan);

/// A plan at nominal readings and at every run of `data`, whose fit under the plan is `fits`
/// (fit_tumble_data with use_plan; every run four-point). Throws accelcal::Error when a run is
/// not a four-point run or was fitted without the plan.
BudgetResult evaluate_budget(const calibration::Plan& plan, const io::TumbleData& data,
                             const FitResult& fits);

/// Monte Carlo ([JCGM101]) of the station's budget, at its readings (evaluated_at).
uncertainty::MonteCarloResult budget_monte_carlo(const calibration::Plan& plan,
                                                 const BudgetResult& report, std::uint64_t trials,
                                                 std::uint64_t seed);

/// Monte Carlo at every run's readings (each run seeded from `seed` and its index).
void add_run_monte_carlo(const calibration::Plan& plan, BudgetResult& report, std::uint64_t trials,
                         std::uint64_t seed);

/// The mean readings of a group of the report's runs (RunGroup::runs index BudgetResult::runs).
calibration::RunReadings mean_readings(const BudgetResult& b, const RunGroup& g);

/// Words for a verdict of the spread test, as tables and the report show it.
const char* verdict_text(stats::SpreadVerdict v);

}  // namespace accelcal::analysis
