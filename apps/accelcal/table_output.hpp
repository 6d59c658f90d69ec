// `--csv` and `--xlsx FILE`, the same for every command with tables of results: CSV of the
// first table on stdout (instead of the tables for people), a workbook of all of them in a file
// (beside whatever else the command writes).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "accelcal/io/table.hpp"

namespace accelcal::cli {

struct TableOutputArgs {
  bool csv = false;
  std::string xlsx;
  bool force = false;
  std::vector<std::string> inputs;  ///< files the command reads, never overwritten
};

/// Adds --csv (excluding `json`), --xlsx FILE and --force; `what` says what a CSV row is.
void add_table_output_options(CLI::App* cmd, TableOutputArgs& args, CLI::Option* json,
                              const std::string& what);

/// Refuses an --xlsx that would replace an input or an existing file (without --force), before
/// the command's work.
void check_table_outputs(const TableOutputArgs& args);

/// Writes the workbook when --xlsx was given, and the first table as CSV to stdout with --csv.
/// Returns whether the command's own output is replaced (--csv).
bool write_table_outputs(const TableOutputArgs& args, const std::vector<io::Table>& tables);

}  // namespace accelcal::cli
