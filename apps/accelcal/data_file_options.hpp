// The options every command that reads a tumble data file takes: how the file is written
// (encoding, separator, decimal comma), and the reader's notes printed where people see them.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "accelcal/io/csv.hpp"
#include "accelcal/io/tumble_data.hpp"

namespace accelcal::cli {

struct DataFileOptions {
  std::string encoding;
  std::string delimiter;  ///< "", ",", ";", "tab" (or a tab character)
  bool decimal_comma = false;
  std::string columns;  ///< "Spannung=output_V,Winkel=angle_deg"

  /// The dialect; throws accelcal::Error for a separator it does not know.
  io::CsvDialect dialect() const;
};

void add_data_file_options(CLI::App* cmd, DataFileOptions& o);

/// Reads `path` as tumble data and prints the reader's notes to stderr, each as
/// "accelcal COMMAND: note: ...".
io::TumbleData read_data_file(const std::string& path, const DataFileOptions& o,
                              const std::string& command);

}  // namespace accelcal::cli
