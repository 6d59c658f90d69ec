// `accelcal allan FILE --rate-hz F`: the Allan family of a static record and its noise terms.
#include <nlohmann/json.hpp>

#include "accelcal/analysis/allan.hpp"
#include "accelcal/analysis/allan_json.hpp"
#include "accelcal/analysis/allan_text.hpp"
#include "accelcal/analysis/tables.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

using Json = nlohmann::ordered_json;

using analysis::AllanFileOptions;

struct AllanArgs : AllanFileOptions {
  bool json = false;
  TableOutputArgs tables;
};

int run_allan(AllanArgs a) {
  a.tables.inputs = {a.file};
  check_table_outputs(a.tables);
  const analysis::AllanFileResult result = analysis::analyse_allan(a);
  for (const auto& note : result.notes) {
    std::cerr << "accelcal allan: note: " << a.file << ": " << note << '\n';
  }
  if (write_table_outputs(a.tables, {analysis::allan_table(result, a.unit)})) return 0;
  if (a.json) {
    print_json(analysis::allan_json(a, result));
    return 0;
  }
  analysis::print_allan(std::cout, a, result);
  return 0;
}

}  // namespace

void add_allan_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<AllanArgs>();
  CLI::App* cmd =
      app.add_subcommand("allan", "Allan, modified Allan and total deviation of a static record");
  cmd->add_option("FILE", args->file, "CSV (a column) or raw little-endian float64 (.bin, .f64)")
      ->required();
  cmd->add_option("--rate-hz", args->rate_hz, "Sampling rate, Hz (or with a unit: 1 kHz)")
      ->transform(in_unit("Hz", "--rate-hz"))
      ->required();
  cmd->add_option("--column", args->column,
                  "CSV column (default: the first that is not time: t, time, time_s, ...)");
  cmd->add_option("--unit", args->unit, "The record's unit, for the noise terms (e.g. V)");
  cmd->add_option("--kind", args->kind, "oadev (default), mdev or totdev")
      ->check(CLI::IsMember({"oadev", "mdev", "totdev"}));
  cmd->add_option("--taus", args->taus, "octave (default), decade, all, or a list of tau in s");
  cmd->add_option("--format", args->format, "auto (by extension), csv or binary")
      ->check(CLI::IsMember({"auto", "csv", "binary"}));
  cmd->add_option("--noise-alpha", args->noise_alpha,
                  "Noise type for the confidence intervals at every tau, as alpha of S_y ~ f^alpha "
                  "(2 white phase, 1 flicker phase, 0 white rate, -1 flicker rate, -2 random-walk "
                  "rate); default: identified at each tau from the data")
      ->check(CLI::Range(-2, 2));
  auto* json = cmd->add_flag("--json", args->json, "Write JSON instead of tables");
  add_table_output_options(cmd, args->tables, json, "one row per tau");
  cmd->footer(
      "Example:\n"
      "  accelcal allan examples/allan/static-100hz.csv --rate-hz 100\n"
      "  accelcal allan examples/allan/static-100hz.f64 --rate-hz 100 --kind totdev --taus decade "
      "--json");
  cmd->callback([args, &action] { action = [args] { return run_allan(*args); }; });
}

}  // namespace accelcal::cli
