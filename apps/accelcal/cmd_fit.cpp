
#include "accelcal/analysis/calibration.hpp"
#include "accelcal/analysis/calibration_json.hpp"
#include "accelcal/analysis/fit_text.hpp"
#include "accelcal/analysis/tables.hpp"
#include "accelcal/calibration/plan.hpp"
#include "accelcal/campaign/stored_report_json.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct FitArgs {
  std::string file;
  std::optional<double> resistance_ohm;
  std::optional<double> level_angle_rad;
  GravityArgs gravity;
  std::optional<std::string> mounting;
  double angle_tolerance_deg = 1e-3;
  std::string method = "auto";
  std::string terms;
  std::string plan;
  std::string catalogue;
  std::string db;
  std::optional<long> run;
  bool partial = false;  ///< a stored run's complete tumbles only (a run still going)
  bool json = false;
  TableOutputArgs tables;
  DataFileOptions file_options;
};

using analysis::FitMethod;
using analysis::FitOptions;
using analysis::FitResult;

// The settings given on the command line over `settings` (a plan's, or the defaults); each one
// that replaces a plan's is named in `overrides`.
void apply_options(const FitArgs& a, FitOptions& settings, bool from_plan,
                   std::vector<std::string>& overrides) {
  auto note = [&](const char* what) {
    if (from_plan) overrides.push_back(what);
  };
  if (a.resistance_ohm) {
    settings.resistance_ohm = a.resistance_ohm;
    note("--resistance-ohm");
  }
  if (a.level_angle_rad) {
    settings.options.level_angle_rad = *a.level_angle_rad;
    note("--level-angle-rad");
  }
  if (a.mounting) {
    settings.options.mounting = *model::parse_mounting(*a.mounting);  // checked by the option
    note("--mounting");
  }
  if (const auto g = gravity_of(a.gravity)) {
    settings.gravity = *g;
    note(a.gravity.latitude_deg ? "--latitude-deg"
         : a.gravity.gravity_g  ? "--gravity-g"
                                : "--gravity-m-s2");
  }
  settings.options.angle_tolerance_deg = a.angle_tolerance_deg;
  settings.method = a.method == "four-point"   ? FitMethod::four_point
                    : a.method == "n-position" ? FitMethod::n_position
                                               : FitMethod::automatic;
  if (!a.terms.empty()) settings.terms = fit::parse_terms(a.terms);
}

// A stored run's fit (campaign::stored_fit) under its plan and the options given over it, each
// option that replaces the plan's said on standard error.
campaign::StoredFit fit_stored_run(const FitArgs& a, const calibration::Catalogue& catalogue) {
  const store::Store db(a.db, store::Access::existing);
  std::vector<std::string> overrides;
  campaign::StoredFitOptions o;
  o.partial = a.partial;
  o.override_plan = a.plan;
  o.adjust = [&](FitOptions& settings) {
    apply_options(a, settings, settings.plan != nullptr, overrides);
  };
  campaign::StoredFit f = campaign::stored_fit(db, *a.run, catalogue, o);
  if (a.partial) std::cerr << "accelcal fit: " << campaign::preliminary_text(*a.run, f);
  if (f.run->plan_overridden) overrides.insert(overrides.begin(), "--plan " + a.plan);
  for (const auto& w : overrides) {
    std::cerr << "accelcal fit: " << w << " given: it replaces the stored plan's\n";
  }
  return f;
}

// The tables (or the JSON, or the table files) of a fit.
int print_fit(const FitArgs& a, const io::TumbleData& data,
              const analysis::CalibrationResult& result, const analysis::Json& document) {
  const bool csv = write_table_outputs(a.tables, {analysis::fit_table(result.fit)});
  if (!csv && a.json) print_json(document);
  if (!csv && !a.json) analysis::print_calibration_fit(std::cout, data, result, a.method);
  return result.usable() ? 0 : 1;
}

int run_fit(FitArgs a) {
  a.tables.inputs = {a.file, a.plan, a.db};
  check_table_outputs(a.tables);
  const calibration::Catalogue catalogue(catalogue_directory(a.catalogue));
  if (!a.db.empty()) {
    const campaign::StoredFit f = fit_stored_run(a, catalogue);
    return print_fit(a, f.run->data, f.analysis, f.document);
  }
  std::optional<calibration::Plan> plan;
  if (!a.plan.empty()) plan = calibration::read_plan(a.plan, catalogue);
  const io::TumbleData data = read_data_file(a.file, a.file_options, "fit");
  analysis::AnalysisOptions o;
  if (plan) analysis::use_plan(o.fit, *plan);
  o.keep_fit_settings = true;
  std::vector<std::string> none;  // a data file's plan is never overridden (the options check)
  apply_options(a, o.fit, false, none);
  const analysis::CalibrationResult result = analysis::analyse(data, plan ? &*plan : nullptr, o);
  return print_fit(a, data, result, analysis::fit_document(data, result));
}

}  // namespace

void add_fit_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<FitArgs>();
  CLI::App* cmd = app.add_subcommand(
      "fit", "Fit the static model to every run of a tumble data file (four-point or N-position)");
  auto* file =
      cmd->add_option("FILE", args->file, "Tumble data, long or wide form CSV (docs/formats.md)");
  auto* db = cmd->add_option("--db", args->db, "Run database: fit a stored run instead of a file");
  auto* run = cmd->add_option("--run", args->run, "The stored run to fit (with --db)");
  db->needs(run);
  run->needs(db);
  file->excludes(db);
  cmd->add_flag("--partial", args->partial,
                "With --db: fit the run's complete tumbles only, while it is still measured or "
                "after an interruption (preliminary results)")
      ->needs(db);
  auto* plan = cmd->add_option(
      "--plan", args->plan,
      "Test plan, TOML (docs/plan-file.md): the coefficients' uncertainty then comes from the "
      "station's instruments through the uncertainty engine, and R, theta0, g and the mounting "
      "from the plan. A stored run (--db) uses the plan stored with it unless this is given");
  cmd->add_option("--catalogue", args->catalogue,
                  "Instrument catalogue for the plan (default: $ACCELCAL_CATALOGUE, else the "
                  "project's catalogue/)");
  auto* r = cmd->add_option("--resistance-ohm", args->resistance_ohm,
                            "Sampling resistor R in ohm (500, or with a unit: 500Ω, 0.5 kOhm); "
                            "required when the outputs are voltages")
                ->transform(in_unit("ohm", "--resistance-ohm"));
  auto* t0 = cmd->add_option("--level-angle-rad", args->level_angle_rad,
                             "Base level angle theta0 in rad, or with a unit such as urad or "
                             "arcsec (default 0)")
                 ->transform(in_unit("rad", "--level-angle-rad"));
  const GravityOptions g = add_gravity_options(*cmd, args->gravity);
  auto* mounting =
      cmd->add_option("--mounting", args->mounting,
                      "oa: output axis along the head axis (default); pa: pendulous axis")
          ->check(CLI::IsMember({"oa", "pa"}));
  cmd->add_option("--angle-tolerance-deg", args->angle_tolerance_deg,
                  "How far a recorded angle may be from 0/90/180/270 deg (default 0.001)")
      ->transform(in_unit("deg", "--angle-tolerance-deg"));
  cmd->add_option("--method", args->method,
                  "auto (default): N-position least squares for runs of 8 or more positions or "
                  "in both mountings, else the four-point closed form; or four-point, n-position")
      ->check(CLI::IsMember({"auto", "four-point", "n-position"}));
  cmd->add_option(
      "--terms", args->terms,
      "N-position terms from K1, K0, K2, K3, delta_o, Kip, Kpp (oa) and delta_p, Kio, Koo (pa), "
      "e.g. K1,K0,K2,K3,delta_o (default: the largest identifiable set)");
  auto* json = cmd->add_flag("--json", args->json, "Write JSON (docs/json.md) instead of tables");
  add_table_output_options(cmd, args->tables, json,
                           "one row per run and coefficient with value, u, U, k and unit");
  add_data_file_options(cmd, args->file_options);
  cmd->footer(
      "Example:\n"
      "  accelcal fit examples/yu-xiong-2018/table1.csv --resistance-ohm 500\n"
      "  accelcal fit examples/long-form/sn1042.csv --resistance-ohm 500Ω --level-angle-rad 2.1e-5 "
      "--json\n"
      "  accelcal fit examples/long-form/sn5005-both-mountings.csv --resistance-ohm 500\n"
      "  accelcal fit examples/yu-xiong-2018/table1.csv --plan examples/yu-xiong-2018/plan.toml\n"
      "  accelcal fit examples/yu-xiong-2018/table1.csv --plan examples/yu-xiong-2018/plan.toml "
      "--xlsx table1-fit.xlsx\n"
      "  accelcal fit --db lab.db --run 1          # under the plan stored with the run");
  cmd->callback([args, &action, plan, file, r, t0, g, mounting] {
    if (args->file.empty() && args->db.empty()) {
      throw CLI::ValidationError("FILE", "give a tumble data file, or --db DB --run ID");
    }
    // A file's plan supplies R, theta0, g and the mounting; a stored run's may be overridden.
    for (auto* o : {r, t0, g.m_s2, g.g, g.latitude, mounting}) {
      if (file->count() > 0 && plan->count() > 0 && o->count() > 0)
        throw CLI::ValidationError(
            o->get_name(), "--plan excludes " + o->get_name() + ": a data file's plan gives it");
    }
    action = [args] { return run_fit(*args); };
  });
}

}  // namespace accelcal::cli
