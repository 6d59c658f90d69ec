#include "accelcal/live/run_view_json.hpp"

#include "accelcal/live/eta.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

#include "accelcal/calibration/plan.hpp"
#include "accelcal/calibration/sequence.hpp"
#include "accelcal/campaign/stored_report_json.hpp"
#include "accelcal/certificate/issue_json.hpp"
#include "accelcal/core/error.hpp"

namespace accelcal::live {

namespace {

using calibration::Step;

Json nullable(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

double seconds_between(utc::Instant a, utc::Instant b) {
  return std::chrono::duration<double>(b - a).count();
}

std::optional<utc::Instant> instant(const std::string& text) {
  return utc::parse(text);
}

// The plan's sequence as the sequencer takes it; empty for a run without a plan that reads (an
// import).
std::optional<calibration::Sequence> sequence_of(const store::RunRecord& r) {
  if (r.plan_text.empty()) return std::nullopt;
  try {
    return calibration::parse_sequence(r.plan_text, r.plan_file);
  } catch (const Error&) {
    return std::nullopt;
  }
}

std::string plan_title(const store::RunRecord& r, const calibration::Catalogue& catalogue) {
  if (r.plan_text.empty()) return "";
  try {
    return calibration::parse_plan(r.plan_text, r.plan_file, catalogue).title;
  } catch (const Error&) {
    return "";
  }
}

Json step_json(const Step& s, model::Mounting mounting) {
  return {{"step", s.index + 1},
          {"run", s.repeat},
          {"angle_deg", s.angle_deg},
          {"direction", std::string(model::code(s.direction))},
          {"mounting", std::string(model::code(mounting))},
          {"set_point_C", nullable(s.set_C)}};
}

Json reading_json(const store::Reading& r) {
  return {{"step", r.step + 1},       {"run", r.repeat},
          {"angle_deg", r.angle_deg}, {"sample", r.sample + 1},
          {"output_V", r.output_V},   {"temperature_C", nullable(r.temperature_C)},
          {"time_utc", r.time_utc}};
}

Json events_json(const std::vector<store::Event>& events) {
  Json out = Json::array();
  for (const auto& e : events) {
    out.push_back({{"time_utc", e.time_utc}, {"kind", e.kind}, {"message", e.message}});
  }
  return out;
}

// A fault is what stopped or troubled the run; the others are its log.
long faults_in(const std::vector<store::Event>& events) {
  return std::count_if(events.begin(), events.end(), [](const store::Event& e) {
    return e.kind == "fault" || e.kind == "retry" || e.kind == "position" || e.kind == "storage";
  });
}

Json record_json(const store::Store& db, const store::RunRecord& r) {
  return {{"id", r.id},
          {"unit", r.unit},
          {"status", store::to_string(r.status)},
          {"reason", r.reason},
          {"station", r.station},
          {"plan_file", r.plan_file},
          {"readings", db.readings_count(r.id)},
          {"planned_readings", r.planned_readings},
          {"started_utc", r.started_utc},
          {"ended_utc", r.ended_utc}};
}

Json progress_json(const store::Store& db, const store::RunRecord& r,
                   const std::vector<store::Event>& events, const RunViewOptions& options) {
  const std::optional<calibration::Sequence> sequence = sequence_of(r);
  const std::vector<Step> steps = sequence ? calibration::expand(*sequence) : std::vector<Step>{};
  const long done = db.next_step(r.id);
  const utc::Instant now = options.now.value_or(std::chrono::system_clock::now());
  Json p;
  p["steps_done"] = done;
  p["steps_planned"] = steps.empty() ? Json(nullptr) : Json(static_cast<long>(steps.size()));
  const bool going = r.status == store::RunStatus::running;
  p["current"] = going && done < static_cast<long>(steps.size())
                     ? step_json(steps[static_cast<std::size_t>(done)], sequence->mounting)
                     : Json(nullptr);
  const auto started = instant(r.started_utc);
  const auto ended = instant(r.ended_utc);
  p["elapsed_s"] =
      started ? Json(seconds_between(*started, going ? now : ended.value_or(now))) : Json(nullptr);
  p["eta_s"] = nullptr;
  if (going && started && !steps.empty()) {
    p["eta_s"] =
        nullable(remaining_s(steps, done, pace_start(*started, events), soaks_of(events), now));
  }
  return p;
}

Json chamber_json(const store::Store& db, const store::RunRecord& r) {
  const auto stored = db.result(r.id, "chamber");
  if (!stored) return nullptr;
  Json c = Json::parse(*stored, nullptr, false);
  return c.is_discarded() ? Json(nullptr) : c;
}

}  // namespace

Json run_list_json(const store::Store& db) {
  Json out = Json::array();
  for (const auto& r : db.runs()) out.push_back(record_json(db, r));
  return out;
}

std::optional<Json> run_state_json(const store::Store& db, long run_id,
                                   const calibration::Catalogue& catalogue,
                                   const RunViewOptions& options) {
  const std::optional<store::RunRecord> r = db.run(run_id);
  if (!r) return std::nullopt;
  const std::vector<store::Event> events = db.events(run_id);
  Json j = record_json(db, *r);
  j["title"] = plan_title(*r, catalogue);
  j["progress"] = progress_json(db, *r, events, options);
  j["chamber"] = chamber_json(db, *r);
  const std::vector<store::Reading> readings = db.readings(run_id);
  Json last = Json::array();
  const std::size_t from =
      readings.size() > options.last_readings ? readings.size() - options.last_readings : 0;
  for (std::size_t i = from; i < readings.size(); ++i) last.push_back(reading_json(readings[i]));
  j["last_readings"] = last;
  j["faults"] = faults_in(events);
  j["events"] = events_json(events);
  Json instruments = Json::array();
  for (const auto& [role, identity] : db.instruments(run_id)) {
    instruments.push_back({{"role", role}, {"identity", identity}});
  }
  j["instruments"] = instruments;
  return j;
}

Json run_results_json(const store::Store& db, const store::RunRecord& record,
                      const calibration::Catalogue& catalogue) {
  const bool complete = record.status == store::RunStatus::complete;
  try {
    campaign::StoredFitOptions options;
    options.partial = !complete;
    campaign::StoredFit fit = campaign::stored_fit(db, record.id, catalogue, options);
    return {{"preliminary", !complete},
            {"left_out", fit.left_out},
            {"usable", fit.usable},
            {"fit", std::move(fit.document)}};
  } catch (const Error& e) {
    return {{"preliminary", !complete}, {"error", e.what()}};
  }
}

}  // namespace accelcal::live
