// `accelcal allan FILE --rate-hz F`: the Allan family of a static record and its noise terms.
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "accelcal/analysis/allan.hpp"
#include "accelcal/analysis/allan_json.hpp"
#include "accelcal/analysis/tables.hpp"
#include "accelcal/io/text_table.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "quantity_option.hpp"
#include "table_output.hpp"

namespace accelcal::cli {

namespace {

using Json = nlohmann::ordered_json;

using analysis::AllanFileOptions;

struct AllanArgs : AllanFileOptions {
  bool json = false;
  TableOutputArgs tables;
};

const char* noise_name(int alpha) {
  switch (alpha) {
    case 2:
      return "white phase";
    case 1:
      return "flicker phase";
    case 0:
      return "white rate";
    case -1:
      return "flicker rate";
    default:
      return "random-walk rate";
  }
}

int run_allan(AllanArgs a) {
  a.tables.inputs = {a.file};
  check_table_outputs(a.tables);
  const analysis::AllanFileResult result = analysis::analyse_allan(a);
  for (const auto& note : result.notes) {
    std::cerr << "accelcal allan: note: " << a.file << ": " << note << '\n';
  }
  const auto& points = result.points;
  const auto& terms = result.terms;
  if (write_table_outputs(a.tables, {analysis::allan_table(result, a.unit)})) return 0;
  if (a.json) {
    print_json(analysis::allan_json(a, result));
    return 0;
  }
  std::cout << fmt::format("accelcal allan: {} ({} samples at {} Hz), {}\n\n", a.file,
                           result.samples, a.rate_hz, a.kind);
  io::TextTable t;
  t.column("tau (s)")
      .column(a.kind)
      .column("68 % low")
      .column("68 % high")
      .column("edf")
      .column("noise (alpha)", io::TextTable::Align::left)
      .column("terms");
  for (const auto& p : points) {
    t.row({fmt::format("{:.6g}", p.tau_s), fmt::format("{:.4g}", p.deviation),
           p.ci_low ? fmt::format("{:.4g}", *p.ci_low) : "—",
           p.ci_high ? fmt::format("{:.4g}", *p.ci_high) : "—", fmt::format("{:.3g}", p.edf),
           fmt::format("{} ({:+d}, {})", noise_name(p.noise_alpha), p.noise_alpha, p.noise_source),
           std::to_string(p.n)});
  }
  t.print(std::cout);
  if (!terms.empty()) {
    std::cout << "\nNoise terms (from the overlapping ADEV)\n";
    for (const auto& nt : terms) {
      std::cout << fmt::format("  {}: {:.4g} ± {:.2g} {} (read at tau = {:.4g} s, slope {:+.2f})\n",
                               nt.name, nt.value, nt.std_uncertainty, nt.unit_note, nt.tau_s,
                               nt.slope);
    }
  }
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
