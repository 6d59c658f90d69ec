// `accelcal dcc read FILE.xml`: a Digital Calibration Certificate (ours or another lab's),
// validated against the DCC 3.1.2 schema, its identification and every result with its unit
// and expanded uncertainty.
#include <fmt/format.h>

#include <iostream>
#include <string>

#include "accelcal/certificate/dcc.hpp"
#include "accelcal/certificate/dcc_json.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/io/text_table.hpp"
#include "commands.hpp"
#include "json_output.hpp"

namespace accelcal::cli {

namespace {

struct DccArgs {
  std::string file;
  std::string lang = "en";
  bool json = false;
};

std::string or_dash(const std::optional<double>& v) {
  return v ? fmt::format("{}", *v) : "—";
}

void print_header(const certificate::Dcc& d) {
  std::cout << fmt::format("{}: DCC {} (schema {})\n", d.file, d.number, d.schema_version);
  std::cout << fmt::format("  laboratory  {} ({})\n", d.laboratory, d.country);
  if (!d.customer.empty()) std::cout << fmt::format("  customer    {}\n", d.customer);
  for (const auto& i : d.items) {
    std::string ids;
    for (const auto& [name, value] : i.identifications) ids += fmt::format(", {} {}", name, value);
    std::cout << fmt::format("  item        {}, {} {}{}\n", i.name, i.manufacturer, i.model, ids);
  }
  std::cout << fmt::format("  performed   {} to {}\n", d.begin_date, d.end_date);
  if (!d.replaces.empty()) std::cout << fmt::format("  replaces    {}\n", d.replaces);
  if (!d.recalibration_date.empty()) {
    std::cout << fmt::format("  recalibrate {}\n", d.recalibration_date);
  }
  if (!d.software.empty()) std::cout << fmt::format("  software    {}\n", d.software);
}

int dcc_read(const DccArgs& a) {
  const certificate::Dcc d = certificate::read_dcc(file::read_text(a.file), a.file, a.lang);
  if (a.json) {
    print_json(certificate::dcc_json(d));
    return 0;
  }
  print_header(d);
  io::TextTable t;
  t.column("result", io::TextTable::Align::left)
      .column("value")
      .column("unit", io::TextTable::Align::left)
      .column("U")
      .column("k")
      .column("p");
  for (const auto& q : d.quantities) {
    const std::string name = q.name.empty() ? q.result : q.result + ": " + q.name;
    if (q.values.empty()) t.row({name, q.text, "", "", "", ""});
    for (const auto& v : q.values) {
      t.row({name, fmt::format("{}", v.value), v.unit, or_dash(v.expanded_uncertainty),
             or_dash(v.coverage_factor), or_dash(v.coverage_probability)});
    }
  }
  t.print(std::cout);
  return 0;
}

}  // namespace

void add_dcc_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<DccArgs>();
  CLI::App* cmd = app.add_subcommand("dcc", "Digital Calibration Certificates (PTB DCC 3.1.2)");
  cmd->require_subcommand(1);
  CLI::App* read = cmd->add_subcommand(
      "read", "Validate a DCC against the schema and print its results with their uncertainty");
  read->add_option("FILE", args->file, "The DCC (XML)")->required();
  read->add_option("--lang", args->lang, "The language of its texts, where it has it (en, zh)");
  read->add_flag("--json", args->json, "Write JSON instead of text");
  read->footer(
      "Example:\n  accelcal dcc read certificate.xml\n"
      "  accelcal dcc read tests/reference/dcc/dmm-calibration.xml --json");
  read->callback([args, &action] { action = [args] { return dcc_read(*args); }; });
}

}  // namespace accelcal::cli
