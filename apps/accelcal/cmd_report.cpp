// `accelcal report`: the calibration report of a stored run, or of a data file under a plan, as
// one self-contained HTML file (docs/report.md).
#include <fmt/format.h>

#include <iomanip>
#include <iostream>

#include "accelcal/calibration/plan.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/store/store.hpp"
#include "commands.hpp"
#include "report_document.hpp"
#include "run_data.hpp"

namespace accelcal::cli {

namespace {

struct ReportArgs {
  std::optional<long> run;
  std::string db;
  std::string data;
  std::string plan;
  std::string catalogue;
  std::string html;
  std::uint64_t mc = 200000;
  std::uint64_t seed = 1;
  std::string allan;
  double allan_rate_hz = 0.0;
  std::string allan_column;
  std::string allan_unit = "record unit";
  bool json = false;
  bool force = false;
  std::string encoding;
};

// The report's file may replace an older report (with --force), never what it is made from.
file::OutputOptions output_options(const ReportArgs& a) {
  file::OutputOptions o;
  o.force = a.force;
  for (const std::string* input : {&a.data, &a.plan, &a.allan, &a.db}) {
    if (!input->empty() && !store::is_postgresql_url(*input)) o.inputs.push_back(*input);
  }
  return o;
}

int run_report(const ReportArgs& a) {
  if (a.html.empty() && !a.json)
    throw Error("say where the report goes: --html OUT.html (or --json for the document)");
  if (!a.html.empty()) file::check_output(a.html, output_options(a));
  const calibration::Catalogue catalogue(catalogue_directory(a.catalogue));
  ReportParts parts;
  if (a.run) {
    const store::Store db(a.db, store::Access::existing);
    const auto run = db.run(*a.run);
    if (!run) {
      throw Error("no run " + std::to_string(*a.run) + " in the database",
                  SourceLocation{db.path(), 0, 0, "run"});
    }
    if (a.plan.empty() && run->plan_text.empty()) {
      throw Error("run " + std::to_string(*a.run) +
                      " has no plan stored with it (it was imported from " + run->plan_file +
                      "): give the plan it was measured under with --plan PLAN",
                  SourceLocation{db.path(), 0, 0, "run"});
    }
    const io::TumbleData data = tumble_data_of_run(db, *a.run);
    const calibration::Plan plan =
        a.plan.empty() ? calibration::parse_plan(run->plan_text, run->plan_file, catalogue)
                       : calibration::read_plan(a.plan, catalogue);
    evaluate_for_report(plan, catalogue, data, a.mc, a.seed, parts);
    parts.source = fmt::format("run {} in {}", *a.run, db.path());
    ReportJson instruments = ReportJson::array();
    for (const auto& [role, identity] : db.instruments(*a.run))
      instruments.push_back(ReportJson{{"role", role}, {"identity", identity}});
    // What the run rode through: link faults retried, moves commanded again.
    ReportJson faults{{"retry", 0}, {"position", 0}};
    for (const auto& e : db.events(*a.run)) {
      if (faults.contains(e.kind)) faults[e.kind] = faults[e.kind].get<int>() + 1;
    }
    parts.identification = ReportJson{{"station", run->station},
                                      {"plan", run->plan_file},
                                      {"run_id", run->id},
                                      {"status", store::to_string(run->status)},
                                      {"started_utc", run->started_utc},
                                      {"ended_utc", run->ended_utc},
                                      {"instruments", std::move(instruments)},
                                      {"faults_ridden_through", std::move(faults)}};
  } else {
    const calibration::Plan plan = calibration::read_plan(a.plan, catalogue);
    const io::TumbleData data = io::read_tumble_csv_file(a.data, a.encoding);
    evaluate_for_report(plan, catalogue, data, a.mc, a.seed, parts);
    parts.source = fmt::format("{} under the plan {}", a.data, a.plan);
    parts.identification = ReportJson{{"plan", a.plan}};
  }
  if (!a.allan.empty()) {
    AllanRequest r;
    r.file = a.allan;
    r.rate_hz = a.allan_rate_hz;
    r.column = a.allan_column;
    parts.allan = allan_json(r, analyse_allan(r));
    parts.allan["record_unit"] = a.allan_unit;
  }
  bool usable = true;
  for (const auto& f : parts.fit["fits"]) usable = usable && f.value("usable", false);
  const ReportJson doc = report_document(std::move(parts));
  if (!a.html.empty()) write_report_html(doc, a.html, output_options(a));
  if (a.json) {
    std::cout << std::setw(2) << doc << '\n';
  } else {
    std::cout << "accelcal report: " << doc["report"]["title"].get<std::string>()
              << "\n  written to " << a.html << '\n';
  }
  return usable ? 0 : 1;
}

}  // namespace

void add_report_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "The calibration report (results with U and k, budget, charts, verdicts) as one "
      "self-contained HTML file");
  auto* run = cmd->add_option("RUN_ID", args->run, "A stored run (with --db)");
  auto* db =
      cmd->add_option("--db", args->db, "Run database: an SQLite file or a postgresql:// URL");
  auto* data = cmd->add_option("--data", args->data, "Tumble data (long or wide CSV)");
  auto* plan = cmd->add_option("--plan", args->plan,
                               "Test plan (docs/plan-file.md); for a stored run, instead of the "
                               "plan it was run with");
  run->needs(db);
  db->needs(run);
  data->needs(plan);
  data->excludes(run);
  cmd->add_option("--html", args->html,
                  "Write the report here (a new file; never one of the command's inputs)");
  cmd->add_flag("--force", args->force, "Replace an existing report file");
  cmd->add_option("--mc", args->mc, "Monte Carlo trials for the K1 distribution (default 200000)")
      ->check(CLI::Range(std::uint64_t{10000}, std::uint64_t{100'000'000}));
  cmd->add_option("--seed", args->seed, "Random seed for the Monte Carlo (default 1)");
  cmd->add_option("--allan", args->allan,
                  "A static record (CSV or float64) to add its Allan deviation and noise terms");
  cmd->add_option("--allan-rate-hz", args->allan_rate_hz, "The record's sampling rate, Hz");
  cmd->add_option("--allan-column", args->allan_column, "The record's CSV column (default: first)");
  cmd->add_option("--allan-unit", args->allan_unit, "The record's unit, for the chart (e.g. V)");
  cmd->add_option("--catalogue", args->catalogue,
                  "Directory of instrument entries (default: $ACCELCAL_CATALOGUE, else the "
                  "project's catalogue/)");
  cmd->add_flag("--json", args->json, "Write the report's JSON document (docs/json.md) to stdout");
  cmd->add_option(
      "--encoding", args->encoding,
      "The data file's character encoding if not UTF-8 (an iconv name: gbk, latin1, ...)");
  cmd->footer(
      "Examples:\n"
      "  accelcal report --data examples/yu-xiong-2018/table1.csv --plan "
      "examples/yu-xiong-2018/plan.toml --html seed-report.html\n"
      "  accelcal report 3 --db runs.db --html run-3.html\n"
      "  accelcal report 3 --db postgresql://lab@dbhost/accelcal --html run-3.html --json");
  cmd->callback([args, &action, run, data] {
    if (run->count() == 0 && data->count() == 0)
      throw CLI::ValidationError("report", "give RUN_ID --db DB, or --data FILE --plan PLAN");
    if (!args->allan.empty() && !(args->allan_rate_hz > 0.0))
      throw CLI::ValidationError("--allan", "needs --allan-rate-hz, the record's sampling rate");
    action = [args] { return run_report(*args); };
  });
}

}  // namespace accelcal::cli
