// The end of a run as `accelcal run` shows it (stored_report_json.hpp).
#include <fmt/format.h>

#include "accelcal/analysis/fit_text.hpp"
#include "accelcal/analysis/static_tests_json.hpp"
#include "accelcal/campaign/stored_report_json.hpp"

namespace accelcal::campaign {

Json finished_run_json(long run_id, const FinishedRun& done) {
  Json out{{"run_id", run_id}, {"status", "complete"}};
  if (done.static_test) {
    out[done.static_test->key] = done.static_test->document;
  } else {
    out["fit"] = done.fit;
    if (!done.turn_on.is_null()) out["turn_on_repeatability"] = done.turn_on;
  }
  return out;
}

void print_finished_run(std::ostream& out, long run_id, const FinishedRun& done) {
  out << "\nResults of run " << run_id << " (unit " << done.run->record.unit << "):\n";
  if (done.static_test) {
    analysis::print_static_test(out, done.static_test->key, done.static_test->document);
    return;
  }
  const analysis::FitResult& fit = done.calibration->fit;
  analysis::print_fit_table(out, fit, done.plan().mounting);
  analysis::print_uncertainty_table(out, fit);
  out << "\nRepeatability (Type A, s with divisor n − 1):\n";
  analysis::print_summary_table(out, fit);
  if (!done.turn_on.is_null()) analysis::print_turn_on(out, done.turn_on);
}

StoppedRun stopped_run(const store::Store& db, const store::RunRecord& run, store::RunStatus status,
                       const std::string& reason) {
  StoppedRun r;
  r.run_id = run.id;
  r.status = status;
  r.reason = reason;
  try {
    r.readings = db.readings_count(run.id);
  } catch (const Error&) {
    // The database cannot be reached: the count is unknown, the resume advice still holds.
  }
  r.planned_readings = run.planned_readings;
  r.resume = fmt::format("accelcal run --resume {} --db {}", run.id, db.path());
  return r;
}

Json stopped_run_json(const StoppedRun& r) {
  return Json{{"run_id", r.run_id},
              {"status", store::to_string(r.status)},
              {"reason", r.reason},
              {"readings", r.readings ? Json(*r.readings) : Json(nullptr)},
              {"planned_readings", r.planned_readings},
              {"resume", r.resume}};
}

void print_stopped_run(std::ostream& out, const StoppedRun& r) {
  out << fmt::format(
      "accelcal: run {} interrupted after {} of {} readings: {}\n  resume with: {}\n", r.run_id,
      r.readings ? std::to_string(*r.readings) : std::string("(not known: no database)"),
      r.planned_readings, r.reason, r.resume);
}

}  // namespace accelcal::campaign
