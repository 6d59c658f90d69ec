#include "accelcal/analysis/budget.hpp"

#include <fmt/format.h>

#include "accelcal/core/error.hpp"
#include "accelcal/stats/summary.hpp"
#include "accelcal/uncertainty/random.hpp"

namespace accelcal::analysis {

namespace {

uncertainty::PropagationResult propagate_model(const calibration::StationModel& m,
                                               const std::vector<uncertainty::Input>& inputs,
                                               const calibration::Plan& plan) {
  return uncertainty::propagate(inputs, {}, m.function, m.output_names, m.output_units,
                                calibration::propagation_options(plan));
}

// The spread of a group's runs against the spread the random components alone predict at the
// group's mean readings.
void add_spread(const calibration::Plan& plan, const RunGroup& g, BudgetResult& r) {
  const std::vector<std::size_t>& idx = g.runs;
  if (idx.size() < 2) return;
  const auto m = calibration::station_model(plan, mean_readings(r, g));
  const auto random =
      propagate_model(m, calibration::inputs_of_class(m, calibration::ErrorClass::random), plan);
  for (std::size_t q = 0; q < m.output_names.size(); ++q) {
    std::vector<double> values;
    for (std::size_t i : idx) values.push_back(r.runs[i].result.outputs[q].value);
    const double s = *stats::summarize(values).s;
    const double sigma = random.outputs[q].std_uncertainty;
    if (!(sigma > 0.0)) continue;  // no random component reaches this coefficient
    r.spread.push_back({g.unit, g.temperature_C, m.output_names[q], m.output_units[q],
                        stats::chi_square_variance_test(s, values.size(), sigma)});
  }
}

}  // namespace

calibration::RunReadings mean_readings(const BudgetResult& b, const RunGroup& g) {
  calibration::RunReadings mean;
  for (std::size_t k = 0; k < 4; ++k) {
    double sum = 0.0;
    for (std::size_t i : g.runs) sum += b.runs.at(i).readings.output_V[k];
    mean.output_V[k] = sum / static_cast<double>(g.runs.size());
  }
  return mean;
}

const char* verdict_text(stats::SpreadVerdict v) {
  switch (v) {
    case stats::SpreadVerdict::consistent:
      return "consistent: the random effects explain the spread";
    case stats::SpreadVerdict::more_than_predicted:
      return "more spread than the random effects explain";
    case stats::SpreadVerdict::less_than_predicted:
      return "less spread than the random effects predict";
  }
  return "";
}

BudgetResult evaluate_budget(const calibration::Plan& plan) {
  BudgetResult r;
  r.nominal_model = calibration::station_model(plan, calibration::nominal_readings(plan));
  r.nominal = propagate_model(r.nominal_model, r.nominal_model.inputs, plan);
  return r;
}

BudgetResult evaluate_budget(const calibration::Plan& plan, const io::TumbleData& data,
                             const FitResult& fits) {
  BudgetResult r = evaluate_budget(plan);
  r.data_file = data.file;
  for (std::size_t i = 0; i < data.runs.size(); ++i) {
    const io::TumbleRun& run = data.runs[i];
    const RunFit& f = fits.fits.at(i);
    RunBudget b;
    b.unit = run.unit;
    b.run = run.run;
    b.temperature_C = f.temperature_C;
    b.readings = four_point_readings(data, run);  // names a run off the four positions
    if (f.method != FitMethod::four_point || !f.instrument_result) {
      throw Error(fmt::format("unit {} run {}: the station budget models the four-point tumble "
                              "fitted under the plan",
                              run.unit, run.run),
                  run.where);
    }
    b.result = *f.instrument_result;
    r.runs.push_back(std::move(b));
  }
  // Runs and fits correspond, so a group's run indices are budget indices too.
  for (const RunGroup& g : fits.groups) add_spread(plan, g, r);
  if (!fits.groups.empty()) {
    const RunGroup& g = fits.groups.front();
    r.nominal_model = calibration::station_model(plan, mean_readings(r, g));
    r.nominal = propagate_model(r.nominal_model, r.nominal_model.inputs, plan);
    r.evaluated_at =
        fmt::format("the mean readings of unit {} ({} run{}{})", g.unit, g.runs.size(),
                    g.runs.size() == 1 ? "" : "s",
                    g.temperature_C ? fmt::format(", {:.1f} °C", *g.temperature_C) : std::string());
  }
  return r;
}

uncertainty::MonteCarloResult budget_monte_carlo(const calibration::Plan& plan,
                                                 const BudgetResult& report, std::uint64_t trials,
                                                 std::uint64_t seed) {
  uncertainty::MonteCarloOptions o;
  o.trials = trials;
  o.seed = seed;
  o.coverage_probability = plan.coverage_probability;
  const auto& m = report.nominal_model;
  return uncertainty::run_monte_carlo(m.inputs, {}, m.function, m.output_names, m.output_units, o,
                                      &report.nominal);
}

void add_run_monte_carlo(const calibration::Plan& plan, BudgetResult& report, std::uint64_t trials,
                         std::uint64_t seed) {
  uncertainty::MonteCarloOptions o;
  o.trials = trials;
  o.coverage_probability = plan.coverage_probability;
  for (std::size_t i = 0; i < report.runs.size(); ++i) {
    auto& b = report.runs[i];
    const auto m = calibration::station_model(plan, b.readings);
    o.seed = uncertainty::stream_seed(seed, i + 1);
    b.monte_carlo = uncertainty::run_monte_carlo(m.inputs, {}, m.function, m.output_names,
                                                 m.output_units, o, &b.result);
  }
}

}  // namespace accelcal::analysis
