// `accelcal tempco FILE`: scale-factor and bias temperature coefficients from runs at several
// temperatures, with thermal hysteresis.
#include "accelcal/analysis/tables.hpp"
#include "accelcal/analysis/tempco.hpp"
#include "accelcal/analysis/tempco_json.hpp"
#include "accelcal/analysis/tempco_text.hpp"
#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/campaign/stored_run.hpp"
#include "accelcal/store/store.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct TempcoArgs {
  std::string file;
  std::string db;  ///< with run: a stored temperature campaign instead of a file
  long run = 0;
  std::string catalogue;
  std::optional<double> resistance_ohm;
  GravityArgs gravity;  ///< for a file: what its coefficients are per
  int degree = 1;
  double reference_C = 25.0;
  bool json = false;
  TableOutputArgs tables;
  DataFileOptions file_options;
};

// A stored campaign's readings, with R, theta0, g and the mounting from its plan (coefficients
// only, as from its exported file).
io::TumbleData stored_campaign(const TempcoArgs& a, analysis::FitOptions& settings,
                               std::optional<calibration::Plan>& plan) {
  const store::Store db(a.db, store::Access::existing);
  const calibration::Catalogue catalogue(catalogue_directory(a.catalogue));
  campaign::StoredRun run = campaign::load_stored_run(db, a.run, catalogue);
  plan = std::move(run.plan);
  if (plan) {
    analysis::use_plan(settings, *plan);
    settings.plan = nullptr;
  }
  return std::move(run.data);
}

int run_tempco(TempcoArgs a) {
  a.tables.inputs = {a.file.empty() ? a.db : a.file};
  check_table_outputs(a.tables);
  analysis::FitOptions settings;
  std::optional<calibration::Plan> plan;
  const io::TumbleData data = a.db.empty() ? read_data_file(a.file, a.file_options, "tempco")
                                           : stored_campaign(a, settings, plan);
  if (a.resistance_ohm) settings.resistance_ohm = a.resistance_ohm;
  if (const auto g = gravity_of(a.gravity)) settings.gravity = *g;
  const analysis::FitResult report = analysis::fit_tumble_data(data, settings);
  analysis::TempcoOptions o;
  o.degree = a.degree;
  o.reference_C = a.reference_C;
  const std::vector<analysis::UnitCurves> units = analysis::temperature_curves(data, report, o);
  if (write_table_outputs(a.tables, {analysis::tempco_table(units)})) return 0;
  if (a.json) {
    print_json(analysis::tempco_json(data.file, o, units, settings.gravity));
    return 0;
  }
  analysis::print_tempco(std::cout, data.file, o, units);
  return 0;
}

}  // namespace

void add_tempco_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<TempcoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "tempco", "Scale-factor and bias temperature coefficients, and thermal hysteresis");
  auto* file = cmd->add_option("FILE", args->file,
                               "Tumble data with a temperature_C column (docs/formats.md)");
  auto* db = cmd->add_option("--db", args->db,
                             "Or a run database (SQLite file or postgresql:// URL) with --run");
  auto* run = cmd->add_option("--run", args->run, "The stored temperature campaign (with --db)");
  file->excludes(db);
  db->needs(run);
  run->needs(db);
  add_catalogue_option(cmd, args->catalogue);
  cmd->add_option("--resistance-ohm", args->resistance_ohm,
                  "Sampling resistor R in ohm (500, or with a unit: 500Ω, 0.5 kOhm)")
      ->transform(in_unit("ohm", "--resistance-ohm"));
  cmd->add_option("--degree", args->degree, "Degree in T of the curves (default 1)")
      ->check(CLI::Range(1, 4));
  cmd->add_option("--reference-C", args->reference_C,
                  "Reference temperature, degC, or with a unit (298.15 K) (default 25)")
      ->transform(in_unit("degC", "--reference-C"));
  auto* json = cmd->add_flag("--json", args->json, "Write JSON instead of tables");
  add_table_output_options(cmd, args->tables, json, "one row per unit and temperature coefficient");
  add_data_file_options(cmd, args->file_options);
  const GravityOptions g = add_gravity_options(*cmd, args->gravity);
  for (CLI::Option* o : {g.m_s2, g.g, g.latitude}) o->excludes(db);
  cmd->footer(
      "Example:\n"
      "  accelcal tempco examples/long-form/sn3003-temperature.csv --resistance-ohm 500 --degree "
      "2\n"
      "A stored temperature campaign: --db lab.db --run 3 (R, theta0, g from its plan).");
  cmd->callback([args, &action, file, db] {
    if (file->count() + db->count() == 0) {
      throw CLI::ValidationError("FILE", "give the data: FILE, or --db DB --run N");
    }
    action = [args] { return run_tempco(*args); };
  });
}

}  // namespace accelcal::cli
