#include "accelcal/seed/demo.hpp"

#include <utility>

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/calibration_json.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/seed/demo_json.hpp"
#include "accelcal/seed/paper.hpp"
#include "accelcal/seed/seed.hpp"
#include "accelcal/seed/seed_json.hpp"

namespace accelcal::seed {

using analysis::AnalysisOptions;
using analysis::ReportParts;

bool SeedDemo::others_spread_more() const {
  const auto& spread = station_budget().spread;
  bool others_more = !spread.empty();
  for (const auto& r : spread) {
    if (r.coefficient != "K1") {
      others_more = others_more && r.test.verdict == stats::SpreadVerdict::more_than_predicted;
    }
  }
  return others_more;
}

SeedDemo seed_demo(io::TumbleData data, const calibration::Catalogue& catalogue) {
  SeedDemo d;
  d.data = std::move(data);
  d.settings.resistance_ohm = seed::paper::resistance_ohm;
  d.fit = analysis::fit_tumble_data(d.data, d.settings);
  gravity::ComputedSpec site;
  site.latitude_deg = seed::paper::site_latitude_deg;
  site.height_m = seed::paper::site_height_m;
  site.site = "Beijing (near the paper's institute; illustrative)";
  d.beijing = gravity::computed(site);
  for (const auto& s : d.fit.summaries) {
    if (s.coefficient != model::Coefficient::k1) continue;
    d.k1_per_g_n_at_beijing.emplace_back(
        s.unit, gravity::k1_per_standard_gravity(s.summary.mean, d.beijing.value_m_per_s2));
  }
  d.printed = seed::published_k1_budget(seed::published_inputs(true));
  d.exact = seed::published_k1_budget(seed::published_inputs(false));
  d.proper_model = seed::k1_proper_model();
  const uncertainty::ModelFile& m = d.proper_model;
  d.proper = uncertainty::propagate(m.inputs, m.correlations, m.function(), m.output_names(),
                                    m.output_units(), m.options);
  d.plan = std::make_unique<const calibration::Plan>(seed::station_plan(catalogue));
  AnalysisOptions o;
  o.monte_carlo_trials = 200000;
  o.run_monte_carlo = false;
  d.station = analysis::analyse(d.data, d.plan.get(), o);
  if (!d.station.budget)
    throw Error(d.data.file + ": the demo's station budget needs four-point runs");
  return d;
}

Json seed_demo_report(const SeedDemo& demo, const calibration::Catalogue& catalogue,
                      const std::string& source, const std::string& version) {
  ReportParts parts;
  parts.source = source;
  parts.identification = Json{{"plan", demo.plan->file}};
  parts.fit = analysis::fit_document(demo.data, demo.station);
  parts.budget = with_published_budget(
      analysis::budget_document(*demo.plan, catalogue, demo.station), *demo.plan);
  return analysis::report_document(std::move(parts), version);
}

Json seed_demo_json(const SeedDemo& demo, const calibration::Catalogue& catalogue,
                    const std::string& report_file) {
  Json j = analysis::fit_report_json(demo.data, demo.settings, demo.fit);
  Json per_g_n = Json::array();
  for (const auto& [unit, k1] : demo.k1_per_g_n_at_beijing)
    per_g_n.push_back(Json{{"unit", unit}, {"k1_mA_per_g_n", k1}});
  j["per_g_n_at_beijing"] =
      Json{{"gravity", analysis::gravity_json(demo.beijing)}, {"mean_k1", std::move(per_g_n)}};
  if (!report_file.empty()) j["report_file"] = report_file;
  j["published_budget"] =
      seed::published_terms_json(demo.printed, "the paper's rounded standard uncertainties");
  j["published_budget_unrounded"] =
      seed::published_terms_json(demo.exact, "the paper's bounds, no rounding");
  j["proper_budget"] =
      analysis::propagation_json(demo.proper_model, demo.proper_model.options, demo.proper);
  j["station_budget"] = with_published_budget(
      analysis::budget_json(*demo.plan, catalogue, demo.station_budget()), *demo.plan);
  return j;
}

}  // namespace accelcal::seed
