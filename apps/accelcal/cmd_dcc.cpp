// `accelcal dcc read FILE.xml`: a Digital Calibration Certificate (ours or another lab's),
// validated against the DCC 3.1.2 schema, its identification and every result with its unit
// and expanded uncertainty.
#include "accelcal/certificate/dcc.hpp"
#include "accelcal/certificate/dcc_json.hpp"
#include "accelcal/certificate/dcc_text.hpp"
#include "accelcal/core/file.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct DccArgs {
  std::string file;
  std::string lang = "en";
  bool json = false;
};

int dcc_read(const DccArgs& a) {
  const certificate::Dcc d = certificate::read_dcc(file::read_text(a.file), a.file, a.lang);
  if (a.json) {
    print_json(certificate::dcc_json(d));
    return 0;
  }
  certificate::print_dcc(std::cout, d);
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
