// The JSON documents of the analysis (docs/json.md), written from its typed results: what
// `--json` prints, what a station run stores, and what the report is rendered from.
#include "accelcal/analysis/analysis_json.hpp"

#include <fmt/format.h>

#include <cmath>

#include "accelcal/core/units.hpp"
#include "accelcal/fit/four_point.hpp"

namespace accelcal::analysis {

using uncertainty::BudgetRow;

namespace {

// A direction or mounting as the documents write it: its code, or "" when the file did not say.
template <class E>
std::string code_or_empty(const std::optional<E>& e) {
  return e ? std::string(model::code(*e)) : std::string();
}

Json dof_json(double dof) {
  return std::isinf(dof) ? Json(nullptr) : Json(dof);
}

std::string kind_name(BudgetRow::Kind k) {
  switch (k) {
    case BudgetRow::Kind::component:
      return "component";
    case BudgetRow::Kind::correlation:
      return "correlation";
    case BudgetRow::Kind::higher_order:
      return "higher_order";
  }
  return "component";
}

}  // namespace

std::optional<std::size_t> reference_quantity_index(const io::ReferenceValue& ref,
                                                    model::Mounting mounting) {
  if (ref.quantity == "K1") return 0;
  if (ref.quantity == "K0") return 1;
  if (ref.quantity == "K2") return 2;
  if (ref.quantity == "delta_o" && mounting == model::Mounting::output_axis_along_head) return 3;
  return std::nullopt;
}

Json matrix_json(const Eigen::MatrixXd& m) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

Json json_number(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

Json summary_json(const QuantitySummary& s) {
  Json j{{"unit", s.unit},
         {"temperature_C", json_number(s.temperature_C)},
         {"runs", s.runs},
         {"quantity", s.quantity},
         {"n", s.summary.n},
         {"mean", s.summary.mean},
         {"s", json_number(s.summary.s)},
         {"s_mean", json_number(s.summary.s_mean)},
         {"min", s.summary.min},
         {"max", s.summary.max},
         {"range", s.summary.range},
         {"population_std_deviation", s.population_std_deviation}};
  j["one_run"] = s.one_run ? Json{{"std_uncertainty", s.one_run->std_uncertainty},
                                  {"coverage_factor", s.one_run->coverage_factor},
                                  {"expanded_uncertainty", s.one_run->expanded_uncertainty}}
                           : Json(nullptr);
  if (s.mean) {
    const MeanUncertainty& m = *s.mean;
    j["mean_uncertainty"] = Json{{"std_uncertainty", m.std_uncertainty},
                                 {"u_systematic", m.u_systematic},
                                 {"u_random", m.u_random},
                                 {"random_basis", to_string(m.random_basis)},
                                 {"dof_eff", dof_json(m.dof_eff)},
                                 {"coverage_factor", m.coverage_factor},
                                 {"expanded_uncertainty", m.expanded_uncertainty}};
  } else {
    j["mean_uncertainty"] = nullptr;
  }
  return j;
}

Json fit_json(const RunFit& f) {
  const model::Mounting mounting = f.mounting;
  Json j{{"unit", f.unit},
         {"run", f.run},
         {"method", to_string(f.method)},
         {"mounting", f.mounting_name()},
         {"usable", f.usable}};
  j["reason"] = f.usable ? Json(nullptr) : Json(f.reason);
  if (f.method == FitMethod::four_point) {
    for (const auto& q : reported_quantities(mounting)) {
      const KeyedValue* v = f.find(q.key);
      j[q.key] = v != nullptr ? Json(v->value) : Json(nullptr);
    }
  } else {
    for (const auto& v : f.values) j[v.key] = v.value;
    const auto& n = *f.n_position;
    j["combinations"] = n.combinations;
    j["not_identified"] = n.not_identified;
    j["positions"] = n.positions;
    j["condition_number"] = n.condition;
    j["warnings"] = n.warnings;
    j["dof"] = n.dof;
    j["residual_std_uA"] = n.residual_std_A * 1e6;
    Json res = Json::array();
    for (double r : n.residuals_A) res.push_back(r * 1e6);
    j["residuals_uA"] = std::move(res);
    j["studentized_residuals"] = n.studentized_residuals;
    Json harmonics = Json::array();
    for (std::size_t k = 0; k < n.residual_harmonics_A.size(); ++k) {
      harmonics.push_back(
          Json{{"harmonic", k + 1}, {"amplitude_uA", n.residual_harmonics_A[k] * 1e6}});
    }
    j["residual_harmonics"] = std::move(harmonics);
    j["hysteresis"] = f.hysteresis ? Json{{"pairs", f.hysteresis->pairs},
                                          {"largest_ug", f.hysteresis->largest_ug},
                                          {"at_angle_deg", f.hysteresis->at_angle_deg},
                                          {"mean_ug", f.hysteresis->mean_ug}}
                                   : Json(nullptr);
    Json out = Json::array();
    for (std::size_t i = 0; i < n.outliers.size(); ++i) {
      if (n.outliers[i]) out.push_back(i);
    }
    j["outliers"] = std::move(out);
  }
  j["uncertainty_basis"] = to_string(f.uncertainty_basis);
  if (f.uncertainty_basis != UncertaintyBasis::none) {
    Json used = Json::object(), residuals = Json::object(), instruments = Json::object();
    for (const auto& v : f.values) {
      used[v.key] = json_number(v.std_uncertainty);
      residuals[v.key] = json_number(v.u_residuals);
      instruments[v.key] = json_number(v.u_instruments);
    }
    j["std_uncertainty"] = std::move(used);
    if (f.n_position) j["u_residuals"] = std::move(residuals);
    if (f.uncertainty_basis == UncertaintyBasis::instruments) {
      j["u_instruments"] = std::move(instruments);
      Json expanded = Json::object(), k = Json::object();
      for (const auto& v : f.values) {
        expanded[v.key] = json_number(v.expanded_uncertainty);
        k[v.key] = json_number(v.coverage_factor);
      }
      j["expanded_uncertainty"] = std::move(expanded);
      j["coverage_factor"] = std::move(k);
    }
  }
  j["temperature_C"] = json_number(f.temperature_C);
  const auto quantities = reported_quantities(mounting);
  Json refs = Json::array();
  for (const auto& ref : f.references) {
    const auto q = reference_quantity_index(ref, mounting);
    Json r{{"column", ref.column}, {"label", ref.label}};
    if (q) {
      const double value = ref.value_si * quantities[*q].from_si;
      const KeyedValue* v = f.find(quantities[*q].key);
      r["quantity"] = quantities[*q].key;
      r["value"] = value;
      r["difference"] = f.usable && v != nullptr ? Json(v->value - value) : Json(nullptr);
    } else {
      r["quantity"] = nullptr;
      r["value"] = ref.value_si;
      r["difference"] = nullptr;
    }
    refs.push_back(std::move(r));
  }
  j["references"] = std::move(refs);
  return j;
}

Json gravity_json(const gravity::SiteGravity& g) {
  return Json{{"per", g.per_standard_gravity() ? "g_n" : "local_g"},
              {"g_n_m_s2", constants::standard_gravity_m_per_s2},
              {"origin", gravity::to_string(g.origin)},
              {"value_m_s2", g.value_m_per_s2},
              {"std_uncertainty_m_s2", g.std_uncertainty_m_per_s2},
              {"value_g", g.value_g()},
              {"std_uncertainty_g", g.std_uncertainty_g()},
              {"site", g.site.empty() ? Json(nullptr) : Json(g.site)},
              {"source", g.source},
              {"latitude_deg", json_number(g.latitude_deg)},
              {"height_m", json_number(g.height_m)},
              {"basis", gravity::basis_text(g)},
              {"description", gravity::describe(g)}};
}

Json fit_report_json(const io::TumbleData& data, const FitOptions& settings,
                     const FitResult& report) {
  Json input{{"file", data.file},
             {"form", data.form == io::TumbleForm::long_form ? "long" : "wide"},
             {"output_unit", data.output_unit},
             {"resistance_ohm", json_number(settings.resistance_ohm)},
             {"level_angle_rad", settings.options.level_angle_rad},
             {"gravity_g", settings.gravity.value_g()},
             {"gravity", gravity_json(settings.gravity)},
             {"mounting", model::to_string(settings.options.mounting)},
             {"angle_tolerance_deg", settings.options.angle_tolerance_deg}};
  Json fits = Json::array();
  for (std::size_t i = 0; i < report.fits.size(); ++i) {
    Json f = fit_json(report.fits[i]);
    // The position means the fit used, in the file's output unit (fits and runs correspond).
    Json observations = Json::array();
    for (const auto& p : data.runs.at(i).positions) {
      observations.push_back(Json{{"angle_deg", p.angle_deg},
                                  {"direction", code_or_empty(p.direction)},
                                  {"mounting", code_or_empty(p.mounting)},
                                  {"mean_output", p.mean_output},
                                  {"samples", p.samples},
                                  {"temperature_C", json_number(p.temperature_C)}});
    }
    f["observations"] = std::move(observations);
    fits.push_back(std::move(f));
  }
  Json summaries = Json::array();
  for (const auto& s : report.summaries) summaries.push_back(summary_json(s));
  return Json{{"input", std::move(input)},
              {"fits", std::move(fits)},
              {"summaries", std::move(summaries)},
              {"warnings", report.warnings},
              {"limitations", fit::four_point_limitations(settings.options.mounting)}};
}

Json propagation_json(const uncertainty::ModelFile& model,
                      const uncertainty::PropagationOptions& options,
                      const uncertainty::PropagationResult& result) {
  return propagation_json(model.file, model.title, model.warnings, options, result);
}

Json propagation_json(const std::string& file, const std::string& title,
                      const std::vector<std::string>& file_warnings,
                      const uncertainty::PropagationOptions& options,
                      const uncertainty::PropagationResult& result) {
  Json outputs = Json::array();
  Json budget = Json::array();
  for (const auto& o : result.outputs) {
    outputs.push_back(Json{
        {"name", o.name},
        {"unit", o.unit},
        {"value", o.value},
        {"std_uncertainty", o.std_uncertainty},
        {"first_order_std_uncertainty", o.first_order_std_uncertainty},
        {"higher_order_std_uncertainty",
         o.higher_order_std_uncertainty ? Json(*o.higher_order_std_uncertainty) : Json(nullptr)},
        {"dof_eff", dof_json(o.dof_eff)},
        {"dof_method", std::string(uncertainty::to_string(o.dof_method))},
        {"dof_note", o.dof_note},
        {"coverage_factor", o.coverage_factor},
        {"coverage_probability",
         o.coverage_probability ? Json(*o.coverage_probability) : Json(nullptr)},
        {"expanded_uncertainty", o.expanded_uncertainty},
        {"interval", Json::array({o.interval_low, o.interval_high})},
        {"warnings", o.warnings}});
    for (const auto& r : o.budget) {
      Json row{{"output", r.output}, {"kind", kind_name(r.kind)}, {"input", r.input}};
      if (r.kind == BudgetRow::Kind::correlation) {
        row["input_b"] = r.input_b;
        row["coefficient"] = r.std_uncertainty;
        row["sensitivity"] = r.sensitivity;
        row["contribution"] = r.contribution;
      } else if (r.kind == BudgetRow::Kind::higher_order) {
        row["contribution"] = r.contribution;
      } else {
        row["component"] = r.component.empty() ? Json(nullptr) : Json(r.component);
        row["unit"] = r.unit;
        row["distribution"] = r.distribution
                                  ? Json(std::string(uncertainty::to_string(*r.distribution)))
                                  : Json(nullptr);
        row["value"] = r.value;
        row["std_uncertainty"] = r.std_uncertainty;
        row["dof"] = dof_json(r.dof);
        row["sensitivity"] = r.sensitivity;
        row["contribution"] = r.contribution;
      }
      // No share is defined when u_c is 0.
      row["percent"] = o.std_uncertainty > 0.0 ? Json(r.percent) : Json(nullptr);
      budget.push_back(std::move(row));
    }
  }
  Json names = Json::array();
  for (const auto& o : result.outputs) names.push_back(o.name);
  Json warnings = file_warnings;
  return Json{
      {"file", file},
      {"title", title},
      {"method",
       Json{{"order", options.order},
            {"coverage_probability",
             options.coverage_factor ? Json(nullptr) : Json(options.coverage_probability)},
            {"coverage_factor",
             options.coverage_factor ? Json(*options.coverage_factor) : Json(nullptr)},
            {"truncate_dof", options.truncate_dof}}},
      {"outputs", std::move(outputs)},
      {"budget", std::move(budget)},
      {"output_correlation", Json{{"outputs", names}, {"matrix", matrix_json(result.correlation)}}},
      {"output_covariance", Json{{"outputs", names}, {"matrix", matrix_json(result.covariance)}}},
      {"warnings", std::move(warnings)}};
}

Json monte_carlo_json(const uncertainty::MonteCarloResult& mc) {
  Json outputs = Json::array();
  for (const auto& o : mc.outputs) {
    Json v = nullptr;
    if (o.validation) {
      const auto& val = *o.validation;
      v = Json{{"digits", val.digits},
               {"delta", val.delta},
               {"guf_interval", Json::array({val.guf_low, val.guf_high})},
               {"d_low", val.d_low},
               {"d_high", val.d_high},
               {"passed", val.passed},
               {"verdict", val.verdict}};
    }
    outputs.push_back(Json{
        {"name", o.name},
        {"unit", o.unit},
        {"mean", o.mean},
        {"std_uncertainty", o.std_uncertainty},
        {"interval_symmetric",
         Json::array({o.intervals.symmetric.low, o.intervals.symmetric.high})},
        {"interval_shortest", Json::array({o.intervals.shortest.low, o.intervals.shortest.high})},
        {"histogram",
         Json{
             {"low", o.histogram.low}, {"high", o.histogram.high}, {"counts", o.histogram.counts}}},
        {"validation", std::move(v)}});
  }
  Json corr = Json::array();
  for (Eigen::Index i = 0; i < mc.correlation.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < mc.correlation.cols(); ++j) row.push_back(mc.correlation(i, j));
    corr.push_back(std::move(row));
  }
  return Json{
      {"usable", mc.usable},           {"reason", mc.usable ? Json(nullptr) : Json(mc.reason)},
      {"trials", mc.trials},           {"seed", mc.seed},
      {"threads", mc.threads},         {"coverage_probability", mc.coverage_probability},
      {"adaptive", mc.adaptive},       {"converged", mc.converged},
      {"batches", mc.batches},         {"batch_trials", mc.batch_trials},
      {"outputs", std::move(outputs)}, {"output_correlation", std::move(corr)},
      {"warnings", mc.warnings}};
}

namespace {

// The station's budget, with the readings it was evaluated at (BudgetResult::evaluated_at).
Json proper_budget_json(const calibration::Plan& plan,
                        const uncertainty::PropagationOptions& options,
                        const BudgetResult& report) {
  Json j = propagation_json(plan.file, plan.title, {}, options, report.nominal);
  j["evaluated_at"] = report.evaluated_at;
  return j;
}

}  // namespace

Json budget_json(const calibration::Plan& plan, const calibration::Catalogue& catalogue,
                 const BudgetResult& report) {
  const auto options = calibration::propagation_options(plan);
  Json runs = Json::array();
  for (const auto& b : report.runs) {
    Json run{{"unit", b.unit},
             {"run", b.run},
             {"temperature_C", json_number(b.temperature_C)},
             {"budget", propagation_json(plan.file, plan.title, {}, options, b.result)}};
    if (b.monte_carlo) run["monte_carlo"] = monte_carlo_json(*b.monte_carlo);
    runs.push_back(std::move(run));
  }
  Json spread = Json::array();
  for (const auto& s : report.spread) {
    spread.push_back(Json{{"unit", s.unit},
                          {"temperature_C", json_number(s.temperature_C)},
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
                       {"gravity_g", plan.gravity.value_g()},
                       {"u_gravity_g", plan.gravity.std_uncertainty_g()},
                       {"gravity", gravity_json(plan.gravity)},
                       {"coverage_probability", plan.coverage_probability},
                       {"instruments", std::move(instruments)}}},
         {"data", report.data_file.empty() ? Json(nullptr) : Json(report.data_file)},
         {"proper_budget", proper_budget_json(plan, options, report)},
         {"runs", std::move(runs)},
         {"repeatability", std::move(spread)}};
  if (report.monte_carlo) j["monte_carlo"] = monte_carlo_json(*report.monte_carlo);
  return j;
}

}  // namespace accelcal::analysis
