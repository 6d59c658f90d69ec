// `accelcal db`: the runs in a database: list, show, export as CSV, check, back up (and import
// a CSV, cmd_db_import.cpp).
#include <fmt/format.h>

#include "accelcal/campaign/stored_run.hpp"
#include "accelcal/campaign/stored_run_json.hpp"
#include "accelcal/campaign/stored_run_text.hpp"
#include "accelcal/certificate/issue_json.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/store/store.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct DbArgs {
  std::string db = "accelcal.db";
  long run = 0;
  std::string out;
  bool json = false;
  bool force = false;
};

int db_list(const DbArgs& a) {
  const store::Store db(a.db, store::Access::existing);
  if (a.json) {
    print_json(campaign::run_list_json(db));
  } else {
    campaign::print_run_list(std::cout, db);
  }
  return 0;
}

int db_show(const DbArgs& a) {
  const store::Store db(a.db, store::Access::existing);
  const store::RunRecord r = campaign::existing_run(db, a.run);
  if (a.json) {
    print_json(campaign::stored_run_json(db, r));
  } else {
    campaign::print_stored_run(std::cout, db, r);
  }
  return 0;
}

// An output of a db command may replace an older file (with --force), never the database.
file::OutputOptions output_options(const DbArgs& a) {
  return {a.force, {a.db}};
}

int db_export(const DbArgs& a) {
  if (!a.out.empty()) file::check_output(a.out, output_options(a));
  const store::Store db(a.db, store::Access::existing);
  const std::string csv = campaign::run_csv(db, a.run);
  if (a.out.empty()) {
    std::cout << csv;
  } else {
    file::write_output(a.out, csv, output_options(a));
  }
  return 0;
}

// Every check the database offers: SQLite's full integrity check, or on PostgreSQL the store's
// own invariants. Exit 1 when it finds a problem.
int db_check(const DbArgs& a) {
  const store::Store db(a.db, store::Access::check);
  const std::string result = certificate::check_database(db);
  if (a.json) {
    print_json(certificate::database_check_json(db, result));
  } else {
    certificate::print_database_check(std::cout, db, result);
  }
  return result == "ok" ? 0 : 1;
}

int db_backup(const DbArgs& a) {
  file::check_output(a.out, output_options(a));
  const store::Store db(a.db, store::Access::existing);
  db.backup(a.out);
  std::cout << fmt::format("backed up {} to {}\n", db.path(), a.out);
  return 0;
}

}  // namespace

void add_db_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<DbArgs>();
  CLI::App* cmd =
      app.add_subcommand("db", "The run database: list, show, export, import, check, backup");
  cmd->require_subcommand(1);
  // A run is named --run N, as in fit, budget and report; the positional N is kept for one
  // release (docs/json.md, "Naming a run").
  auto add_run = [&](CLI::App* c, int (*command)(const DbArgs&)) {
    auto* named = c->add_option("--run", args->run, "The run");
    auto* positional = c->add_option("RUN", args->run, "Same as --run (deprecated spelling)");
    positional->excludes(named);
    c->callback([args, &action, named, positional, command] {
      if (named->count() + positional->count() == 0) throw CLI::RequiredError("--run");
      action = [args, command] { return command(*args); };
    });
  };
  CLI::App* list = cmd->add_subcommand("list", "The runs, one line each");
  add_db_option(list, args->db);
  list->add_flag("--json", args->json, "JSON instead of a table");
  list->footer("Example:\n  accelcal db list --db lab.db");
  list->callback([args, &action] { action = [args] { return db_list(*args); }; });
  CLI::App* show = cmd->add_subcommand("show", "One run: its record, events and result");
  add_db_option(show, args->db);
  add_run(show, db_show);
  show->add_flag("--json", args->json, "JSON instead of text");
  show->footer("Example:\n  accelcal db show --run 1 --db lab.db --json");
  CLI::App* exp = cmd->add_subcommand("export", "A run's readings as long-form CSV");
  add_db_option(exp, args->db);
  add_run(exp, db_export);
  exp->add_option("--out", args->out,
                  "File to write (default: standard output); a new file, never the database");
  exp->add_flag("--force", args->force, "Replace an existing file");
  exp->footer("Example:\n  accelcal db export --run 1 --db lab.db --out run1.csv");
  add_db_import(*cmd, action);
  CLI::App* check = cmd->add_subcommand(
      "check", "Check the whole database for damage (SQLite integrity_check); exit 1 if any");
  add_db_option(check, args->db);
  check->add_flag("--json", args->json, "JSON instead of text");
  check->footer("Example:\n  accelcal db check --db lab.db");
  check->callback([args, &action] { action = [args] { return db_check(*args); }; });
  CLI::App* backup =
      cmd->add_subcommand("backup", "Copy a database safely while stations may be writing to it");
  add_db_option(backup, args->db);
  backup->add_option("OUT", args->out, "The backup file to write (a new file)")->required();
  backup->add_flag("--force", args->force, "Replace an existing file");
  backup->footer("Example:\n  accelcal db backup lab-2026-12-15.db --db lab.db");
  backup->callback([args, &action] { action = [args] { return db_backup(*args); }; });
}

}  // namespace accelcal::cli
