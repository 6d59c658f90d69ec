#include "budget_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "accelcal/core/units.hpp"
#include "accelcal/fit/four_point.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/stats/summary.hpp"
#include "accelcal/uncertainty/random.hpp"
#include "text_table.hpp"
#include "tumble_fit.hpp"
#include "uncertainty_output.hpp"

namespace accelcal::cli {

using Json = nlohmann::ordered_json;

namespace {

uncertainty::PropagationResult propagate_model(const calibration::StationModel& m,
                                               const std::vector<uncertainty::Input>& inputs,
                                               const calibration::Plan& plan) {
  return uncertainty::propagate(inputs, {}, m.function, m.output_names, m.output_units,
                                calibration::propagation_options(plan));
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

}  // namespace

BudgetReport evaluate_budget(const calibration::Plan& plan, const io::TumbleData* data_in) {
  BudgetReport r;
  r.published = calibration::published_arithmetic(plan);
  r.nominal_model = calibration::station_model(plan, calibration::nominal_readings(plan));
  r.nominal = propagate_model(r.nominal_model, r.nominal_model.inputs, plan);
  if (data_in == nullptr) return r;

  const io::TumbleData& data = *data_in;
  r.data_file = data.file;
  std::vector<std::string> units_in_order;
  std::map<std::string, std::vector<std::size_t>> runs_of;
  for (const auto& run : data.runs) {
    RunBudget b;
    b.unit = run.unit;
    b.run = run.run;
    b.readings = four_point_readings(data, run);
    const auto m = calibration::station_model(plan, b.readings);
    b.result = propagate_model(m, m.inputs, plan);
    if (runs_of.find(run.unit) == runs_of.end()) units_in_order.push_back(run.unit);
    runs_of[run.unit].push_back(r.runs.size());
    r.runs.push_back(std::move(b));
  }
  // Per unit: the spread predicted by the random components alone at the unit's mean readings,
  // against the observed s of its runs.
  for (const auto& unit : units_in_order) {
    const auto& idx = runs_of[unit];
    if (idx.size() < 2) continue;
    calibration::RunReadings mean;
    for (std::size_t k = 0; k < 4; ++k) {
      double sum = 0.0;
      for (std::size_t i : idx) sum += r.runs[i].readings.output_V[k];
      mean.output_V[k] = sum / static_cast<double>(idx.size());
    }
    const auto m = calibration::station_model(plan, mean);
    const auto random =
        propagate_model(m, calibration::inputs_of_class(m, calibration::ErrorClass::random), plan);
    for (std::size_t q = 0; q < m.output_names.size(); ++q) {
      std::vector<double> values;
      for (std::size_t i : idx) values.push_back(r.runs[i].result.outputs[q].value);
      const double s = *stats::summarize(values).s;
      const double sigma = random.outputs[q].std_uncertainty;
      if (!(sigma > 0.0)) continue;  // no random component reaches this coefficient
      r.spread.push_back({unit, m.output_names[q], m.output_units[q],
                          stats::chi_square_variance_test(s, values.size(), sigma)});
    }
  }
  return r;
}

uncertainty::MonteCarloResult budget_monte_carlo(const calibration::Plan& plan,
                                                 const BudgetReport& report, std::uint64_t trials,
                                                 std::uint64_t seed) {
  uncertainty::MonteCarloOptions o;
  o.trials = trials;
  o.seed = seed;
  o.coverage_probability = plan.coverage_probability;
  const auto& m = report.nominal_model;
  return uncertainty::run_monte_carlo(m.inputs, {}, m.function, m.output_names, m.output_units, o,
                                      &report.nominal);
}

void add_run_monte_carlo(const calibration::Plan& plan, BudgetReport& report, std::uint64_t trials,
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

Json published_budget_json(const uncertainty::PublishedK1Budget& b) {
  // K1 reported in mA/g like the other budgets; the eq. (18) terms keep their input units.
  const double to_mA = 1.0 / units::milli;
  const double u = b.u_c_A_per_g * to_mA;
  // The seed paper states u_c cut to two significant digits (2.66e-8 as 2.6e-8 A/g) and U as k
  // times that; the stated figures are reproduced beside the computed ones.
  const double scale = std::pow(10.0, std::floor(std::log10(u)) - 1.0);
  const double stated = std::floor(u / scale) * scale;
  Json rows = Json::array();
  for (const auto& t : b.terms) {
    rows.push_back(Json{{"output", "K1"},
                        {"kind", "component"},
                        {"input", t.source},
                        {"component", t.equation},
                        {"unit", t.input_unit},
                        {"distribution", "rectangular"},
                        {"std_uncertainty", t.u_input},
                        {"dof", nullptr},
                        {"sensitivity", t.sensitivity * to_mA},
                        {"multiplicity", t.multiplicity},
                        {"contribution", t.contribution_A_per_g * to_mA},
                        {"percent", 100.0 * t.multiplicity * t.contribution_A_per_g *
                                        t.contribution_A_per_g / (b.u_c_A_per_g * b.u_c_A_per_g)}});
  }
  return Json{
      {"method", "Yu & Xiong 2018 eq. (18): fixed multiplicities, nominal outputs"},
      {"outputs", Json::array({Json{{"name", "K1"},
                                    {"unit", "mA/g"},
                                    {"std_uncertainty", u},
                                    {"dof_eff", nullptr},
                                    {"coverage_factor", b.coverage_factor},
                                    {"expanded_uncertainty", b.expanded_A_per_g * to_mA},
                                    {"stated_std_uncertainty", stated},
                                    {"stated_expanded_uncertainty", b.coverage_factor * stated}}})},
      {"budget", std::move(rows)}};
}

Json budget_json(const calibration::Plan& plan, const calibration::Catalogue& catalogue,
                 const BudgetReport& report) {
  const auto options = calibration::propagation_options(plan);
  Json runs = Json::array();
  for (const auto& b : report.runs) {
    Json run{{"unit", b.unit},
             {"run", b.run},
             {"budget", propagation_json(plan.file, plan.title, {}, options, b.result)}};
    if (b.monte_carlo) run["monte_carlo"] = monte_carlo_json(*b.monte_carlo);
    runs.push_back(std::move(run));
  }
  Json spread = Json::array();
  for (const auto& s : report.spread) {
    spread.push_back(Json{{"unit", s.unit},
                          {"coefficient", s.coefficient},
                          {"coefficient_unit", s.coefficient_unit},
                          {"n", s.test.n},
                          {"observed_s", s.test.observed_s},
                          {"predicted_sd", s.test.predicted_sd},
                          {"statistic", s.test.statistic},
                          {"dof", s.test.dof},
                          {"p_value", s.test.p_value},
                          {"alpha", s.test.alpha},
                          {"verdict", stats::to_string(s.test.verdict)},
                          {"verdict_text", verdict_text(s.test.verdict)}});
  }
  Json instruments = Json::array();
  instruments.push_back(Json{{"role", "DMM"},
                             {"name", plan.dmm.name},
                             {"use", plan.dmm_range.function + " " + plan.dmm_range.name + ", " +
                                         plan.dmm_interval + " specification"}});
  instruments.push_back(
      Json{{"role", "sampling resistor"},
           {"name", fmt::format("{} ohm, {} ppm/°C", format_number(plan.resistor_ohm),
                                format_number(plan.tcr_ppm_per_C))},
           {"use", plan.resistor_instrument}});
  instruments.push_back(
      Json{{"role", "level"}, {"name", plan.level.name}, {"use", "base levelling"}});
  instruments.push_back(Json{
      {"role", "dividing head encoder"}, {"name", plan.encoder.name}, {"use", "indexing angle"}});
  Json j{{"plan", Json{{"file", plan.file},
                       {"title", plan.title},
                       {"mounting", model::to_string(plan.mounting)},
                       {"catalogue", catalogue.directory()},
                       {"lab_temperature_C", plan.lab_temperature_C},
                       {"lab_half_range_C", plan.lab_half_range_C},
                       {"gravity_g", plan.gravity_g},
                       {"u_gravity_g", plan.u_gravity_g},
                       {"coverage_probability", plan.coverage_probability},
                       {"instruments", std::move(instruments)}}},
         {"data", report.data_file.empty() ? Json(nullptr) : Json(report.data_file)},
         {"published_budget", published_budget_json(report.published)},
         {"proper_budget", propagation_json(plan.file, plan.title, {}, options, report.nominal)},
         {"runs", std::move(runs)},
         {"repeatability", std::move(spread)}};
  if (report.monte_carlo) j["monte_carlo"] = monte_carlo_json(*report.monte_carlo);
  return j;
}

void print_spread_table(std::ostream& out, const BudgetReport& report) {
  TextTable t;
  t.column("unit", TextTable::Align::left)
      .column("coefficient", TextTable::Align::left)
      .column("n")
      .column("observed s")
      .column("predicted σ (random)")
      .column("χ²")
      .column("p")
      .column("verdict", TextTable::Align::left);
  for (const auto& s : report.spread) {
    t.row({s.unit, s.coefficient + " (" + s.coefficient_unit + ")", std::to_string(s.test.n),
           fmt::format("{:.3g}", s.test.observed_s), fmt::format("{:.3g}", s.test.predicted_sd),
           fmt::format("{:.3g}", s.test.statistic), fmt::format("{:.3g}", s.test.p_value),
           verdict_text(s.test.verdict)});
  }
  t.print(out);
}

void print_budget_report(std::ostream& out, const calibration::Plan& plan,
                         const BudgetReport& report) {
  out << "accelcal budget: " << plan.file << '\n';
  if (!plan.title.empty()) out << "  " << plan.title << '\n';
  out << fmt::format(
      "\nThe published arithmetic (Yu & Xiong 2018 eq. 18) from this station: "
      "u_c(K1) = {:.3g} A/g, U = {:.3g} mA/g (k = {:g})\n",
      report.published.u_c_A_per_g, report.published.expanded_A_per_g / units::milli,
      report.published.coverage_factor);
  out << "\nEach quantity once, at nominal readings (every instrument error an input of its own)\n";
  print_propagation_results(out, report.nominal);
  out << "\nBudget of K1 (mA/g)\n";
  print_budget_table(out, report.nominal.outputs.at(0));
  if (!report.runs.empty()) {
    out << "\nEvery run of " << report.data_file << " at its own readings (all components)\n";
    TextTable t;
    t.column("unit", TextTable::Align::left).column("run");
    for (const auto& o : report.nominal.outputs) {
      t.column(o.name + " (" + o.unit + ")").column("U");
    }
    for (const auto& b : report.runs) {
      std::vector<std::string> cells{b.unit, std::to_string(b.run)};
      for (const auto& o : b.result.outputs) {
        cells.push_back(format_with_uncertainty(o.value, o.std_uncertainty));
        cells.push_back(fmt::format("{:.2g}", o.expanded_uncertainty));
      }
      t.row(std::move(cells));
    }
    t.print(out);
    out << "\nRun-to-run spread against the random components alone (two-sided χ² test, α = "
           "0.05)\n";
    print_spread_table(out, report);
  }
  if (report.monte_carlo) print_monte_carlo(out, report.nominal, *report.monte_carlo);
}

}  // namespace accelcal::cli
