// `accelcal demo`: the seed paper [YuXiong2018] end to end, from its Table 1.
#include <fstream>

#include "accelcal/core/file.hpp"
#include "accelcal/core/version.hpp"
#include "accelcal/report/page.hpp"
#include "accelcal/report/page_json.hpp"
#include "accelcal/seed/demo.hpp"
#include "accelcal/seed/demo_json.hpp"
#include "accelcal/seed/demo_text.hpp"
#include "accelcal/seed/seed.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct DemoArgs {
  std::string data;
  std::string report = "yu-xiong-2018-report.html";
  bool json = false;
  bool force = false;
  bool report_named = false;  ///< --report was given
};

using analysis::Json;

int run_demo(const DemoArgs& a) {
  const calibration::Catalogue catalogue(catalogue_directory(""));
  const seed::SeedDemo demo = seed::seed_demo(
      a.data.empty() ? seed::table1() : io::read_tumble_csv_file(a.data), catalogue);
  // The report: the same fit and station budget as the sections below and the JSON.
  if (!a.report.empty()) {
    file::OutputOptions output;
    // The demo's own default file is its to replace; a file the user named is not.
    output.force = a.force || !a.report_named;
    if (!a.data.empty()) output.inputs.push_back(a.data);
    const Json doc = seed::seed_demo_report(
        demo, catalogue, a.data.empty() ? "the seed paper's Table 1 (Yu & Xiong 2018)" : a.data,
        version_line());
    file::write_output(a.report, report::report_html(doc), output);
  }
  if (a.json) {
    print_json(seed::seed_demo_json(demo, catalogue, a.report));
    return 0;
  }

  print_demo(std::cout, demo);
  if (!a.report.empty()) {
    std::cout << "\nThe report (results, budget, charts; open it in a browser): " << a.report
              << '\n';
  }
  return 0;
}

}  // namespace

void add_demo_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd =
      app.add_subcommand("demo", "The seed paper (Yu & Xiong 2018) end to end from its Table 1");
  cmd->add_option("--data", args->data,
                  "Read Table 1 from this file instead of the copy built into the program");
  CLI::Option* report_option = cmd->add_option(
      "--report", args->report,
      "Write the HTML report here (default yu-xiong-2018-report.html; \"\" for none)");
  cmd->add_flag("--json", args->json, "Write JSON instead of tables");
  cmd->add_flag("--force", args->force, "Replace an existing report file");
  cmd->footer(
      "Example:\n  accelcal demo\n  accelcal demo --report seed.html\n  accelcal demo --json "
      "--report \"\" > demo.json");
  cmd->callback([args, report_option, &action] {
    args->report_named = report_option->count() > 0;
    action = [args] { return run_demo(*args); };
  });
}

}  // namespace accelcal::cli
