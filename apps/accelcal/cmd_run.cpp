// `accelcal run`: a test plan on a station, every reading committed as it is taken; resumable.
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <vector>

#include "accelcal/analysis/calibration.hpp"
#include "accelcal/analysis/stored_run.hpp"
#include "accelcal/calibration/plan.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/instruments/positioner.hpp"
#include "accelcal/instruments/sensors.hpp"
#include "accelcal/instruments/voltmeter.hpp"
#include "accelcal/station/sequencer.hpp"
#include "accelcal/station/station_file.hpp"
#include "accelcal/station/station_links.hpp"
#include "accelcal/store/store.hpp"
#include "commands.hpp"
#include "fit_output.hpp"

namespace accelcal::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_interrupt(int) {
  g_stop = true;
}

struct RunArgs {
  std::string plan;
  std::string station;
  std::string db = "accelcal.db";
  std::optional<long> resume;
  std::string catalogue;
  bool json = false;
  bool station_changed = false;
};

std::string clock_text(double s) {
  const long t = static_cast<long>(s + 0.5);
  return fmt::format("{}:{:02d}:{:02d}", t / 3600, (t / 60) % 60, t % 60);
}

using Json = analysis::Json;

// The analysis at the end of a complete run, under its stored plan: the fit with the
// instruments' uncertainty and, for four-point runs, the budget, both stored with the run.
int analyse(store::Store& db, long run_id, const RunArgs& a) {
  const calibration::Catalogue catalogue(catalogue_directory(a.catalogue));
  const analysis::StoredRun run = analysis::load_stored_run(db, run_id, catalogue);
  const calibration::Plan& plan = analysis::plan_of(run, db.path());
  const analysis::CalibrationAnalysis result = analysis::analyse(run.data, &plan, {});
  const Json fit = analysis::fit_document(run.data, result);
  db.save_result(run_id, "fit", fit.dump());
  if (result.budget)
    db.save_result(run_id, "budget", analysis::budget_document(plan, catalogue, result).dump());
  if (a.json) {
    std::cout << std::setw(2) << Json{{"run_id", run_id}, {"status", "complete"}, {"fit", fit}}
              << '\n';
  } else {
    std::cout << "\nResults of run " << run_id << " (unit " << run.record.unit << "):\n";
    print_fit_table(std::cout, result.fit, plan.mounting);
    print_uncertainty_table(std::cout, result.fit);
    std::cout << "\nRepeatability (Type A, s with divisor n − 1):\n";
    print_summary_table(std::cout, result.fit);
  }
  return result.usable() ? 0 : 1;
}

// A resumed run continues on the station file it started with: another one (an address that
// changed, say) only when asked for, and then it is an event of the run.
void check_station_file(store::Store& db, const store::RunRecord& run,
                        const station::StationFile& st, const RunArgs& a) {
  if (!a.resume || a.station.empty() || st.text == run.station_text) return;
  if (!a.station_changed) {
    throw Error(fmt::format("this is not the station file run {} started with; give "
                            "--station-changed to resume it on this one (it is recorded), or "
                            "leave --station out to use the stored one",
                            run.id),
                SourceLocation{a.station, 0, 0, ""});
  }
  db.add_event(run.id, "station",
               "resumed with another station file, " + a.station + " ('" + st.title + "')");
}

// Says where an interrupted run stands and how to resume it, even with the database gone.
void print_interrupted(store::Store& db, long run_id, const store::RunRecord& run,
                       const station::RunOutcome& outcome, const RunArgs& a) {
  std::optional<long> have;
  try {
    have = db.readings_count(run_id);
  } catch (const Error&) {
    // The database cannot be reached: the count is unknown, the resume advice still holds.
  }
  if (a.json) {
    std::cout << std::setw(2)
              << Json{{"run_id", run_id},
                      {"status", store::to_string(outcome.status)},
                      {"reason", outcome.reason},
                      {"readings", have ? Json(*have) : Json(nullptr)},
                      {"planned_readings", run.planned_readings},
                      {"resume",
                       fmt::format("accelcal run --resume {} --db {}", run_id, db.path())}}
              << '\n';
  } else {
    std::cerr << fmt::format(
        "accelcal: run {} interrupted after {} of {} readings: {}\n  resume with: accelcal "
        "run --resume {} --db {}\n",
        run_id, have ? std::to_string(*have) : std::string("(not known: no database)"),
        run.planned_readings, outcome.reason, run_id, db.path());
  }
}

// The run to drive: the stored one for --resume (leased to this process), else a new record
// with the plan's text.
store::RunRecord open_run(store::Store& db, const RunArgs& a) {
  store::RunRecord run;
  if (!a.resume) {
    if (a.plan.empty()) throw Error("give the plan file (or --resume RUN_ID)");
    run.plan_file = a.plan;
    run.plan_text = file::read_text(a.plan);
    return run;
  }
  const auto stored = db.run(*a.resume);
  if (!stored) {
    throw Error("no run " + std::to_string(*a.resume) + " to resume in " + db.path(),
                SourceLocation{db.path(), 0, 0, "run"});
  }
  if (stored->status == store::RunStatus::complete) {
    throw Error("run " + std::to_string(*a.resume) + " is complete: nothing to resume",
                SourceLocation{db.path(), 0, 0, "run"});
  }
  // One process drives a run: a second resume while the first is alive is refused here.
  db.acquire_lease("run:" + std::to_string(stored->id), stored->id);
  return *stored;
}

// Connects the station and runs the sequence, with progress on a terminal and the leases'
// heartbeat.
station::RunOutcome drive(store::Store& db, long run_id, const station::Sequence& sequence,
                          const station::StationFile& st) {
  // Faults the links ride through are kept with the run, as events.
  station::StationLinks links(
      st, sequence.samples,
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
  station::SequencerHooks hooks;
  hooks.stop = &g_stop;
  hooks.heartbeat = [&db] { db.renew_leases(); };
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  if (terminal) {
    hooks.progress = [](const station::Progress& p) {
      std::cerr << fmt::format("\r  step {}/{}  run {}  {:g} deg  elapsed {}  ETA {}   ", p.done,
                               p.total, p.repeat, p.angle_deg, clock_text(p.elapsed_s),
                               clock_text(p.eta_s))
                << std::flush;
    };
  }
  station::RunOutcome outcome = station::run_sequence(db, run_id, links.dmm(), links.head(),
                                                      sequence, st, hooks, links.environment());
  if (terminal) std::cerr << '\n';
  return outcome;
}

int run_plan(const RunArgs& a) {
  store::Store db(a.db, a.resume ? store::Access::existing : store::Access::create);
  if (db.read_only()) {
    throw Error("the database is read-only: a run writes every reading to it",
                SourceLocation{db.path(), 0, 0, ""});
  }
  store::RunRecord run = open_run(db, a);
  long run_id = run.id;
  // The plan is always the one the run started with; the station file may be given anew on a
  // resume (an instrument's address may have changed), else the stored one is used.
  const station::Sequence sequence = station::parse_sequence(run.plan_text, run.plan_file);
  const station::StationFile st =
      !a.station.empty() ? station::read_station_file(a.station)
                         : station::parse_station_file(run.station_text, "(stored station file)");
  check_station_file(db, run, st, a);
  // One run at a time on a station: its instruments are leased before anything is sent.
  const std::string station_lease = "station:" + station::station_key(st);
  db.acquire_lease(station_lease, run_id);
  if (!a.resume) {
    run.unit = sequence.unit;
    run.station = st.title;
    run.station_text = st.text;
    run.planned_readings = static_cast<long>(station::expand(sequence).size()) * sequence.samples;
    run_id = db.create_run(run);
    db.acquire_lease("run:" + std::to_string(run_id), run_id);
    db.acquire_lease(station_lease, run_id);
  }
  if (!a.json) {
    std::cout << fmt::format("accelcal run {}: unit {}, {} readings planned, database {}{}\n",
                             run_id, run.unit, run.planned_readings, db.path(),
                             a.resume ? " (resumed)" : "");
  }

  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  station::RunOutcome outcome;
  try {
    outcome = drive(db, run_id, sequence, st);
  } catch (const Error& e) {
    // A link that could not be opened at all (nothing was measured this time), or the database
    // lost before the sequencer's own handling (a server that went away; the store's errors
    // name the database): the run stops, resumable, like any lasting fault. Bad input is not
    // a fault of the run.
    const bool database = e.where() && e.where()->file == db.path();
    if (dynamic_cast<const instruments::InstrumentError*>(&e) == nullptr && !database) throw;
    outcome.status = store::RunStatus::interrupted;
    outcome.reason = e.what();
    try {
      db.add_event(run_id, "fault", e.what());
      db.set_status(run_id, store::RunStatus::interrupted, e.what());
    } catch (const Error&) {
      // Not recorded: the run reads as interrupted anyway once its lease goes stale.
    }
  }
  if (outcome.status != store::RunStatus::complete) {
    print_interrupted(db, run_id, run, outcome, a);
    return 1;
  }
  return analyse(db, run_id, a);
}

}  // namespace

void add_run_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run a test plan on a station; every reading is stored as it is taken");
  cmd->add_option("PLAN", args->plan, "Test plan with a [sequence] table (docs/plan-file.md)");
  cmd->add_option("--station", args->station, "Station file (docs/station-file.md)");
  cmd->add_option("--db", args->db,
                  "Run database: an SQLite file (default accelcal.db) or a postgresql:// URL");
  cmd->add_option("--resume", args->resume, "Continue an interrupted run where it stopped");
  cmd->add_option("--catalogue", args->catalogue, "Instrument catalogue for the analysis");
  cmd->add_flag("--json", args->json, "Write JSON instead of tables");
  cmd->add_flag("--station-changed", args->station_changed,
                "Resume with a station file other than the one the run started with");
  cmd->footer(
      "Example:\n"
      "  accelcal run examples/station/campaign-001.toml --station "
      "examples/station/simulated-001.toml --db lab.db\n"
      "  accelcal run --resume 3 --db lab.db");
  cmd->callback([args, &action] {
    if (args->plan.empty() == !args->resume) {
      throw CLI::ValidationError("run", "give either PLAN (a new run) or --resume RUN_ID");
    }
    if (!args->resume && args->station.empty()) {
      throw CLI::ValidationError("--station", "a new run needs --station STATION.toml");
    }
    action = [args] { return run_plan(*args); };
  });
}

}  // namespace accelcal::cli
