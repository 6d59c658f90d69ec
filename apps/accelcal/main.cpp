#include <exception>
#include <iostream>

#include "accelcal/core/error.hpp"
#include "commands.hpp"
#include "huge_page_heap.hpp"

int main(int argc, char** argv) {
  accelcal::cli::use_huge_page_heap(argv);
  CLI::App app{
      "accelcal: calibration of precision accelerometers in the Earth's gravity field.\n"
      "Tumble-test fits of the static model, with repeatability and uncertainty."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "accelcal " ACCELCAL_VERSION);
  app.footer("Run 'accelcal COMMAND --help' for a command's options and an example.");

  accelcal::cli::Action action;
  accelcal::cli::add_fit_command(app, action);
  accelcal::cli::add_uncertainty_command(app, action);
  accelcal::cli::add_budget_command(app, action);
  accelcal::cli::add_curvefit_command(app, action);
  accelcal::cli::add_tempco_command(app, action);
  accelcal::cli::add_allan_command(app, action);
  accelcal::cli::add_demo_command(app, action);
  accelcal::cli::add_run_command(app, action);
  accelcal::cli::add_sim_server_command(app, action);
  accelcal::cli::add_db_command(app, action);
  accelcal::cli::add_report_command(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    return action ? action() : 2;
  } catch (const accelcal::Error& e) {
    std::cerr << "accelcal: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "accelcal: internal error: " << e.what() << '\n';
    return 3;
  }
}
