// The subcommands of the accelcal program. Each adds itself to the application and sets the
// action that main() runs after parsing. Actions return the exit status: 0 ok, 1 a failed check
// (e.g. an unusable result), 2 bad input (accelcal::Error, caught in main).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>

#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/core/error.hpp"
#include "options.hpp"

namespace accelcal::cli {

using Action = std::function<int()>;

void add_fit_command(CLI::App& app, Action& action);
void add_demo_command(CLI::App& app, Action& action);
void add_uncertainty_command(CLI::App& app, Action& action);
void add_budget_command(CLI::App& app, Action& action);
void add_curvefit_command(CLI::App& app, Action& action);
void add_tempco_command(CLI::App& app, Action& action);
void add_allan_command(CLI::App& app, Action& action);
void add_sim_server_command(CLI::App& app, Action& action);
void add_run_command(CLI::App& app, Action& action);
void add_db_command(CLI::App& app, Action& action);
/// `run void`, a subcommand of `run`.
void add_run_void(CLI::App& run, Action& action);
/// `db import`, a subcommand of `db`.
void add_db_import(CLI::App& db, Action& action);
void add_report_command(CLI::App& app, Action& action);
void add_certificate_command(CLI::App& app, Action& action);
/// `certificate issue`, a subcommand of `certificate`.
void add_certificate_issue(CLI::App& certificate, Action& action);
void add_history_command(CLI::App& app, Action& action);
void add_serve_command(CLI::App& app, Action& action);
void add_design_command(CLI::App& app, Action& action);
void add_dcc_command(CLI::App& app, Action& action);
void add_user_command(CLI::App& app, Action& action);
void add_audit_command(CLI::App& app, Action& action);

using calibration::catalogue_directory;

}  // namespace accelcal::cli
