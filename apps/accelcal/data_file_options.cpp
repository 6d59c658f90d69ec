#include "data_file_options.hpp"

#include <iostream>

namespace accelcal::cli {

io::CsvDialect DataFileOptions::dialect() const {
  io::CsvDialect d;
  d.encoding = encoding;
  d.decimal_comma = decimal_comma;
  d.delimiter = io::parse_delimiter(delimiter, "--delimiter");
  d.columns = io::parse_column_renames(columns, "--columns");
  d.validate();
  return d;
}

void add_data_file_options(CLI::App* cmd, DataFileOptions& o) {
  cmd->add_option(
      "--encoding", o.encoding,
      "The data file's character encoding if not UTF-8 (an iconv name: gbk, latin1, ...)");
  cmd->add_option("--delimiter", o.delimiter,
                  "The data file's field separator: ',', ';' or tab (default: told from the "
                  "header line)");
  cmd->add_option("--columns", o.columns,
                  "Read the file's columns under the names accelcal knows, e.g. "
                  "'Spannung=output_V,Winkel=angle_deg' (docs/formats.md)");
  cmd->add_flag("--decimal-comma", o.decimal_comma,
                "Numbers have a decimal comma (0,1234); implied when fields are separated by "
                "';' or a tab");
}

io::TumbleData read_data_file(const std::string& path, const DataFileOptions& o,
                              const std::string& command) {
  io::TumbleData data = io::read_tumble_csv_file(path, o.dialect());
  for (const auto& note : data.notes) {
    std::cerr << "accelcal " << command << ": note: " << path << ": " << note << '\n';
  }
  return data;
}

}  // namespace accelcal::cli
