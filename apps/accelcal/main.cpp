#include <stdlib.h>

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/core/huge_page_heap.hpp"
#include "accelcal/core/text.hpp"
#include "accelcal/core/version.hpp"
#include "commands.hpp"
#include "dispatch.hpp"

namespace {

struct Command {
  const char* name;
  void (*add)(CLI::App&, accelcal::cli::Action&);
};

// Every command, by the name its add function gives it.
constexpr Command kCommands[] = {
    {"fit", accelcal::cli::add_fit_command},
    {"uncertainty", accelcal::cli::add_uncertainty_command},
    {"budget", accelcal::cli::add_budget_command},
    {"curvefit", accelcal::cli::add_curvefit_command},
    {"tempco", accelcal::cli::add_tempco_command},
    {"allan", accelcal::cli::add_allan_command},
    {"demo", accelcal::cli::add_demo_command},
    {"run", accelcal::cli::add_run_command},
    {"sim-server", accelcal::cli::add_sim_server_command},
    {"db", accelcal::cli::add_db_command},
    {"report", accelcal::cli::add_report_command},
    {"certificate", accelcal::cli::add_certificate_command},
    {"history", accelcal::cli::add_history_command},
    {"serve", accelcal::cli::add_serve_command},
    {"design", accelcal::cli::add_design_command},
    {"dcc", accelcal::cli::add_dcc_command},
    {"user", accelcal::cli::add_user_command},
    {"audit", accelcal::cli::add_audit_command},
};

// "accelcal fitt": no such command. The nearest one (within two edits) is suggested, and the
// list of commands given; nothing when the first word is an option or a command.
bool unknown_command(int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  const std::string word = argv[1];
  std::vector<std::string> names;
  for (const Command& c : kCommands) {
    if (c.name == word) return false;
    names.emplace_back(c.name);
  }
  const std::string best = accelcal::text::nearest_name(word, names, 2);
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
  std::cerr << "accelcal: error: '" << word << "' is not a command"
            << (best.empty() ? "" : ": did you mean '" + best + "'?") << "\n  commands: " << list
            << "\n  (accelcal COMMAND --help shows a command's options and an example)\n";
  return true;
}

// Whether the command `c` is built: the one named first on the command line alone, every one
// for the program's own help (their options are most of a run's 1 ms of set-up), none for
// --version.
bool wanted(const Command& c, int argc, char** argv) {
  if (argc < 2) return true;
  const std::string first = argv[1];
  if (first == "--version") return false;
  return first[0] == '-' || first == c.name;
}

}  // namespace

int main(int argc, char** argv) {
#ifdef ACCELCAL_FRONT
  if (accelcal::cli::needs_backends(argc, argv)) return accelcal::cli::run_full_program(argv);
#else
  ::unsetenv(accelcal::cli::kDispatched);  // so that an accelcal it runs dispatches again
#endif
  // The commands whose ordinary heap grows with their input: tables of readings, runs from the
  // database, the documents made of them. The others keep their large arrays in
  // accelcal::HugeArray or never grow large, and would pay the second start-up for nothing.
  accelcal::use_huge_page_heap(argc, argv,
                               {"fit", "curvefit", "tempco", "report", "history", "db"});
  CLI::App app{
      "accelcal: calibration of precision accelerometers in the Earth's gravity field.\n"
      "Tumble-test fits of the static model, with repeatability and uncertainty."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "accelcal " + accelcal::version_line());
  app.footer("Run 'accelcal COMMAND --help' for a command's options and an example.");

  if (unknown_command(argc, argv)) return 2;
  accelcal::cli::Action action;
  for (const Command& c : kCommands) {
    if (wanted(c, argc, argv)) c.add(app, action);
  }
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
