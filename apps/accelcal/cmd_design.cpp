// `accelcal design SPEC.toml`: the cheapest campaign that reaches the spec's target
// uncertainties, the front of U against station time, the targets no design reaches and what
// stops them; with --verify N the design run N times on the simulated station.
#include <fmt/format.h>
#include <unistd.h>

#include <iostream>
#include <optional>
#include <string>

#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/design/design.hpp"
#include "accelcal/design/design_json.hpp"
#include "accelcal/design/spec.hpp"
#include "accelcal/design/verify.hpp"
#include "accelcal/io/text_table.hpp"
#include "commands.hpp"
#include "json_output.hpp"

namespace accelcal::cli {

namespace {

struct DesignArgs {
  std::string spec;
  std::string catalogue;
  std::string write_plan;
  std::size_t verify = 0;
  std::uint64_t seed = 1;
  bool json = false;
  bool force = false;
};

// K1 also in ppm of the unit's expected value, which is how targets for it are usually set.
std::string with_ppm(double v, const design::Prediction& p, const design::DesignSpec& spec) {
  std::string s = fmt::format("{:.4g}", v);
  if (p.coefficient == model::Coefficient::k1) {
    s += fmt::format(" ({:.3g} ppm)", design::k1_ppm(v, spec));
  }
  return s;
}

void print_design(const design::Design& d, const design::DesignSpec& spec) {
  std::cout << fmt::format(
      "  mounting    {}\n  positions   {} ({} deg)\n  readings    {} a position, {} run{}\n  DMM   "
      "      {} {} at "
      "{:g} "
      "NPLC\n  resistor    {}\n  level       {}\n  encoder     {}\n  time        {:.1f} min at the "
      "station ({:.1f} min a run)\n  fitted      {}\n\n",
      d.settings.mounting ? std::string(model::code(*d.settings.mounting)) : "the plan's",
      d.position_set, fmt::join(d.positions_deg, ", "), d.samples, d.runs, d.runs == 1 ? "" : "s",
      d.settings.dmm_range, d.settings.dmm_interval, d.settings.nplc, d.settings.resistor_name,
      d.settings.level_name, d.settings.encoder_name, d.total_time_s / 60.0, d.run_time_s / 60.0,
      fmt::join(d.fitted_terms, ", "));
  io::TextTable t;
  t.column("coefficient", io::TextTable::Align::left)
      .column("u systematic")
      .column("u random/run")
      .column("k")
      .column("U predicted")
      .column("target")
      .column("met", io::TextTable::Align::left)
      .column("largest systematic component", io::TextTable::Align::left)
      .column("unit", io::TextTable::Align::left);
  for (const auto& p : d.predictions) {
    t.row({p.name, fmt::format("{:.3g}", p.u_systematic), fmt::format("{:.3g}", p.u_random_run),
           fmt::format("{:.2f}", p.coverage_factor), with_ppm(p.expanded, p, spec),
           with_ppm(p.target, p, spec), p.met() ? "yes" : "no",
           fmt::format("{} ({:.3g})", p.dominant.name, p.dominant.std_uncertainty), p.unit});
  }
  t.print(std::cout);
}

void print_pareto(const design::DesignResult& r) {
  std::cout << "\nU against station time (each line cheaper than the next and further from the "
               "targets; worst U/target over the targets)\n";
  io::TextTable t;
  t.column("time (min)")
      .column("worst U/target")
      .column("positions", io::TextTable::Align::left)
      .column("readings")
      .column("runs")
      .column("DMM", io::TextTable::Align::left)
      .column("resistor", io::TextTable::Align::left);
  for (const auto& d : r.pareto) {
    t.row({fmt::format("{:.1f}", d.total_time_s / 60.0), fmt::format("{:.3f}", d.worst_ratio()),
           d.position_set, std::to_string(d.samples), std::to_string(d.runs),
           fmt::format("{} {} {:g} NPLC", d.settings.dmm_range, d.settings.dmm_interval,
                       d.settings.nplc),
           d.settings.resistor_name});
  }
  t.print(std::cout);
}

void print_verification(const design::VerifyResult& v) {
  std::cout << fmt::format(
      "\nChecked by simulation: {} campaigns on the simulated station, instruments drawn from "
      "their specifications\n",
      v.campaigns);
  io::TextTable t;
  t.column("coefficient", io::TextTable::Align::left)
      .column("mean error")
      .column("spread (s)")
      .column("u predicted")
      .column("coverage of predicted U")
      .column("coverage of stated U")
      .column("unit", io::TextTable::Align::left);
  for (const auto& c : v.coefficients) {
    t.row(
        {c.name, fmt::format("{:.3g}", c.mean_error), fmt::format("{:.3g}", c.spread),
         fmt::format("{:.3g}", c.predicted_u),
         fmt::format("{:.3f} ± {:.3f} ({} of {})", c.coverage, c.coverage_u, c.within, v.campaigns),
         fmt::format("{:.3f}", c.coverage_stated), c.unit});
  }
  t.print(std::cout);
  std::cout << fmt::format(
      "  (U is meant to cover {:g} %; ± is the binomial standard uncertainty of the fraction)\n",
      v.coverage_probability * 100.0);
}

int run_design(const DesignArgs& a) {
  const file::OutputOptions out{a.force, {a.spec}};
  if (!a.write_plan.empty()) file::check_output(a.write_plan, out);
  const design::DesignSpec spec = design::read_design_spec(a.spec);
  const calibration::Catalogue catalogue(catalogue_directory(a.catalogue));
  const design::DesignResult r = design::design_campaign(spec, catalogue);
  std::optional<design::VerifyResult> verified;
  if (r.chosen && !a.write_plan.empty()) {
    file::write_output(a.write_plan, design::plan_text(spec, *r.chosen), out);
  }
  if (r.chosen && a.verify > 0) {
    design::VerifyOptions o;
    o.campaigns = a.verify;
    o.seed = a.seed;
    if (isatty(2)) {
      o.progress = [](std::size_t done, std::size_t total) {
        if (done % std::max<std::size_t>(1, total / 20) == 0 || done == total) {
          std::cerr << fmt::format("\rverify: {} of {} campaigns", done, total)
                    << (done == total ? "\n" : "") << std::flush;
        }
      };
    }
    verified = design::verify_design(spec, *r.chosen, catalogue, o);
  }
  if (a.json) {
    print_json(design::result_json(spec, r, verified));
    return r.usable() ? 0 : 1;
  }
  std::cout << "accelcal design: " << spec.file << (spec.title.empty() ? "" : "\n  " + spec.title)
            << "\n  station: " << spec.plan_file << "; " << r.candidates
            << " candidate designs evaluated\n";
  for (const auto& n : r.notes) std::cout << "  left out: " << n << '\n';
  for (const auto& u : r.unreachable) std::cout << "\n" << u.message << '\n';
  if (!r.chosen) {
    std::cout << "\nNo design: " << r.reason << '\n';
    if (!r.pareto.empty()) print_pareto(r);
    return 1;
  }
  std::cout << "\nThe cheapest design that meets every target\n";
  print_design(*r.chosen, spec);
  print_pareto(r);
  if (verified) print_verification(*verified);
  if (!a.write_plan.empty()) std::cout << "\nPlan written to " << a.write_plan << '\n';
  return 0;
}

}  // namespace

void add_design_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<DesignArgs>();
  CLI::App* cmd = app.add_subcommand(
      "design", "The cheapest campaign that reaches target uncertainties (docs/design.md)");
  cmd->add_option("SPEC", args->spec, "Design specification (TOML, docs/design.md)")->required();
  cmd->add_option("--catalogue", args->catalogue, "Instrument catalogue directory");
  cmd->add_option("--write-plan", args->write_plan,
                  "Write the chosen design as a plan file that `accelcal run` executes");
  cmd->add_option("--verify", args->verify,
                  "Run the design N times on the simulated station and report the coverage")
      ->check(CLI::Range(2, 100000));
  cmd->add_option("--seed", args->seed, "Seed of the simulated campaigns (default 1)");
  cmd->add_flag("--force", args->force, "Replace an existing --write-plan file");
  cmd->add_flag("--json", args->json, "Write JSON instead of tables");
  cmd->footer(
      "Example:\n"
      "  accelcal design examples/design/seed-k1-k0.toml --verify 200 --write-plan design.toml\n"
      "Exit status 1 when no design meets every target (the limiting component is named).");
  cmd->callback([args, &action] { action = [args] { return run_design(*args); }; });
}

}  // namespace accelcal::cli
