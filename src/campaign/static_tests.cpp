// A stored run's static test as its plan names it: its readings, its station's clock and its
// late readings, through the analysis of the record.
#include <cmath>
#include <numbers>

#include "accelcal/analysis/static_tests.hpp"
#include "accelcal/analysis/static_tests_json.hpp"
#include "accelcal/campaign/static_tests_json.hpp"
#include "accelcal/station/station_file.hpp"

namespace accelcal::campaign {

using analysis::BiasStabilityResult;
using analysis::RecordClock;
using analysis::RecordSeries;
using analysis::ThresholdResult;
using analysis::WarmUpResult;

namespace {

// How the run's reading times are read: from its station file, as the run stored it. A
// simulated station's readings are stamped by the host's clock unless its [simulator] date
// starts a station's clock for them. An imported run has no station file: its stamps are the
// file's times, at 50 Hz mains unless known.
RecordClock record_clock(const store::RunRecord& run) {
  if (run.station_text.empty()) return {};
  const station::StationFile station = station::parse_station_file(
      run.station_text, "the station file of run " + std::to_string(run.id));
  return {station.dmm.line_hz, station.clock_start_utc.empty() ? station.clock_scale : 1.0};
}

long late_events(const store::Store& db, long run_id) {
  long n = 0;
  for (const store::Event& e : db.events(run_id)) n += e.kind == "late";
  return n;
}

}  // namespace

std::vector<analysis::RecordReading> record_readings(const std::vector<store::Reading>& readings) {
  std::vector<analysis::RecordReading> out;
  out.reserve(readings.size());
  for (const store::Reading& r : readings)
    out.push_back({r.step, r.repeat, r.angle_deg, r.head_deg, r.output_V, r.time_utc, r.nplc});
  return out;
}

std::optional<StaticTestSection> static_test_section(const store::Store& db,
                                                     const store::RunRecord& run,
                                                     const calibration::Plan& plan) {
  using calibration::StaticTest;
  if (plan.test != StaticTest::warm_up && plan.test != StaticTest::bias_stability &&
      plan.test != StaticTest::threshold) {
    return std::nullopt;  // tumbles (an imported run's plan has no [sequence] at all)
  }
  const calibration::Sequence sequence = calibration::parse_sequence(run.plan_text, run.plan_file);
  const std::vector<analysis::RecordReading> readings = record_readings(db.readings(run.id));
  const double volts_per_g = plan.nominal_output_V;
  const RecordClock clock = record_clock(run);
  if (sequence.warm_up) {
    std::vector<WarmUpResult> runs;
    for (const RecordSeries& s : analysis::record_series(readings, sequence, volts_per_g, clock))
      runs.push_back(analysis::warm_up(s, *sequence.warm_up));
    return StaticTestSection{
        "warm_up",
        analysis::warm_up_json(run.unit, runs, late_events(db, run.id), *sequence.warm_up)};
  }
  if (sequence.bias_stability) {
    std::vector<BiasStabilityResult> runs;
    for (const RecordSeries& s : analysis::record_series(readings, sequence, volts_per_g, clock))
      runs.push_back(analysis::bias_stability(s, *sequence.bias_stability));
    return StaticTestSection{"bias_stability",
                             analysis::bias_stability_json(run.unit, runs, late_events(db, run.id),
                                                           *sequence.bias_stability)};
  }
  // The encoder's counting error, rectangular of half-width counting_error_arcsec.
  const double u_angle_rad =
      plan.encoder.counting_error_arcsec / 3600.0 * std::numbers::pi / 180.0 / std::sqrt(3.0);
  std::vector<ThresholdResult> runs;
  for (long r = 1; r <= sequence.runs; ++r) {
    runs.push_back(analysis::threshold(readings, r, *sequence.threshold, volts_per_g,
                                       plan.gravity.value_g(), u_angle_rad));
  }
  return StaticTestSection{"threshold",
                           analysis::threshold_json(run.unit, runs, *sequence.threshold)};
}

}  // namespace accelcal::campaign
