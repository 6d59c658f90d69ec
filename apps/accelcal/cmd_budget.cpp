// `accelcal budget PLAN.toml [--data FILE]`: the tumble test's uncertainty from the instruments'
// specifications, and whether the run-to-run spread is what the random effects explain.
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <string>

#include "accelcal/calibration/station_model.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/stats/summary.hpp"
#include "accelcal/stats/variance_test.hpp"
#include "accelcal/uncertainty/monte_carlo.hpp"
#include "budget_report.hpp"
#include "commands.hpp"
#include "run_data.hpp"
#include "text_table.hpp"
#include "tumble_fit.hpp"
#include "uncertainty_output.hpp"

#ifndef ACCELCAL_CATALOGUE_DIR
#define ACCELCAL_CATALOGUE_DIR "catalogue"
#endif

namespace accelcal::cli {

std::string catalogue_directory(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* env = std::getenv("ACCELCAL_CATALOGUE")) return env;
  return ACCELCAL_CATALOGUE_DIR;
}

namespace {

struct BudgetArgs {
  std::string plan;
  std::string data;
  std::string catalogue;
  std::string db;
  std::optional<long> run;
  std::optional<std::uint64_t> mc;
  std::uint64_t seed = 1;
  bool json = false;
  std::string encoding;
};

int run_budget(const BudgetArgs& a) {
  const calibration::Catalogue catalogue(catalogue_directory(a.catalogue));
  const calibration::Plan plan = calibration::read_plan(a.plan, catalogue);
  std::optional<io::TumbleData> data;
  if (!a.data.empty()) data = io::read_tumble_csv_file(a.data, a.encoding);
  if (!a.db.empty()) data = tumble_data_of_run(store::Store(a.db, store::Access::existing), *a.run);
  BudgetReport report = evaluate_budget(plan, data ? &*data : nullptr);
  if (a.mc) {
    report.monte_carlo = budget_monte_carlo(plan, report, *a.mc, a.seed);
    add_run_monte_carlo(plan, report, *a.mc, a.seed);
  }
  if (a.json) {
    std::cout << std::setw(2) << budget_json(plan, catalogue, report) << '\n';
  } else {
    print_budget_report(std::cout, plan, report);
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
  cmd->add_option("PLAN", args->plan, "Test plan, TOML (docs/plan-file.md)")->required();
  auto* data = cmd->add_option(
      "--data", args->data,
      "Tumble data (long or wide CSV): evaluate each run at its readings and test the spread of "
      "each unit's runs");
  auto* db = cmd->add_option("--db", args->db, "Run database: use a stored run's readings");
  auto* run = cmd->add_option("--run", args->run, "The stored run (with --db)");
  db->needs(run);
  run->needs(db);
  data->excludes(db);
  cmd->add_option("--catalogue", args->catalogue,
                  "Directory of instrument entries (default: $ACCELCAL_CATALOGUE, else the "
                  "project's catalogue/)");
  cmd->add_option(
         "--mc", args->mc,
         "Also run Monte Carlo with this many trials, at nominal readings and at every run's")
      ->check(CLI::Range(std::uint64_t{10000}, std::uint64_t{100'000'000}));
  cmd->add_option("--seed", args->seed, "Random seed for --mc (default 1)");
  cmd->add_flag("--json", args->json, "Write JSON (docs/json.md) instead of tables");
  cmd->add_option(
      "--encoding", args->encoding,
      "The data file's character encoding if not UTF-8 (an iconv name: gbk, latin1, ...)");
  cmd->footer(
      "Example:\n"
      "  accelcal budget examples/yu-xiong-2018/plan.toml\n"
      "  accelcal budget examples/yu-xiong-2018/plan.toml --data examples/yu-xiong-2018/table1.csv "
      "--mc 200000 --json");
  cmd->callback([args, &action] { action = [args] { return run_budget(*args); }; });
}

}  // namespace accelcal::cli
