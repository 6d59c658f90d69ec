// `accelcal report`: the calibration report of a stored run, or of a data file under a plan, as
// one self-contained HTML file (docs/report.md).
#include <fmt/format.h>

#include "accelcal/analysis/allan.hpp"
#include "accelcal/analysis/calibration_json.hpp"
#include "accelcal/campaign/stored_report_json.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/core/version.hpp"
#include "accelcal/report/page_json.hpp"
#include "accelcal/store/store.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct ReportArgs {
  std::optional<long> run;
  std::string db;
  std::string data;
  std::string plan;
  std::string catalogue;
  std::string html;
  campaign::ReportOptions report;
  analysis::AllanFileOptions allan;  ///< with --allan: a static record's section
  bool json = false;
  bool force = false;
  DataFileOptions file_options;
};

int run_report(const ReportArgs& a) {
  if (a.html.empty() && !a.json)
    throw Error("say where the report goes: --html OUT.html (or --json for the document)");
  // The report's file may replace an older report (with --force), never what it is made from.
  const file::OutputOptions out{a.force, {a.data, a.plan, a.allan.file, a.db}};
  if (!a.html.empty()) file::check_output(a.html, out);
  const calibration::Catalogue catalogue(catalogue_directory(a.catalogue));
  analysis::ReportParts parts;
  if (a.run) {
    const store::Store db(a.db, store::Access::existing);
    parts = campaign::stored_report_parts(db, *a.run, catalogue, a.report, a.plan);
  } else {
    const io::TumbleData data = read_data_file(a.data, a.file_options, "report");
    parts = campaign::file_report_parts(a.plan, data, catalogue, a.report);
  }
  if (!a.allan.file.empty()) parts.allan = campaign::report_allan_section(a.allan);
  const bool usable = parts.usable();
  const analysis::Json doc = analysis::report_document(std::move(parts), version_line());
  if (!a.html.empty()) file::write_output(a.html, report::report_html(doc), out);
  if (a.json) {
    print_json(doc);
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
  auto* run = cmd->add_option("--run", args->run, "The stored run (with --db)");
  // The old spelling `report N --db DB`, kept for one release (docs/json.md, "Naming a run").
  auto* run_id = cmd->add_option("RUN_ID", args->run, "Same as --run (deprecated spelling)");
  run_id->excludes(run);
  auto* db =
      cmd->add_option("--db", args->db, "Run database: an SQLite file or a postgresql:// URL");
  auto* data = cmd->add_option("--data", args->data, "Tumble data (long or wide CSV)");
  auto* plan = cmd->add_option("--plan", args->plan,
                               "Test plan (docs/plan-file.md); for a stored run, instead of the "
                               "plan it was run with");
  run->needs(db);
  run_id->needs(db);
  data->excludes(run);
  data->excludes(run_id);
  data->needs(plan);
  cmd->add_option("--html", args->html,
                  "Write the report here (a new file; never one of the command's inputs)");
  cmd->add_flag("--force", args->force, "Replace an existing report file");
  cmd->add_option("--mc", args->report.monte_carlo_trials,
                  "Monte Carlo trials for the K1 distribution (default 200000)")
      ->check(CLI::Range(std::uint64_t{10000}, std::uint64_t{100'000'000}));
  cmd->add_option("--seed", args->report.seed, "Random seed for the Monte Carlo (default 1)");
  cmd->add_option("--allan", args->allan.file,
                  "A static record (CSV or float64) to add its Allan deviation and noise terms");
  cmd->add_option("--allan-rate-hz", args->allan.rate_hz, "The record's sampling rate, Hz");
  cmd->add_option("--allan-column", args->allan.column, "The record's CSV column (default: first)");
  cmd->add_option("--allan-unit", args->allan.unit, "The record's unit, for the chart (e.g. V)");
  cmd->add_option("--reference-C", args->report.reference_C,
                  "A temperature campaign's reference temperature, degC (default 25)")
      ->transform(in_unit("degC", "--reference-C"));
  add_catalogue_option(cmd, args->catalogue);
  cmd->add_flag("--json", args->json, "Write the report's JSON document (docs/json.md) to stdout");
  add_data_file_options(cmd, args->file_options);
  cmd->footer(
      "Examples:\n"
      "  accelcal report --data examples/yu-xiong-2018/table1.csv --plan "
      "examples/yu-xiong-2018/plan.toml --html seed-report.html\n"
      "  accelcal report --run 1 --db lab.db --html run-1.html\n"
      "  accelcal report --run 1 --db postgresql://lab@dbhost/accelcal --html run-1.html --json");
  cmd->callback([args, &action, db, data] {
    if (!args->run && data->count() == 0)
      throw CLI::ValidationError("report", "give --run N --db DB, or --data FILE --plan PLAN");
    if (args->run && db->count() == 0)
      throw CLI::ValidationError("--run", "needs --db DB, the database the run is in");
    if (!args->allan.file.empty() && !(args->allan.rate_hz > 0.0))
      throw CLI::ValidationError("--allan", "needs --allan-rate-hz, the record's sampling rate");
    action = [args] { return run_report(*args); };
  });
}

}  // namespace accelcal::cli
