// `accelcal budget PLAN.toml [--data FILE]`: the tumble test's uncertainty from the instruments'
// specifications, and whether the run-to-run spread is what the random effects explain.
#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/budget_text.hpp"
#include "accelcal/analysis/calibration.hpp"
#include "accelcal/analysis/tables.hpp"
#include "accelcal/campaign/stored_run.hpp"
#include "accelcal/seed/demo_text.hpp"
#include "accelcal/seed/seed.hpp"
#include "accelcal/seed/seed_json.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct BudgetArgs {
  std::string plan;
  std::string data;
  std::string catalogue;
  std::string db;
  std::optional<long> run;
  analysis::AnalysisOptions options;  ///< --mc and --seed
  bool json = false;
  TableOutputArgs tables;
  DataFileOptions file_options;
};

int run_budget(BudgetArgs a) {
  a.tables.inputs = {a.plan, a.data, a.db};
  check_table_outputs(a.tables);
  a.options.unit_monte_carlo = false;  // a report's histogram, not a budget's
  const calibration::Catalogue catalogue(catalogue_directory(a.catalogue));
  std::optional<calibration::Plan> plan;
  analysis::BudgetResult report;
  if (!a.db.empty()) {
    const store::Store db(a.db, store::Access::existing);
    const campaign::StoredRun run = campaign::load_stored_run(db, *a.run, catalogue, a.plan);
    if (run.plan_overridden)
      std::cerr << "accelcal budget: PLAN " << a.plan << " given: it replaces the stored plan\n";
    plan = campaign::plan_of(run, db.path());
    report = analysis::station_budget(run.data, *plan, a.options);
  } else {
    if (a.plan.empty()) throw Error("give the test plan (PLAN), or a stored run with --db --run");
    plan = calibration::read_plan(a.plan, catalogue);
    if (!a.data.empty()) {
      report = analysis::station_budget(read_data_file(a.data, a.file_options, "budget"), *plan,
                                        a.options);
    } else {
      report = analysis::evaluate_budget(*plan);
      const std::uint64_t trials = a.options.monte_carlo_trials;
      if (trials > 0) {
        report.monte_carlo = analysis::budget_monte_carlo(*plan, report, trials, a.options.seed);
      }
    }
  }
  if (write_table_outputs(
          a.tables, {analysis::budget_table(report), analysis::budget_components_table(report),
                     analysis::repeatability_table(report)})) {
    return 0;
  }
  if (a.json) {
    print_json(seed::with_published_budget(analysis::budget_json(*plan, catalogue, report), *plan));
  } else {
    seed::print_budget_header(std::cout, *plan);
    analysis::print_budget_report(std::cout, report);
  }
  return 0;
}

}  // namespace

void add_budget_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<BudgetArgs>();
  CLI::App* cmd = app.add_subcommand(
      "budget",
      "K1, K0, K2 and the misalignment with their uncertainty from the station's instruments, "
      "and the run-to-run spread tested against the random effects");
  cmd->add_option("PLAN", args->plan,
                  "Test plan, TOML (docs/plan-file.md); a stored run (--db) uses the plan stored "
                  "with it unless this is given");
  auto* data = cmd->add_option(
      "--data", args->data,
      "Tumble data (long or wide CSV): evaluate each run at its readings and test the spread of "
      "each unit's runs");
  auto* db = cmd->add_option("--db", args->db, "Run database: use a stored run's readings");
  auto* run = cmd->add_option("--run", args->run, "The stored run (with --db)");
  db->needs(run);
  run->needs(db);
  data->excludes(db);
  add_catalogue_option(cmd, args->catalogue);
  cmd->add_option(
         "--mc", args->options.monte_carlo_trials,
         "Also run Monte Carlo with this many trials, at nominal readings and at every run's")
      ->check(CLI::Range(std::uint64_t{10000}, std::uint64_t{100'000'000}));
  cmd->add_option("--seed", args->options.seed, "Random seed for --mc (default 1)");
  auto* json = cmd->add_flag("--json", args->json, "Write JSON (docs/json.md) instead of tables");
  add_table_output_options(cmd, args->tables, json,
                           "one row per coefficient at nominal readings, then per run and "
                           "coefficient, with value, u, nu_eff, k, U and the interval (the "
                           "workbook adds the components and the repeatability test)");
  add_data_file_options(cmd, args->file_options);
  cmd->footer(
      "Example:\n"
      "  accelcal budget examples/yu-xiong-2018/plan.toml\n"
      "  accelcal budget examples/yu-xiong-2018/plan.toml --data examples/yu-xiong-2018/table1.csv "
      "--mc 200000 --json\n"
      "  accelcal budget examples/yu-xiong-2018/plan.toml --data examples/yu-xiong-2018/table1.csv "
      "--csv\n"
      "  accelcal budget --db lab.db --run 1 --json   # under the plan stored with the run");
  cmd->callback([args, &action] { action = [args] { return run_budget(*args); }; });
}

}  // namespace accelcal::cli
