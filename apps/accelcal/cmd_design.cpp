// `accelcal design SPEC.toml`: the cheapest campaign that reaches the spec's target
// uncertainties, the front of U against station time, the targets no design reaches and what
// stops them; with --verify N the design run N times on the simulated station.
#include <fmt/format.h>
#include <unistd.h>

#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/design/design.hpp"
#include "accelcal/design/design_json.hpp"
#include "accelcal/design/design_text.hpp"
#include "accelcal/design/spec.hpp"
#include "accelcal/design/verify.hpp"
#include "commands.hpp"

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
  const bool chosen = design::print_design_result(std::cout, spec, r, verified);
  if (chosen && !a.write_plan.empty()) std::cout << "\nPlan written to " << a.write_plan << '\n';
  return chosen ? 0 : 1;
}

}  // namespace

void add_design_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<DesignArgs>();
  CLI::App* cmd = app.add_subcommand(
      "design", "The cheapest campaign that reaches target uncertainties (docs/design.md)");
  cmd->add_option("SPEC", args->spec, "Design specification (TOML, docs/design.md)")->required();
  add_catalogue_option(cmd, args->catalogue);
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
