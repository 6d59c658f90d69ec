#include "accelcal/campaign/last_calibration.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/stats/comparison.hpp"

namespace accelcal::campaign {

namespace {

// The latest complete run of the same unit stored before `run` (a smaller id), if any.
std::optional<store::RunRecord> previous_run(const store::Store& db, const store::RunRecord& run) {
  std::optional<store::RunRecord> best;
  for (const auto& r : db.runs()) {
    if (r.id >= run.id || r.unit != run.unit || r.status != store::RunStatus::complete ||
        r.voided) {
      continue;
    }
    if (!best || r.id > best->id) best = r;
  }
  return best;
}

const analysis::QuantitySummary* k1_at(const analysis::FitResult& report, const std::string& unit,
                                       const std::optional<double>& temperature_C,
                                       double tolerance_C) {
  for (const auto& q : report.summaries) {
    if (q.coefficient != model::Coefficient::k1 || q.unit != unit || q.summary.n == 0) continue;
    const bool same =
        temperature_C.has_value() == q.temperature_C.has_value() &&
        (!temperature_C || std::abs(*temperature_C - *q.temperature_C) <= tolerance_C);
    if (same) return &q;
  }
  return nullptr;
}

std::optional<double> expanded_of(const analysis::QuantitySummary& q) {
  if (!q.mean) return std::nullopt;
  return q.mean->expanded_uncertainty;
}

CalibrationComparison compare(const analysis::QuantitySummary& now,
                              const analysis::QuantitySummary& before,
                              const store::RunRecord& previous) {
  CalibrationComparison c;
  c.unit = now.unit;
  c.temperature_C = now.temperature_C;
  c.previous_run = previous.id;
  c.previous_started_utc = previous.started_utc;
  c.k1_mA_per_g = now.summary.mean;
  c.previous_k1_mA_per_g = before.summary.mean;
  c.expanded_uncertainty = expanded_of(now);
  c.previous_expanded_uncertainty = expanded_of(before);
  c.relative_change = (c.k1_mA_per_g - c.previous_k1_mA_per_g) / c.previous_k1_mA_per_g;
  if (c.expanded_uncertainty && c.previous_expanded_uncertainty &&
      (*c.expanded_uncertainty > 0.0 || *c.previous_expanded_uncertainty > 0.0)) {
    c.normalised_error =
        stats::normalised_error(c.k1_mA_per_g, *c.expanded_uncertainty, c.previous_k1_mA_per_g,
                                *c.previous_expanded_uncertainty);
    c.consistent = std::abs(*c.normalised_error) <= 1.0;
  } else {
    c.consistent = std::abs(c.relative_change) <= kGrossChange;
  }
  return c;
}

}  // namespace

std::vector<CalibrationComparison> compare_with_last_calibration(
    const store::Store& db, const StoredRun& run, const analysis::CalibrationResult& now,
    const calibration::Catalogue& catalogue) {
  const auto previous = previous_run(db, run.record);
  if (!previous) return {};
  std::optional<analysis::CalibrationResult> before;
  try {
    const StoredRun p = load_stored_run(db, previous->id, catalogue);
    analysis::AnalysisOptions o;
    o.fit = now.settings;
    o.fit.plan = nullptr;
    o.keep_fit_settings = !p.plan;  // an import: this run's R, theta0, g and mounting
    before = analyse(p.data, p.plan ? &*p.plan : nullptr, o);
  } catch (const Error&) {
    return {};  // a previous run that no longer reads is no basis for a comparison
  }
  std::vector<CalibrationComparison> out;
  for (const auto& q : now.fit.summaries) {
    if (q.coefficient != model::Coefficient::k1 || q.summary.n == 0) continue;
    const analysis::QuantitySummary* b =
        k1_at(before->fit, q.unit, q.temperature_C, now.settings.set_point_tolerance_C);
    if (b != nullptr && b->summary.mean != 0.0) out.push_back(compare(q, *b, *previous));
  }
  return out;
}

void add_last_calibration_warnings(const std::vector<CalibrationComparison>& comparisons,
                                   analysis::FitResult& report) {
  for (const auto& c : comparisons) {
    if (c.consistent) continue;
    const std::string at =
        c.temperature_C ? fmt::format(" at {:.1f} °C", *c.temperature_C) : std::string();
    const std::string test =
        c.normalised_error
            ? fmt::format(
                  "E_n = {:.2g} with U = {:.2g} and {:.2g} mA/g, more than the two "
                  "calibrations' uncertainties allow",
                  *c.normalised_error, *c.expanded_uncertainty, *c.previous_expanded_uncertainty)
            : fmt::format("more than {:g} % ({} to test it by)", 100.0 * kGrossChange,
                          c.expanded_uncertainty || c.previous_expanded_uncertainty
                              ? "one of the two has no uncertainty"
                              : "neither has an uncertainty");
    report.warnings.push_back(fmt::format(
        "unit {}{}: K1 = {:.7g} mA/g, where its last calibration (run {}, {}) gave {:.7g} mA/g: "
        "a change of {:.4g} ppm, {}; check the output columns' unit, the sampling resistor and "
        "the unit itself",
        c.unit, at, c.k1_mA_per_g, c.previous_run, c.previous_started_utc, c.previous_k1_mA_per_g,
        1e6 * c.relative_change, test));
  }
}

namespace {

// A warm-up, bias stability or threshold run has no tumble to fit: say what it is and where its
// result is, rather than which angle its "tumble" lacks.
void refuse_static_test(const StoredRun& run, const std::string& db_path) {
  if (!run.plan) return;
  const char* table = run.plan->test == calibration::StaticTest::warm_up          ? "warm_up"
                      : run.plan->test == calibration::StaticTest::bias_stability ? "bias_stability"
                      : run.plan->test == calibration::StaticTest::threshold      ? "threshold"
                                                                                  : nullptr;
  if (table == nullptr) return;
  throw Error(fmt::format("run {} is a [{}] test, not tumbles to fit: its result is the run's "
                          "\"{}\" (accelcal report --run {} --db {}, or db show {} --json)",
                          run.record.id, table, table, run.record.id, db_path, run.record.id),
              SourceLocation{db_path, 0, 0, "run " + std::to_string(run.record.id)});
}

}  // namespace

analysis::CalibrationResult analyse_stored_run(const store::Store& db, const StoredRun& run,
                                               const calibration::Plan* plan,
                                               const analysis::AnalysisOptions& options,
                                               const calibration::Catalogue& catalogue) {
  refuse_static_test(run, db.path());
  analysis::CalibrationResult a = analyse(run.data, plan, options);
  if (!run.gravity_note.empty()) a.fit.warnings.push_back(run.gravity_note);
  add_last_calibration_warnings(compare_with_last_calibration(db, run, a, catalogue), a.fit);
  return a;
}

}  // namespace accelcal::campaign
