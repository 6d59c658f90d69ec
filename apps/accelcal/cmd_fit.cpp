// `accelcal fit FILE`: the static model fitted to every run of a tumble data file, or to a
// stored run (--db --run); its options.
#include "cmd_fit.hpp"

namespace accelcal::cli {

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
  add_catalogue_option(cmd, args->catalogue);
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
