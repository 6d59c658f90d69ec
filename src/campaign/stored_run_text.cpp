#include "accelcal/campaign/stored_run_text.hpp"

#include <fmt/format.h>

#include "accelcal/campaign/stored_run_json.hpp"
#include "accelcal/io/table.hpp"
#include "accelcal/store/unit_names.hpp"

namespace accelcal::campaign {

Json run_list_json(const store::Store& db) {
  const auto runs = db.runs();
  const auto lookalikes = store::lookalike_units(runs);
  Json j = Json::array();
  for (const auto& r : runs) {
    Json record = run_record_json(db, r);
    record["possible_duplicate_of"] = store::other_spellings(lookalikes, r.unit);
    j.push_back(record);
  }
  return j;
}

void print_run_list(std::ostream& out, const store::Store& db) {
  const auto runs = db.runs();
  const auto lookalikes = store::lookalike_units(runs);
  io::Table t;
  t.column("run")
      .column("unit", io::Align::left)
      .column("status", io::Align::left)
      .column("readings")
      .column("started (UTC)", io::Align::left)
      .column("reason", io::Align::left);
  for (const auto& r : runs) {
    t.row({std::to_string(r.id), r.unit,
           std::string(store::to_string(r.status)) + (r.voided ? ", void" : ""),
           fmt::format("{}/{}", db.readings_count(r.id), r.planned_readings), r.started_utc,
           r.voided ? r.voided->reason : r.reason});
  }
  io::print_text(out, t);
  for (const auto& group : lookalikes) {
    out << fmt::format("possible duplicate: units {} differ only by case, width or white space\n",
                       store::describe(group));
  }
}

void print_stored_run(std::ostream& out, const store::Store& db, const store::RunRecord& r) {
  out << fmt::format(
      "run {}: unit {}, station '{}', plan {}\n  status {}{}\n  readings {}/{}, "
      "started {}{}\n",
      r.id, r.unit, r.station, r.plan_file, store::to_string(r.status),
      r.reason.empty() ? "" : " (" + r.reason + ")", db.readings_count(r.id), r.planned_readings,
      r.started_utc, r.ended_utc.empty() ? "" : ", ended " + r.ended_utc);
  if (r.voided) {
    out << fmt::format("  VOID since {} by {}: {}\n", r.voided->voided_utc, r.voided->user,
                       r.voided->reason);
  }
  for (const auto& e : db.events(r.id)) {
    out << fmt::format("  {}  {}: {}\n", e.time_utc, e.kind, e.message);
  }
}

}  // namespace accelcal::campaign
