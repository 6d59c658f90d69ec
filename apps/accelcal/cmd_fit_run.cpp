// `accelcal fit`: a data file's runs, or a stored run's, fitted under the plan and the settings
// given over it; the tables, the JSON or the table files printed.
#include "accelcal/analysis/calibration.hpp"
#include "accelcal/analysis/calibration_json.hpp"
#include "accelcal/analysis/fit_text.hpp"
#include "accelcal/analysis/tables.hpp"
#include "accelcal/calibration/plan.hpp"
#include "accelcal/campaign/stored_report_json.hpp"
#include "cmd_fit.hpp"

namespace accelcal::cli {

namespace {

using analysis::FitMethod;
using analysis::FitOptions;
using analysis::FitResult;

// The settings given on the command line over `settings` (a plan's, or the defaults); each one
// that replaces a plan's is named in `overrides`.
void apply_options(const FitArgs& a, FitOptions& settings, bool from_plan,
                   std::vector<std::string>& overrides) {
  auto note = [&](const char* what) {
    if (from_plan) overrides.push_back(what);
  };
  if (a.resistance_ohm) {
    settings.resistance_ohm = a.resistance_ohm;
    note("--resistance-ohm");
  }
  if (a.level_angle_rad) {
    settings.options.level_angle_rad = *a.level_angle_rad;
    note("--level-angle-rad");
  }
  if (a.mounting) {
    settings.options.mounting = *model::parse_mounting(*a.mounting);  // checked by the option
    note("--mounting");
  }
  if (const auto g = gravity_of(a.gravity)) {
    settings.gravity = *g;
    note(a.gravity.latitude_deg ? "--latitude-deg"
         : a.gravity.gravity_g  ? "--gravity-g"
                                : "--gravity-m-s2");
  }
  settings.options.angle_tolerance_deg = a.angle_tolerance_deg;
  settings.method = a.method == "four-point"   ? FitMethod::four_point
                    : a.method == "n-position" ? FitMethod::n_position
                                               : FitMethod::automatic;
  if (!a.terms.empty()) settings.terms = fit::parse_terms(a.terms);
}

// A stored run's fit (campaign::stored_fit) under its plan and the options given over it, each
// option that replaces the plan's said on standard error.
campaign::StoredFit fit_stored_run(const FitArgs& a, const calibration::Catalogue& catalogue) {
  const store::Store db(a.db, store::Access::existing);
  std::vector<std::string> overrides;
  campaign::StoredFitOptions o;
  o.partial = a.partial;
  o.override_plan = a.plan;
  o.adjust = [&](FitOptions& settings) {
    apply_options(a, settings, settings.plan != nullptr, overrides);
  };
  campaign::StoredFit f = campaign::stored_fit(db, *a.run, catalogue, o);
  if (a.partial) std::cerr << "accelcal fit: " << campaign::preliminary_text(*a.run, f);
  if (f.run->plan_overridden) overrides.insert(overrides.begin(), "--plan " + a.plan);
  for (const auto& w : overrides) {
    std::cerr << "accelcal fit: " << w << " given: it replaces the stored plan's\n";
  }
  return f;
}

// The tables (or the JSON, or the table files) of a fit.
int print_fit(const FitArgs& a, const io::TumbleData& data,
              const analysis::CalibrationResult& result, const analysis::Json& document) {
  const bool csv = write_table_outputs(a.tables, {analysis::fit_table(result.fit)});
  if (!csv && a.json) print_json(document);
  if (!csv && !a.json) analysis::print_calibration_fit(std::cout, data, result, a.method);
  return result.usable() ? 0 : 1;
}

}  // namespace

int run_fit(FitArgs a) {
  a.tables.inputs = {a.file, a.plan, a.db};
  check_table_outputs(a.tables);
  const calibration::Catalogue catalogue(catalogue_directory(a.catalogue));
  if (!a.db.empty()) {
    const campaign::StoredFit f = fit_stored_run(a, catalogue);
    return print_fit(a, f.run->data, f.analysis, f.document);
  }
  std::optional<calibration::Plan> plan;
  if (!a.plan.empty()) plan = calibration::read_plan(a.plan, catalogue);
  const io::TumbleData data = read_data_file(a.file, a.file_options, "fit");
  analysis::AnalysisOptions o;
  if (plan) analysis::use_plan(o.fit, *plan);
  o.keep_fit_settings = true;
  std::vector<std::string> none;  // a data file's plan is never overridden (the options check)
  apply_options(a, o.fit, false, none);
  const analysis::CalibrationResult result = analysis::analyse(data, plan ? &*plan : nullptr, o);
  return print_fit(a, data, result, analysis::fit_document(data, result));
}

}  // namespace accelcal::cli
