#include "accelcal/analysis/stored_report.hpp"

#include <fmt/format.h>

#include <utility>

#include "accelcal/analysis/last_calibration.hpp"
#include "accelcal/analysis/static_tests.hpp"
#include "accelcal/analysis/tempco.hpp"
#include "accelcal/analysis/turn_on.hpp"

namespace accelcal::analysis {

void evaluate_report(const calibration::Plan& plan, const calibration::Catalogue& catalogue,
                     const io::TumbleData& data, const ReportOptions& options, ReportParts& parts,
                     const store::Store* db, const StoredRun* run) {
  AnalysisOptions o;
  o.monte_carlo_trials = options.monte_carlo_trials;
  o.seed = options.seed;
  o.run_monte_carlo = false;
  const CalibrationAnalysis result = db != nullptr && run != nullptr
                                         ? analyse_stored_run(*db, *run, &plan, o, catalogue)
                                         : analyse(data, &plan, o);
  parts.fit = fit_document(data, result);
  parts.budget = budget_document(plan, catalogue, result);
  parts.temperature = temperature_section(data, result.fit, options.reference_C);
  parts.turn_on = turn_on_section(data, result, plan);
}

ReportParts file_report_parts(const calibration::Plan& plan, const std::string& plan_file,
                              const io::TumbleData& data, const calibration::Catalogue& catalogue,
                              const ReportOptions& options) {
  ReportParts parts;
  evaluate_report(plan, catalogue, data, options, parts);
  parts.source = fmt::format("{} under the plan {}", data.file, plan_file);
  parts.identification = Json{{"plan", plan_file}};
  return parts;
}

Json report_allan_section(const AllanRequest& request) {
  Json section = allan_json(request, analyse_allan(request));
  section["record_unit"] = request.unit.empty() ? std::string("record unit") : request.unit;
  return section;
}

ReportParts stored_report_parts(const store::Store& db, long run_id,
                                const calibration::Catalogue& catalogue,
                                const ReportOptions& options, const std::string& override_plan) {
  const StoredRun run = load_stored_run(db, run_id, catalogue, override_plan);
  ReportParts parts;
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
  AnalysisOptions o;
  if (out.run->plan) use_plan(o.fit, *out.run->plan);
  o.keep_fit_settings = true;
  if (options.adjust) options.adjust(o.fit);
  const calibration::Plan* plan = out.run->plan ? &*out.run->plan : nullptr;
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
    db.save_result(run_id, "budget", budget_document(plan, catalogue, *out.calibration).dump());
  }
  out.turn_on = turn_on_section(out.run->data, *out.calibration, plan);
  if (!out.turn_on.is_null()) db.save_result(run_id, "turn_on_repeatability", out.turn_on.dump());
  return out;
}

}  // namespace accelcal::analysis
