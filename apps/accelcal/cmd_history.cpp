// `accelcal history SERIAL --db DB`: a unit's calibrations in date order, the change at each
// step with E_n, each coefficient's drift, stability and control chart, and the recommended next
// calibration (docs/history.md). The numbers come from history::unit_history; this prints them.
#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/history/history_json.hpp"
#include "accelcal/history/history_text.hpp"
#include "accelcal/history/unit_history.hpp"
#include "accelcal/store/store.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct HistoryArgs {
  std::string serial;
  std::string db = "accelcal.db";
  std::string catalogue;
  history::HistoryOptions options;
  std::string html;
  bool force = false;
  bool json = false;
};

int history_command(const HistoryArgs& a) {
  const file::OutputOptions out{a.force, {a.db}};
  if (!a.html.empty()) file::check_output(a.html, out);
  const store::Store db(a.db, store::Access::existing);
  const calibration::Catalogue catalogue(catalogue_directory(a.catalogue));
  const history::UnitHistory h = history::unit_history(db, a.serial, catalogue, a.options);
  if (!a.html.empty()) {
    file::write_output(a.html, history::history_html(h, a.options), out);
    if (!a.json) std::cout << "history of unit " << h.serial << " written to " << a.html << '\n';
  }
  if (a.json) {
    print_json(history::history_json(h, a.options));
    return 0;
  }
  history::print_history(std::cout, h, a.options);
  return 0;
}

}  // namespace

void add_history_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<HistoryArgs>();
  CLI::App* cmd = app.add_subcommand(
      "history", "A unit's calibrations across time: changes, drift, stability, next date");
  cmd->add_option("SERIAL", args->serial,
                  "The unit: a run's unit, or the serial of its plan's [item]")
      ->required();
  add_db_option(cmd, args->db);
  add_catalogue_option(cmd, args->catalogue);
  cmd->add_option("--confidence", args->options.confidence,
                  "One-sided confidence that the unit stays within its tolerance (default 0.95)");
  cmd->add_option("--max-interval-years", args->options.max_interval_years,
                  "The longest interval recommended (default 5 years)");
  cmd->add_option("--html", args->html,
                  "Write the history's page (charts of each coefficient) to this file");
  cmd->add_flag("--convert-local-g", args->options.convert_local_g,
                "Join calibrations per local g (their plan's site gravity assumed) to those per "
                "g_n by analysing them again with the site gravity of the newest run per g_n "
                "(only if they were made at that site); each is named in the notes");
  cmd->add_flag("--force", args->force, "Replace an existing --html file");
  cmd->add_flag("--json", args->json, "Write JSON instead of tables");
  cmd->footer("Example:\n  accelcal history 001 --db lab.db --html history-001.html");
  cmd->callback([args, &action] { action = [args] { return history_command(*args); }; });
}

}  // namespace accelcal::cli
