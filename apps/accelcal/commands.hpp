// The subcommands of the accelcal program. Each adds itself to the application and sets the
// action that main() runs after parsing. Actions return the exit status: 0 ok, 1 a failed check
// (e.g. an unusable result), 2 bad input (accelcal::Error, caught in main).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "accelcal/core/error.hpp"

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
void add_report_command(CLI::App& app, Action& action);

/// Runs f; an accelcal::Error that has no location is given `file` as its location, so that a
/// message about an input names the file it came from.
template <class F>
decltype(auto) about_file(const std::string& file, F&& f) {
  try {
    return f();
  } catch (const Error& e) {
    if (e.where()) throw;
    throw Error(e.message(), SourceLocation{file, 0, 0, ""});
  }
}

/// The instrument catalogue directory: `given` (a --catalogue option) if not empty, else
/// $ACCELCAL_CATALOGUE, else the project's catalogue/.
std::string catalogue_directory(const std::string& given);

}  // namespace accelcal::cli
