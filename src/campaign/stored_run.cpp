#include "accelcal/campaign/stored_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <tuple>
#include <vector>

#include "accelcal/campaign/stored_run_json.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/core/text.hpp"
#include "accelcal/core/utc.hpp"
#include "accelcal/io/csv.hpp"
#include "accelcal/station/station_file.hpp"
#include "accelcal/stats/summary.hpp"
#include "accelcal/store/clock_check.hpp"

namespace accelcal::campaign {

namespace {

// A direction or mounting cell of an imported file, parsed by `parse`; `what` names what is
// expected in the message.
template <class Parse>
auto import_code(const io::CsvTable& t, const io::CsvRow& row, std::size_t column, Parse parse,
                 const char* what) {
  const std::string& cell = row.fields[column].text;
  const auto v = parse(cell);
  if (!v) throw Error("'" + cell + "' is not " + what, t.where(row, column));
  return *v;
}

}  // namespace

store::RunRecord existing_run(const store::Store& db, long run_id) {
  const auto run = db.run(run_id);
  if (!run) {
    throw Error("no run " + std::to_string(run_id) +
                    " in the database (its list of runs shows which there are)",
                SourceLocation{db.path(), 0, 0, "run"});
  }
  return *run;
}

io::TumbleData tumble_data_of_run(const store::Store& db, long run_id) {
  const store::RunRecord run = existing_run(db, run_id);
  const auto readings = db.readings(run_id);
  if (readings.empty()) {
    throw Error("run " + std::to_string(run_id) + " has no readings yet",
                SourceLocation{db.path(), 0, 0, "run"});
  }
  io::TumbleData d;
  d.file = fmt::format("{} (run {})", db.path(), run_id);
  d.form = io::TumbleForm::long_form;
  d.output_kind = units::OutputKind::voltage;
  d.output_unit = "V";
  // One tumble run per repeat; positions in order of first appearance.
  std::map<long, std::size_t> run_index;
  using Key = std::tuple<long, double, model::Direction, model::Mounting>;
  std::map<Key, std::vector<double>> values, temperatures;
  std::vector<Key> order;
  for (const auto& r : readings) {
    const Key k{r.repeat, r.angle_deg, r.direction, r.mounting};
    auto [it, inserted] = values.try_emplace(k);
    if (inserted) order.push_back(k);
    it->second.push_back(r.output_V);
    if (r.temperature_C) temperatures[k].push_back(*r.temperature_C);
  }
  for (const Key& k : order) {
    const auto& [repeat, angle, direction, mounting] = k;
    auto [it, inserted] = run_index.try_emplace(repeat, d.runs.size());
    if (inserted) {
      io::TumbleRun tr;
      tr.unit = run.unit;
      tr.run = repeat;
      tr.where = SourceLocation{d.file, 0, 0, "run " + std::to_string(repeat)};
      d.runs.push_back(tr);
    }
    const stats::Summary s = stats::summarize(values[k]);
    io::PositionReading p;
    p.angle_deg = angle;
    p.mean_output = s.mean;
    p.s_output = s.s;
    p.samples = s.n;
    if (!temperatures[k].empty()) p.temperature_C = stats::summarize(temperatures[k]).mean;
    p.direction = direction;
    p.mounting = mounting;
    p.where = d.runs[it->second].where;
    d.runs[it->second].positions.push_back(p);
  }
  return d;
}

StoredRun load_stored_run(const store::Store& db, long run_id,
                          const calibration::Catalogue& catalogue,
                          const std::string& override_plan) {
  StoredRun r{existing_run(db, run_id), tumble_data_of_run(db, run_id), std::nullopt, false, {}};
  if (!override_plan.empty()) {
    r.plan = calibration::read_plan(override_plan, catalogue);
    r.plan_overridden = true;
  } else if (!r.record.plan_text.empty()) {
    r.plan = calibration::parse_plan(r.record.plan_text, r.record.plan_file, catalogue);
  }
  if (r.plan && !r.record.station_text.empty()) {
    // The station's [site] gravity, for a plan that states none of its own.
    const station::StationFile station =
        station::parse_station_file(r.record.station_text, r.record.station);
    if (station.site_gravity) {
      r.gravity_note = calibration::apply_site_gravity(*r.plan, *station.site_gravity);
    }
  }
  return r;
}

void attach_plan(std::vector<store::ImportedRun>& runs, const std::string& plan_file,
                 const std::string& plan_text, const calibration::Catalogue& catalogue) {
  (void)calibration::parse_plan(plan_text, plan_file, catalogue);  // refused before it is stored
  for (auto& r : runs) {
    r.run.plan_file = plan_file;
    r.run.plan_text = plan_text;
  }
}

CheckedImport check_import(const ImportOptions& request, const calibration::Catalogue& catalogue) {
  CheckedImport out;
  out.file = request.file;
  const std::string bytes = file::read_text(request.file);
  out.sha256 = file::sha256_hex(bytes);
  io::CsvDialect dialect = request.dialect;
  const std::string text = accelcal::text::to_utf8(bytes, dialect.encoding, request.file);
  dialect.encoding.clear();  // the text is UTF-8 now
  std::istringstream in(text);
  const io::TumbleData checked = io::read_tumble_csv(in, request.file, dialect);
  out.notes = checked.notes;
  if (checked.form != io::TumbleForm::long_form ||
      checked.output_kind != units::OutputKind::voltage) {
    throw Error(
        "import takes the long form with voltage outputs (unit,run,angle_deg,output_V, "
        "...)",
        SourceLocation{request.file, 1, 1, ""});
  }
  out.runs = imported_runs(request.file, text, out.sha256, dialect, request.date_utc);
  if (!request.plan.empty()) {
    attach_plan(out.runs, request.plan, file::read_text(request.plan), catalogue);
  }
  return out;
}

std::vector<long> store_import(store::Store& db, const CheckedImport& checked, bool again) {
  if (!again) {
    for (const auto& r : db.runs()) {
      if (r.source_sha256 == checked.sha256) {
        throw Error(fmt::format("this file's content was imported before, as run {} (from {}, "
                                "{}): give --again to import it once more",
                                r.id, r.plan_file, r.started_utc),
                    SourceLocation{checked.file, 0, 0, ""});
      }
    }
  }
  const std::vector<long> ids = db.import_runs(checked.runs);
  // What the file's times say of the clock that stamped them, recorded as the station's are.
  for (std::size_t i = 0; i < ids.size(); ++i) {
    for (const auto& f : store::clock_findings(checked.runs[i].readings, store::utc_now()))
      db.add_event(ids[i], "clock_jump", f);
  }
  return ids;
}

CompleteTumbles complete_tumbles(const io::TumbleData& data) {
  std::map<std::string, std::size_t> fullest;  // positions of each unit's fullest run
  for (const auto& r : data.runs) {
    fullest[r.unit] = std::max(fullest[r.unit], r.positions.size());
  }
  CompleteTumbles out;
  out.data = data;
  out.data.runs.clear();
  for (const auto& r : data.runs) {
    if (r.positions.size() == fullest[r.unit]) {
      out.data.runs.push_back(r);
    } else {
      out.left_out.push_back(fmt::format("unit {} run {}: {} of {} positions", r.unit, r.run,
                                         r.positions.size(), fullest[r.unit]));
    }
  }
  // One run of a unit is complete only if another shows what complete is, or it has four
  // positions (a four-point tumble): a lone run part-way is not a tumble yet.
  std::vector<io::TumbleRun> kept;
  for (const auto& r : out.data.runs) {
    const auto runs_of_unit =
        std::count_if(data.runs.begin(), data.runs.end(),
                      [&](const io::TumbleRun& x) { return x.unit == r.unit; });
    if (runs_of_unit > 1 || r.positions.size() >= 4) {
      kept.push_back(r);
    } else {
      out.left_out.push_back(fmt::format("unit {} run {}: {} position(s), the only run so far",
                                         r.unit, r.run, r.positions.size()));
    }
  }
  out.data.runs = std::move(kept);
  if (out.data.runs.empty()) {
    throw Error("no complete tumble yet in " + data.file + " (" +
                    (out.left_out.empty() ? std::string("no readings") : out.left_out.front()) +
                    ")",
                SourceLocation{data.file, 0, 0, ""});
  }
  return out;
}

const calibration::Plan& plan_of(const StoredRun& run, const std::string& db_path) {
  if (!run.plan) {
    throw Error("run " + std::to_string(run.record.id) +
                    " has no plan stored with it (it was imported from " + run.record.plan_file +
                    "): give the plan it was measured under",
                SourceLocation{db_path, 0, 0, "run"});
  }
  return *run.plan;
}

// A long-form CSV becomes one database run per unit of the file (its runs the run's repeats),
// marked complete: the readings as they were, one row per sample, with their temperature when
// the file has one. All of the file's runs are stored in one transaction, or none.
std::vector<store::ImportedRun> imported_runs(const std::string& file, const std::string& text,
                                              const std::string& sha256,
                                              const io::CsvDialect& dialect,
                                              const std::string& date_utc) {
  std::istringstream in(text);
  // The dialect the tumble reader checked the file with: a decimal comma is read as one here
  // too (std::stod would stop at it, and 0,6 V would be stored as 0).
  const io::CsvTable t = io::read_csv(in, file, dialect);
  auto column = [&](const std::string& name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < t.header.fields.size(); ++i) {
      if (t.header.fields[i].text == name) return i;
    }
    return std::nullopt;
  };
  auto required = [&](const std::string& name) {
    const auto c = column(name);
    if (!c) {
      throw Error("import takes the long form with a column named " + name,
                  SourceLocation{file, t.header.line, 1, name});
    }
    return *c;
  };
  std::optional<std::size_t> c_out;
  double scale = 1.0;
  for (const auto& [name, s] :
       {std::pair{"output_V", 1.0}, std::pair{"output_mV", 1e-3}, std::pair{"output_uV", 1e-6}}) {
    if (auto c = column(name)) {
      c_out = c;
      scale = s;
    }
  }
  if (!c_out) {
    throw Error(
        "import takes the long form with voltage outputs (output_V, output_mV or output_uV)",
        SourceLocation{file, t.header.line, 1, ""});
  }
  const auto c_unit = required("unit"), c_run = required("run"), c_angle = required("angle_deg");
  const auto c_dir = column("direction"), c_mount = column("mounting");
  const auto c_temp = column("temperature_C");
  const auto c_time = column("time_utc");
  std::map<std::string, std::vector<store::Reading>> readings_of;
  std::vector<std::string> unit_order;
  for (const auto& row : t.rows) {
    const std::string unit = io::parse_unit_name(t, row, c_unit);
    auto [it, inserted] = readings_of.try_emplace(unit);
    if (inserted) unit_order.push_back(unit);
    store::Reading r;
    r.repeat = static_cast<long>(io::parse_number(t, row, c_run));
    r.angle_deg = io::parse_number(t, row, c_angle);
    if (c_dir)
      r.direction =
          import_code(t, row, *c_dir, model::parse_direction, "a direction: forward or reverse");
    if (c_mount)
      r.mounting = import_code(t, row, *c_mount, model::parse_mounting, "a mounting: oa or pa");
    r.output_V = io::parse_number(t, row, *c_out) * scale;
    if (c_temp && !row.fields[*c_temp].text.empty()) {
      r.temperature_C = io::parse_number(t, row, *c_temp);
    }
    r.time_utc = date_utc;
    if (c_time && !row.fields[*c_time].text.empty()) {
      const std::string& cell = row.fields[*c_time].text;
      const auto instant = utc::parse(cell);
      if (!instant) {
        throw Error("time_utc '" + cell +
                        "' is not a time in UTC: write it as ISO 8601, 2026-03-01T09:00:00Z "
                        "(or with its offset, +08:00), or a date, 2026-03-01; " +
                        std::string(utc::kRangeText),
                    t.where(row, *c_time));
      }
      r.time_utc = utc::format(*instant);
    }
    it->second.push_back(r);
  }
  std::vector<store::ImportedRun> out;
  for (const std::string& unit : unit_order) {
    store::ImportedRun imported;
    std::vector<store::Reading>& entry = readings_of[unit];
    // Steps in order of first appearance of each position; samples numbered within.
    std::map<std::tuple<long, double, model::Direction, model::Mounting>, long> step_of;
    std::map<long, long> samples;
    for (auto& r : entry) {
      auto [at, added] = step_of.try_emplace({r.repeat, r.angle_deg, r.direction, r.mounting},
                                             static_cast<long>(step_of.size()));
      r.step = at->second;
      r.sample = samples[r.step]++;
    }
    // Readings stored in step order, as a run writes them.
    std::stable_sort(
        entry.begin(), entry.end(),
        [](const store::Reading& x, const store::Reading& y) { return x.step < y.step; });
    imported.run.unit = text::printable(unit);
    imported.run.station = "(imported)";
    imported.run.plan_file = file;
    imported.run.planned_readings = static_cast<long>(entry.size());
    imported.run.status = store::RunStatus::complete;
    imported.run.source_sha256 = sha256;
    imported.readings = std::move(entry);
    out.push_back(std::move(imported));
  }
  return out;
}

Json run_record_json(const store::Store& db, const store::RunRecord& r) {
  return Json{{"id", r.id},
              {"unit", r.unit},
              {"station", r.station},
              {"plan_file", r.plan_file},
              {"status", store::to_string(r.status)},
              {"reason", r.reason},
              {"readings", db.readings_count(r.id)},
              {"planned_readings", r.planned_readings},
              {"started_utc", r.started_utc},
              {"ended_utc", r.ended_utc},
              {"accelcal_version", r.accelcal_version},
              {"void", r.voided ? Json{{"utc", r.voided->voided_utc},
                                       {"user", r.voided->user},
                                       {"reason", r.voided->reason}}
                                : Json(nullptr)}};
}

Json stored_run_json(const store::Store& db, const store::RunRecord& r) {
  Json j = run_record_json(db, r);
  Json events = Json::array();
  for (const auto& e : db.events(r.id)) {
    events.push_back(Json{{"time_utc", e.time_utc}, {"kind", e.kind}, {"message", e.message}});
  }
  j["events"] = std::move(events);
  if (const auto fit = db.result(r.id, "fit")) j["fit"] = Json::parse(*fit);
  if (const auto budget = db.result(r.id, "budget")) j["budget"] = Json::parse(*budget);
  return j;
}

// What a stored run is and rode through: its station, instruments, faults retried, moves
// commanded again.
namespace {

// What the run's events and its readings' times say of the station's clock (store::
// clock_findings), each once: an event the sequencer recorded, then what the times show that
// no event says (an imported run has no events).
Json clock_of(const store::Store& db, long run_id, const std::vector<store::Event>& events) {
  std::vector<std::string> said;
  for (const auto& e : events) {
    if (e.kind == "clock_jump") said.push_back(e.message);
  }
  for (const auto& f : store::clock_findings(db.readings(run_id), store::utc_now())) {
    const bool known = std::any_of(said.begin(), said.end(),
                                   [&](const std::string& m) { return m.rfind(f, 0) == 0; });
    if (!known) said.push_back(f);
  }
  return said;
}

}  // namespace

Json stored_identification(const store::Store& db, const store::RunRecord& run) {
  Json instruments = Json::array();
  for (const auto& [role, identity] : db.instruments(run.id))
    instruments.push_back(Json{{"role", role}, {"identity", identity}});
  Json faults{{"retry", 0}, {"position", 0}};
  const std::vector<store::Event> events = db.events(run.id);
  for (const auto& e : events) {
    if (faults.contains(e.kind)) faults[e.kind] = faults[e.kind].get<int>() + 1;
  }
  return Json{{"station", run.station},
              {"plan", run.plan_file},
              {"run_id", run.id},
              {"status", store::to_string(run.status)},
              {"started_utc", run.started_utc},
              {"ended_utc", run.ended_utc},
              {"run_accelcal_version", run.accelcal_version},
              {"instruments", std::move(instruments)},
              {"faults_ridden_through", std::move(faults)},
              {"clock", clock_of(db, run.id, events)}};
}

std::string run_csv(const store::Store& db, long run_id) {
  const store::RunRecord run = existing_run(db, run_id);
  const auto readings = db.readings(run_id);
  bool temperature = !readings.empty();
  for (const auto& r : readings) temperature = temperature && r.temperature_C.has_value();
  std::string out = "unit,run,angle_deg,direction,mounting,output_V";
  out += temperature ? ",temperature_C\n" : "\n";
  // A unit name with a comma or a quote is quoted (RFC 4180).
  std::string unit = run.unit;
  if (unit.find_first_of(",\"") != std::string::npos) {
    std::string q = "\"";
    for (char c : unit) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    unit = q + "\"";
  }
  for (const auto& r : readings) {
    out += fmt::format("{},{},{},{},{},{}", unit, r.repeat, r.angle_deg, model::code(r.direction),
                       model::code(r.mounting), format_number(r.output_V));
    out += temperature ? "," + format_number(*r.temperature_C) + "\n" : "\n";
  }
  return out;
}

}  // namespace accelcal::campaign
