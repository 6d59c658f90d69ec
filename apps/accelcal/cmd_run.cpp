// `accelcal run`: a test plan on a station, every reading committed as it is taken; resumable.
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <csignal>

#include "accelcal/campaign/stored_report_json.hpp"
#include "accelcal/station/campaign.hpp"
#include "accelcal/station/progress_text.hpp"
#include "accelcal/store/store.hpp"
#include "commands.hpp"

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
  std::string user;      ///< a technician, in a database with users
  std::string progress;  ///< bar, lines or none; empty: a bar on a terminal, else lines
};

// The results stored at the end of a complete run (campaign::store_finished_run), printed.
int analyse(store::Store& db, long run_id, const RunArgs& a) {
  const calibration::Catalogue catalogue(catalogue_directory(a.catalogue));
  const campaign::FinishedRun done = campaign::store_finished_run(db, run_id, catalogue);
  if (a.json) {
    print_json(campaign::finished_run_json(run_id, done));
  } else {
    campaign::print_finished_run(std::cout, run_id, done);
  }
  return done.usable() ? 0 : 1;
}

// The campaign of the arguments; a resume on another station file says how to allow it.
station::Campaign open(store::Store& db, const RunArgs& a) {
  station::CampaignOptions r;
  r.plan_path = a.plan;
  r.resume = a.resume;
  r.station_path = a.station;
  r.station_changed = a.station_changed;
  try {
    return station::open_campaign(db, r);
  } catch (const station::StationChangedError& e) {
    throw Error(e.message() +
                    "; give --station-changed to resume it on this one (it is recorded), or "
                    "leave --station out to use the stored one",
                *e.where());
  }
}

// Runs the sequence with its progress as the arguments ask: by default a bar on a terminal,
// else lines (on standard output, or standard error under --json).
station::RunResult drive(store::Store& db, const station::Campaign& c, const RunArgs& a) {
  station::SequencerHooks hooks;
  hooks.stop = &g_stop;
  using station::ProgressStyle;
  const ProgressStyle style = a.progress == "bar"            ? ProgressStyle::bar
                              : a.progress == "lines"        ? ProgressStyle::lines
                              : a.progress == "none"         ? ProgressStyle::none
                              : ::isatty(STDERR_FILENO) != 0 ? ProgressStyle::bar
                                                             : ProgressStyle::lines;
  station::show_progress(hooks, style,
                         style == ProgressStyle::bar || a.json ? std::cerr : std::cout);
  station::RunResult outcome = station::drive_campaign_to_stop(db, c, hooks);
  if (style == ProgressStyle::bar) std::cerr << '\n';
  return outcome;
}

int run_plan(const RunArgs& a) {
  store::Store db(a.db, a.resume ? store::Access::existing : store::Access::create);
  authorise(db, a.user, access::Action::run);
  const station::Campaign campaign = open(db, a);
  const store::RunRecord& run = campaign.run;
  const long run_id = run.id;
  for (const auto& w : campaign.warnings) std::cerr << "accelcal run: warning: " << w << '\n';
  if (!a.json) {
    std::cout << fmt::format("accelcal run {}: unit {}, {} readings planned, database {}{}\n",
                             run_id, run.unit, run.planned_readings, db.path(),
                             a.resume ? " (resumed)" : "")
              << std::flush;
  }

  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  const station::RunResult outcome = drive(db, campaign, a);
  if (outcome.status != store::RunStatus::complete) {
    const auto stopped = campaign::stopped_run(db, run, outcome.status, outcome.reason);
    if (a.json) {
      print_json(campaign::stopped_run_json(stopped));
    } else {
      campaign::print_stopped_run(std::cerr, stopped);
    }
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
  add_db_option(cmd, args->db);
  cmd->add_option("--resume", args->resume, "Continue an interrupted run where it stopped");
  add_catalogue_option(cmd, args->catalogue);
  add_user_option(cmd, args->user, "A technician (in a database with users)");
  cmd->add_flag("--json", args->json, "Write JSON instead of tables");
  cmd->add_option("--progress", args->progress,
                  "bar (redrawn on a terminal), lines (one per step and soak minute, for a log) "
                  "or none; default: bar on a terminal, else lines")
      ->check(CLI::IsMember({"bar", "lines", "none"}));
  cmd->add_flag("--station-changed", args->station_changed,
                "Resume with a station file other than the one the run started with");
  cmd->footer(
      "Example:\n"
      "  accelcal run examples/station/campaign-001.toml --station "
      "examples/station/simulated-001.toml --db lab.db\n"
      "  accelcal run --resume 1 --db lab.db");
  add_run_void(*cmd, action);
  cmd->callback([args, &action, cmd] {
    if (cmd->got_subcommand("void")) return;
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
