#include "accelcal/campaign/stored_report_json.hpp"

#include <fmt/format.h>

#include <utility>

#include "accelcal/analysis/allan_json.hpp"
#include "accelcal/analysis/calibration_json.hpp"
#include "accelcal/analysis/static_tests.hpp"
#include "accelcal/analysis/static_tests_json.hpp"
#include "accelcal/analysis/tempco.hpp"
#include "accelcal/analysis/tempco_json.hpp"
#include "accelcal/analysis/turn_on.hpp"
#include "accelcal/analysis/turn_on_json.hpp"
#include "accelcal/campaign/last_calibration.hpp"
#include "accelcal/campaign/stored_run_json.hpp"
#include "accelcal/seed/seed_json.hpp"

namespace accelcal::campaign {

void evaluate_report(const calibration::Plan& plan, const calibration::Catalogue& catalogue,
                     const io::TumbleData& data, const ReportOptions& options,
                     analysis::ReportParts& parts, const store::Store* db, const StoredRun* run) {
  analysis::AnalysisOptions o;
  o.monte_carlo_trials = options.monte_carlo_trials;
  o.seed = options.seed;
  o.run_monte_carlo = false;
  const analysis::CalibrationResult result =
      db != nullptr && run != nullptr ? analyse_stored_run(*db, *run, &plan, o, catalogue)
                                      : analyse(data, &plan, o);
  parts.fit = fit_document(data, result);
  parts.budget =
      seed::with_published_budget(analysis::budget_document(plan, catalogue, result), plan);
  parts.temperature = temperature_section(data, result.fit, options.reference_C);
  parts.turn_on = turn_on_section(data, result, plan);
}

analysis::ReportParts file_report_parts(const calibration::Plan& plan, const std::string& plan_file,
                                        const io::TumbleData& data,
                                        const calibration::Catalogue& catalogue,
                                        const ReportOptions& options) {
  analysis::ReportParts parts;
  evaluate_report(plan, catalogue, data, options, parts);
  parts.source = fmt::format("{} under the plan {}", data.file, plan_file);
  parts.identification = Json{{"plan", plan_file}};
  return parts;
}

analysis::ReportParts file_report_parts(const std::string& plan_file, const io::TumbleData& data,
                                        const calibration::Catalogue& catalogue,
                                        const ReportOptions& options) {
  return file_report_parts(calibration::read_plan(plan_file, catalogue), plan_file, data, catalogue,
                           options);
}

Json report_allan_section(const analysis::AllanFileOptions& request) {
  Json section = allan_json(request, analyse_allan(request));
  section["record_unit"] = request.unit.empty() ? std::string("record unit") : request.unit;
  return section;
}

analysis::ReportParts stored_report_parts(const store::Store& db, long run_id,
                                          const calibration::Catalogue& catalogue,
                                          const ReportOptions& options,
                                          const std::string& override_plan) {
  const StoredRun run = load_stored_run(db, run_id, catalogue, override_plan);
  analysis::ReportParts parts;
  const calibration::Plan& plan = plan_of(run, db.path());
  if (auto t = static_test_section(db, run.record, plan)) {
    parts.fit = nullptr;
    parts.static_key = t->key;
    parts.static_test = std::move(t->document);
  } else {
    evaluate_report(plan, catalogue, run.data, options, parts, &db, &run);
  }
  parts.source = fmt::format("run {} in {}", run_id, db.path());
  parts.identification = stored_identification(db, run.record);
  parts.run_status = store::to_string(run.record.status);
  return parts;
}

Json preliminary_json(const store::RunRecord& record, const std::vector<std::string>& left_out) {
  return {{"run_status", std::string(store::to_string(record.status))}, {"left_out", left_out}};
}

std::string preliminary_text(long run_id, const StoredFit& fit) {
  std::string text =
      fmt::format("preliminary: run {} is {}; its {} complete tumble(s) fitted{}\n", run_id,
                  store::to_string(fit.record.status), fit.run->data.runs.size(),
                  fit.left_out.empty() ? "" : ", left out:");
  for (const auto& l : fit.left_out) text += "  " + l + '\n';
  return text;
}

namespace {

// One plan (issue 46): settings a front end put over the plan's make a plan of their own, so
// that the uncertainty model is evaluated at the R, theta0 and g the fit used (it read the
// stored plan's: fit --resistance-ohm 600 gave K1 at 600 ohm with its u at 500).
std::unique_ptr<const calibration::Plan> overridden_plan(const calibration::Plan& plan,
                                                         const analysis::FitOptions& s) {
  const bool same =
      s.resistance_ohm == plan.resistor_ohm && s.options.level_angle_rad == plan.level_angle_rad &&
      s.options.mounting == plan.mounting && s.gravity.origin == plan.gravity.origin &&
      s.gravity.value_m_per_s2 == plan.gravity.value_m_per_s2 &&
      s.gravity.std_uncertainty_m_per_s2 == plan.gravity.std_uncertainty_m_per_s2;
  if (same) return nullptr;
  auto p = std::make_unique<calibration::Plan>(plan);
  if (s.resistance_ohm && *s.resistance_ohm != plan.resistor_ohm) {
    // The resistor's bounds go with its value, relative to it: a plan stating the new value
    // derives them from its instrument's specification, whose range term (a small part of it)
    // does not scale; the relative uncertainty the plan gives is kept.
    const double scale = *s.resistance_ohm / plan.resistor_ohm;
    p->resistor_ohm = *s.resistance_ohm;
    p->resistor_half_width_ohm *= scale;
    p->resistor_certificate_u_ohm *= scale;
  }
  p->level_angle_rad = s.options.level_angle_rad;
  p->mounting = s.options.mounting;
  p->gravity = s.gravity;
  p->gravity_stated = true;
  return p;
}

}  // namespace

StoredFit stored_fit(const store::Store& db, long run_id, const calibration::Catalogue& catalogue,
                     const StoredFitOptions& options) {
  StoredRun run = load_stored_run(db, run_id, catalogue, options.override_plan);
  StoredFit out;
  out.record = run.record;
  if (options.partial) {
    CompleteTumbles complete = complete_tumbles(run.data);
    out.left_out = std::move(complete.left_out);
    run.data = std::move(complete.data);
  }
  out.run = std::make_unique<const StoredRun>(std::move(run));
  analysis::AnalysisOptions o;
  if (out.run->plan) use_plan(o.fit, *out.run->plan);
  o.keep_fit_settings = true;
  if (options.adjust) options.adjust(o.fit);
  const calibration::Plan* plan = out.run->plan ? &*out.run->plan : nullptr;
  if (plan != nullptr) {
    out.overridden = overridden_plan(*plan, o.fit);
    if (out.overridden) plan = o.fit.plan = out.overridden.get();
  }
  out.analysis = analyse_stored_run(db, *out.run, plan, o, catalogue);
  out.document = fit_document(out.run->data, out.analysis);
  if (options.partial) out.document["preliminary"] = preliminary_json(out.record, out.left_out);
  out.usable = out.analysis.usable();
  return out;
}

const calibration::Plan& FinishedRun::plan() const {
  return *run->plan;
}

bool FinishedRun::usable() const {
  if (static_test) return static_test->document.value("usable", false);
  return calibration && calibration->usable();
}

FinishedRun store_finished_run(store::Store& db, long run_id,
                               const calibration::Catalogue& catalogue) {
  FinishedRun out;
  out.run = std::make_unique<const StoredRun>(load_stored_run(db, run_id, catalogue));
  const calibration::Plan& plan = plan_of(*out.run, db.path());
  out.static_test = static_test_section(db, out.run->record, plan);
  if (out.static_test) {
    db.save_result(run_id, out.static_test->key, out.static_test->document.dump());
    return out;
  }
  out.calibration = analyse_stored_run(db, *out.run, &plan, {}, catalogue);
  out.fit = fit_document(out.run->data, *out.calibration);
  db.save_result(run_id, "fit", out.fit.dump());
  if (out.calibration->budget) {
    db.save_result(run_id, "budget",
                   seed::with_published_budget(
                       analysis::budget_document(plan, catalogue, *out.calibration), plan)
                       .dump());
  }
  out.turn_on = turn_on_section(out.run->data, *out.calibration, plan);
  if (!out.turn_on.is_null()) db.save_result(run_id, "turn_on_repeatability", out.turn_on.dump());
  return out;
}

}  // namespace accelcal::campaign
