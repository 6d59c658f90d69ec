#include "accelcal/analysis/calibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/calibration_json.hpp"
#include "accelcal/core/check.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/utc.hpp"

namespace accelcal::analysis {

namespace {

UnitMonteCarlo unit_monte_carlo(const calibration::Plan& plan, const BudgetResult& b,
                                const RunGroup& g, std::uint64_t trials, std::uint64_t seed) {
  const auto m = calibration::station_model(plan, mean_readings(b, g));
  UnitMonteCarlo u{g.unit, g.temperature_C, {}, {}};
  u.guf = uncertainty::propagate(m.inputs, {}, m.function, m.output_names, m.output_units,
                                 calibration::propagation_options(plan));
  uncertainty::MonteCarloOptions o;
  o.trials = trials;
  o.seed = seed;
  o.coverage_probability = plan.coverage_probability;
  u.mc = uncertainty::run_monte_carlo(m.inputs, {}, m.function, m.output_names, m.output_units, o,
                                      &u.guf);
  return u;
}

}  // namespace

void AnalysisOptions::validate() const {
  fit.options.validate();
  check::positive(fit.set_point_tolerance_C, "set_point_tolerance_C");
  if (monte_carlo_trials != 0 && monte_carlo_trials < 1000) {
    throw Error("monte_carlo_trials must be 0 (none) or at least 1000, got " +
                std::to_string(monte_carlo_trials));
  }
}

bool CalibrationResult::usable() const {
  return std::all_of(fit.fits.begin(), fit.fits.end(), [](const RunFit& f) { return f.usable; });
}

CalibrationResult analyse(const io::TumbleData& data, const calibration::Plan* plan,
                          const AnalysisOptions& options) {
  options.validate();
  CalibrationResult a;
  a.settings = options.fit;
  if (plan != nullptr) {
    if (options.keep_fit_settings) {
      a.settings.plan = plan;
    } else {
      use_plan(a.settings, *plan);
    }
  }
  a.fit = fit_tumble_data(data, a.settings);
  if (plan == nullptr || !all_four_point(a.fit)) return a;
  const bool fitted = std::all_of(a.fit.fits.begin(), a.fit.fits.end(),
                                  [](const RunFit& f) { return f.instrument_result.has_value(); });
  if (!fitted) return a;  // an unusable run: no budget of the set
  a.budget = evaluate_budget(*plan, data, a.fit);
  if (options.monte_carlo_trials > 0) {
    a.budget->monte_carlo =
        budget_monte_carlo(*plan, *a.budget, options.monte_carlo_trials, options.seed);
    if (options.run_monte_carlo)
      add_run_monte_carlo(*plan, *a.budget, options.monte_carlo_trials, options.seed);
    if (options.unit_monte_carlo && !a.fit.groups.empty()) {
      a.unit_monte_carlo = unit_monte_carlo(*plan, *a.budget, a.fit.groups.front(),
                                            options.monte_carlo_trials, options.seed);
    }
  }
  return a;
}

BudgetResult station_budget(const io::TumbleData& data, const calibration::Plan& plan,
                            const AnalysisOptions& options) {
  CalibrationResult result = analyse(data, &plan, options);
  if (!result.budget) {
    for (const auto& f : result.fit.fits) {
      if (!f.usable)
        throw Error(fmt::format("unit {} run {} is not usable: {}", f.unit, f.run, f.reason));
    }
    throw Error("the station's budget models four-point runs (0, 90, 180 and 270 deg); " +
                data.file + " has runs of other positions: their uncertainty is in the fit");
  }
  return std::move(*result.budget);
}

ModelEvaluation evaluate_model(const uncertainty::ModelFile& model,
                               const uncertainty::PropagationOptions& options,
                               const std::optional<uncertainty::MonteCarloOptions>& monte_carlo) {
  ModelEvaluation e;
  try {
    e.guf = uncertainty::propagate(model.inputs, model.correlations, model.function(),
                                   model.output_names(), model.output_units(), options);
  } catch (const Error& err) {
    if (err.where()) throw;
    throw Error(err.message(), SourceLocation{model.file, 0, 0, ""});
  }
  if (monte_carlo) {
    std::vector<uncertainty::Expression> expressions;
    for (const auto& o : model.outputs) expressions.push_back(o.expression);
    e.monte_carlo = uncertainty::run_monte_carlo(model.inputs, model.correlations, expressions,
                                                 model.output_names(), model.output_units(),
                                                 *monte_carlo, &e.guf);
  }
  return e;
}

Json fit_document(const io::TumbleData& data, const CalibrationResult& a) {
  return fit_report_json(data, a.settings, a.fit);
}

Json budget_document(const calibration::Plan& plan, const calibration::Catalogue& catalogue,
                     const CalibrationResult& a) {
  if (!a.budget) return nullptr;
  Json j = budget_json(plan, catalogue, *a.budget);
  if (a.unit_monte_carlo) {
    const UnitMonteCarlo& u = *a.unit_monte_carlo;
    j["unit_monte_carlo"] =
        Json{{"unit", u.unit},
             {"temperature_C", json_number(u.temperature_C)},
             {"budget", propagation_json(plan.file, plan.title, {},
                                         calibration::propagation_options(plan), u.guf)},
             {"monte_carlo", monte_carlo_json(u.mc)}};
  }
  return j;
}

bool ReportParts::usable() const {
  if (!static_key.empty()) return static_test.is_object() && static_test.value("usable", false);
  if (!fit.is_object() || !fit.contains("fits")) return false;
  for (const auto& f : fit["fits"]) {
    if (!f.is_object() || !f.value("usable", false)) return false;
  }
  return true;
}

Json report_document(ReportParts parts, const std::string& version) {
  std::vector<std::string> units;
  const Json fits = parts.fit.is_object() ? parts.fit.value("fits", Json::array()) : Json::array();
  for (const auto& f : fits) {
    const auto u = f.value("unit", std::string());
    if (std::find(units.begin(), units.end(), u) == units.end()) units.push_back(u);
  }
  std::string list;
  for (const auto& u : units) list += (list.empty() ? "" : ", ") + u;
  if (!parts.static_key.empty()) list = parts.static_test.value("unit", std::string());
  const std::string title =
      parts.static_key == "warm_up"          ? "Warm-up of accelerometer " + list
      : parts.static_key == "bias_stability" ? "Short-term bias stability of accelerometer " + list
      : parts.static_key == "threshold"
          ? "Threshold and resolution of accelerometer " + list
          : "Calibration of accelerometer" + std::string(units.size() > 1 ? "s " : " ") + list +
                " in the Earth's gravity field";
  const bool complete = parts.run_status.empty() || parts.run_status == "complete";
  Json meta{{"title", complete ? title : "PRELIMINARY, run " + parts.run_status + ": " + title},
            {"source", parts.source},
            {"generated_utc", utc::format(std::chrono::system_clock::now())},
            {"accelcal_version", version}};
  if (!complete) meta["run_status"] = parts.run_status;
  Json doc{{"report", std::move(meta)},
           {"identification",
            parts.identification.is_null() ? Json::object() : std::move(parts.identification)},
           {"fit", std::move(parts.fit)},
           {"budget", std::move(parts.budget)},
           {"allan", std::move(parts.allan)},
           {"temperature", std::move(parts.temperature)},
           {"turn_on_repeatability", std::move(parts.turn_on)}};
  if (!parts.static_key.empty()) doc[parts.static_key] = std::move(parts.static_test);
  return doc;
}

}  // namespace accelcal::analysis
