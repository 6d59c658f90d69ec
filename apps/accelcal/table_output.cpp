#include "table_output.hpp"

#include <iostream>

#include "accelcal/core/file.hpp"
#include "accelcal/spreadsheet/xlsx.hpp"

namespace accelcal::cli {

namespace {

file::OutputOptions output_options(const TableOutputArgs& a) {
  file::OutputOptions o;
  o.force = a.force;
  o.inputs = a.inputs;
  return o;
}

}  // namespace

void add_table_output_options(CLI::App* cmd, TableOutputArgs& args, CLI::Option* json,
                              const std::string& what) {
  cmd->add_flag("--csv", args.csv, "Write CSV instead of tables: " + what + " (docs/json.md, CSV)")
      ->excludes(json);
  cmd->add_option("--xlsx", args.xlsx,
                  "Also write the tables to this Excel workbook (.xlsx), units in the header row");
  cmd->add_flag("--force", args.force, "Replace an existing --xlsx file");
}

void check_table_outputs(const TableOutputArgs& args) {
  if (!args.xlsx.empty()) file::check_output(args.xlsx, output_options(args));
}

bool write_table_outputs(const TableOutputArgs& args, const std::vector<io::Table>& tables) {
  if (!args.xlsx.empty()) spreadsheet::write_xlsx(args.xlsx, tables, output_options(args));
  if (args.csv && !tables.empty()) std::cout << io::to_csv(tables.front());
  return args.csv;
}

}  // namespace accelcal::cli
