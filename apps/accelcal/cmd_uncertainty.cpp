// `accelcal uncertainty MODEL.toml`: a measurement model file through the GUM and Monte Carlo.
#include <unistd.h>

#include <cstdint>
#include <cstdio>

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/calibration.hpp"
#include "accelcal/analysis/uncertainty_text.hpp"
#include "commands.hpp"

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
  uncertainty::MonteCarloOptions mc;  ///< with --mc or --mc-adaptive
  bool monte_carlo = false;
};

// A one-line progress indicator on a terminal; nothing when stderr is a file or pipe.
std::function<void(double)> progress_indicator() {
  if (isatty(STDERR_FILENO) == 0) return {};
  return [](double fraction) {
    std::fprintf(stderr, "\r  Monte Carlo: %3.0f %%", 100.0 * fraction);
    std::fflush(stderr);
  };
}

int run_uncertainty(const UncertaintyArgs& a) {
  const uncertainty::ModelFile model = uncertainty::read_model_file(a.file);
  uncertainty::PropagationOptions options = model.options;
  if (a.coverage) {
    options.coverage_probability = *a.coverage;
    options.coverage_factor.reset();
  }
  if (a.k) options.coverage_factor = *a.k;
  if (a.order) options.order = *a.order;
  if (a.fractional_dof) options.truncate_dof = false;
  if (a.sort == "share") options.sort = uncertainty::PropagationOptions::Sort::share;
  if (a.sort == "file") options.sort = uncertainty::PropagationOptions::Sort::file;

  std::optional<uncertainty::MonteCarloOptions> mo;
  if (a.monte_carlo) {
    mo = a.mc;
    if (mo->adaptive) mo->trials = 0;
    mo->coverage_probability = options.coverage_probability;
    mo->progress = progress_indicator();
  }
  const analysis::ModelEvaluation e = analysis::evaluate_model(model, options, mo);
  if (mo && mo->progress) std::fprintf(stderr, "\r%30s\r", "");
  const auto& result = e.guf;
  const auto& mc = e.monte_carlo;
  if (a.json) {
    auto j = analysis::propagation_json(model, options, result);
    if (mc) j["monte_carlo"] = analysis::monte_carlo_json(*mc);
    print_json(j);
  } else {
    analysis::print_propagation(std::cout, model, options, result);
    if (mc) analysis::print_monte_carlo(std::cout, result, *mc);
  }
  return mc && !mc->usable ? 1 : 0;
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
  auto* mc = cmd->add_option("--mc", args->mc.trials,
                             "Also run Monte Carlo (JCGM 101) with this many trials, e.g. 1000000");
  auto* adaptive = cmd->add_flag("--mc-adaptive", args->mc.adaptive,
                                 "Also run adaptive Monte Carlo (JCGM 101 7.9) until --digits are "
                                 "stable");
  mc->excludes(adaptive);
  cmd->add_option("--digits", args->mc.digits,
                  "Significant digits of u for adaptive Monte Carlo and validation (default 2)")
      ->check(CLI::Range(1, 6));
  cmd->add_option("--seed", args->mc.seed,
                  "Random seed; the same seed gives the same numbers (default 1)");
  cmd->add_option("--threads", args->mc.threads, "Threads for Monte Carlo (default: all cores)")
      ->check(CLI::Range(1u, 1024u));
  cmd->add_option("--mc-max", args->mc.max_trials,
                  "Cap on adaptive Monte Carlo trials (default 50000000)")
      ->check(CLI::Range(std::uint64_t{20000}, std::uint64_t{2'000'000'000}));
  cmd->add_flag("--json", args->json, "Write JSON (docs/json.md) instead of tables");
  cmd->footer(
      "Example:\n"
      "  accelcal uncertainty examples/uncertainty/gum-h1-end-gauge.toml\n"
      "  accelcal uncertainty examples/uncertainty/jcgm101-9.3-mass.toml --order 2 --json\n"
      "  accelcal uncertainty examples/yu-xiong-2018/k1-proper.toml --mc 1000000 --seed 7\n"
      "  accelcal uncertainty examples/uncertainty/jcgm101-9.3-mass.toml --mc-adaptive --digits 2");
  cmd->callback([args, &action, mc, adaptive] {
    args->monte_carlo = mc->count() + adaptive->count() > 0;
    action = [args] { return run_uncertainty(*args); };
  });
}

}  // namespace accelcal::cli
