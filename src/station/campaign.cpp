#include "accelcal/station/campaign.hpp"

#include <fmt/format.h>

#include <chrono>
#include <utility>

#include "accelcal/core/file.hpp"
#include "accelcal/core/utc.hpp"
#include "accelcal/instruments/instrument_error.hpp"
#include "accelcal/station/plan_check.hpp"
#include "accelcal/station/station_links.hpp"

namespace accelcal::station {

namespace {

// The stored run to resume, leased to this process.
store::RunRecord resumable(store::Store& db, long id) {
  const auto stored = db.run(id);
  if (!stored) {
    throw Error("no run " + std::to_string(id) + " to resume in " + db.path(),
                SourceLocation{db.path(), 0, 0, "run"});
  }
  if (stored->status == store::RunStatus::complete) {
    throw Error("run " + std::to_string(id) + " is complete: nothing to resume",
                SourceLocation{db.path(), 0, 0, "run"});
  }
  // One process drives a run: a second resume while the first is alive is refused here.
  db.acquire_lease("run:" + std::to_string(stored->id), stored->id);
  return *stored;
}

// A resumed run continues on the station file it started with: another one only when asked
// for, and then it is an event of the run.
void check_station_file(store::Store& db, const Campaign& c, const CampaignOptions& r) {
  if (!r.resume || r.station_path.empty() || c.station.text == c.run.station_text) return;
  if (!r.station_changed) {
    throw StationChangedError(
        fmt::format("this is not the station file run {} started with", c.run.id),
        SourceLocation{r.station_path, 0, 0, ""});
  }
  db.add_event(
      c.run.id, "station",
      "resumed with another station file, " + r.station_path + " ('" + c.station.title + "')");
}

}  // namespace

Campaign open_campaign(store::Store& db, const CampaignOptions& r) {
  if (db.read_only()) {
    throw Error("the database is read-only: a run writes every reading to it",
                SourceLocation{db.path(), 0, 0, ""});
  }
  Campaign c;
  c.resumed = r.resume.has_value();
  if (r.resume) {
    c.run = resumable(db, *r.resume);
  } else {
    c.run.plan_file = r.plan_path;
    c.run.plan_text = file::read_text(r.plan_path);
  }
  // The plan is always the one the run started with; the station file may be given anew on a
  // resume (an instrument's address may have changed), else the stored one is used.
  c.sequence = calibration::parse_sequence(c.run.plan_text, c.run.plan_file);
  c.station = !r.station_path.empty()
                  ? read_station_file(r.station_path)
                  : parse_station_file(c.run.station_text, "(stored station file)");
  check_station_file(db, c, r);
  const std::vector<std::string> departures =
      dmm_departures(c.station, c.run.plan_text, c.run.plan_file);
  // One run at a time on a station: its instruments are leased before anything is sent.
  const std::string station_lease = "station:" + station_key(c.station);
  db.acquire_lease(station_lease, c.run.id);
  if (!r.resume) {
    c.run.unit = c.sequence.unit;
    c.run.station = c.station.title;
    c.run.station_text = c.station.text;
    c.run.planned_readings =
        static_cast<long>(calibration::expand(c.sequence).size()) * c.sequence.samples;
    c.run.id = db.create_run(c.run);
    db.acquire_lease("run:" + std::to_string(c.run.id), c.run.id);
    db.acquire_lease(station_lease, c.run.id);
  }
  for (const auto& w : departures) db.add_event(c.run.id, "warning", w);
  c.warnings = departures;
  return c;
}

namespace {

// The seconds of a simulated station's clock since now: the host's steady clock at the time
// scale, or its own clock where that moves by commands.
std::function<double()> station_seconds(const StationFile& station,
                                        instruments::SimulatedClock* clock) {
  if (clock != nullptr) return [clock, from = clock->now_s()] { return clock->now_s() - from; };
  return [t0 = std::chrono::steady_clock::now(), scale = station.clock_scale] {
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - t0;
    return elapsed.count() * scale;
  };
}

std::string stamp(utc::Instant start, double elapsed_s) {
  return utc::format(start + std::chrono::duration_cast<std::chrono::system_clock::duration>(
                                 std::chrono::duration<double>(elapsed_s)));
}

// The readings' stamps on a simulated station: its [simulator] date plus the station's time
// since this start; without a date, a clock that moves by commands stamps from the host's time
// now at the host's pace (its seconds over time_scale, which the analysis scales back), so that
// a record's times are the station's and not the host's delays between its commands.
std::function<std::string()> station_clock(const StationFile& station,
                                           instruments::SimulatedClock* clock) {
  const std::function<double()> seconds = station_seconds(station, clock);
  if (station.clock_start_utc.empty()) {
    return [seconds, start = std::chrono::system_clock::now(), scale = station.clock_scale] {
      return stamp(start, seconds() / scale);
    };
  }
  const auto start = utc::parse(station.clock_start_utc);
  if (!start) {
    throw Error("the station's clock start '" + station.clock_start_utc + "' is not a date",
                SourceLocation{station.file, 0, 0, "simulator.date"});
  }
  return [seconds, start = *start] { return stamp(start, seconds()); };
}

}  // namespace

RunResult drive_campaign(store::Store& db, const Campaign& c, SequencerHooks hooks) {
  const long run_id = c.run.id;
  StationLinks links(
      c.station, c.sequence.samples,
      [&db, run_id](const std::string& client, const instruments::InstrumentError& e) {
        db.add_event(run_id, "retry",
                     client + ": " + e.what() + "; the link is reopened and the command repeated");
      });
  const auto id = links.dmm().identify();
  db.record_instrument(
      run_id, "dmm", fmt::format("{},{},{},{}", id.manufacturer, id.model, id.serial, id.firmware));
  db.add_event(run_id, "instrument",
               fmt::format("DMM {} {} serial {} firmware {}", id.manufacturer, id.model, id.serial,
                           id.firmware));
  db.add_event(run_id, "instrument",
               fmt::format("DMM set up for DC volts, {:g} V range, {:g} NPLC ({})",
                           c.station.dmm.range_V, c.station.dmm.nplc, c.station.file));
  if (!hooks.heartbeat) hooks.heartbeat = [&db] { db.renew_leases(); };
  instruments::SimulatedClock* clock = links.environment().clock;
  if (!hooks.clock && !c.station.clock_start_utc.empty()) {
    hooks.clock = station_clock(c.station, clock);
    db.add_event(run_id, "clock",
                 "readings stamped by the simulated station's clock, from " +
                     c.station.clock_start_utc + " ([simulator] date of " + c.station.file + ")");
  } else if (!hooks.clock && clock != nullptr) {
    hooks.clock = station_clock(c.station, clock);
    db.add_event(run_id, "clock",
                 fmt::format("readings stamped by the simulated station's clock, which moves by "
                             "the run's commands, from this computer's time at this start at "
                             "1/{:g} of its pace ([simulator] clock of {})",
                             c.station.clock_scale, c.station.file));
  }
  return run_sequence(db, run_id, links.dmm(), links.head(), c.sequence, c.station, hooks,
                      links.environment());
}

RunResult drive_campaign_to_stop(store::Store& db, const Campaign& c, SequencerHooks hooks) {
  try {
    return drive_campaign(db, c, std::move(hooks));
  } catch (const Error& e) {
    // The store's errors name the database.
    const bool database = e.where() && e.where()->file == db.path();
    if (dynamic_cast<const instruments::InstrumentError*>(&e) == nullptr && !database) throw;
    RunResult stopped;
    stopped.status = store::RunStatus::interrupted;
    stopped.reason = e.what();
    try {
      db.add_event(c.run.id, "fault", e.what());
      db.set_status(c.run.id, store::RunStatus::interrupted, e.what());
    } catch (const Error&) {
      // Not recorded: the run reads as interrupted anyway once its lease goes stale.
    }
    return stopped;
  }
}

}  // namespace accelcal::station
