#include <iostream>
#include <optional>
#include <string>

#include "commands.hpp"
#include "uncertainty_output.hpp"

namespace accelcal::cli {

namespace {

struct UncertaintyArgs {
  std::string file;
  std::optional<double> coverage;
  std::optional<double> k;
  std::optional<int> order;
  bool fractional_dof = false;
  std::string sort;
  bool json = false;
};

int run_uncertainty(const UncertaintyArgs& a) {
  const uncertainty::ModelFile model = uncertainty::read_model_file(a.file);
  uncertainty::PropagationOptions options = model.options;
  if (a.coverage) {
    options.coverage_probability = *a.coverage;
    options.coverage_factor.reset();
  }
  if (a.k)
    options.coverage_factor = *a.k;
  if (a.order)
    options.order = *a.order;
  if (a.fractional_dof)
    options.truncate_dof = false;
  if (a.sort == "share")
    options.sort = uncertainty::PropagationOptions::Sort::share;
  if (a.sort == "file")
    options.sort = uncertainty::PropagationOptions::Sort::file;

  const auto result = uncertainty::propagate(model.inputs, model.correlations, model.function(),
                                             model.output_names(), model.output_units(), options);
  if (a.json) {
    std::cout << propagation_json(model, options, result).dump(2) << '\n';
  } else {
    print_propagation(std::cout, model, options, result);
  }
  return 0;
}

}  // namespace

void add_uncertainty_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<UncertaintyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "uncertainty", "Propagate uncertainty through a measurement model file (GUM, JCGM 100)");
  cmd->add_option("MODEL", args->file, "Measurement model, TOML (docs/uncertainty-file.md)")
      ->required();
  auto* p = cmd->add_option("--coverage", args->coverage,
                            "Coverage probability p for k from Student t (default: the file's, "
                            "else 0.95)");
  auto* k = cmd->add_option("--k", args->k, "A fixed coverage factor instead, e.g. 2");
  p->excludes(k);
  cmd->add_option("--order", args->order, "1: first order; 2: add second-order terms")
      ->check(CLI::IsMember({1, 2}));
  cmd->add_flag("--fractional-dof", args->fractional_dof,
                "Look up t at the fractional nu_eff instead of truncating it");
  cmd->add_option("--sort", args->sort, "Budget rows in file order or by share")
      ->check(CLI::IsMember({"file", "share"}));
  cmd->add_flag("--json", args->json, "Write JSON (docs/json.md) instead of tables");
  cmd->footer(
      "Example:\n"
      "  accelcal uncertainty examples/uncertainty/gum-h1-end-gauge.toml\n"
      "  accelcal uncertainty examples/uncertainty/jcgm101-9.3-mass.toml --order 2 --json");
  cmd->callback([args, &action] { action = [args] { return run_uncertainty(*args); }; });
}

}  // namespace accelcal::cli
