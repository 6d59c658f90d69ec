// The end of a complete run as `accelcal run` shows it (stored_report_json.hpp).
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

}  // namespace accelcal::campaign
