#include "data_file_options.hpp"

#include <iostream>

#include "accelcal/core/error.hpp"

namespace accelcal::cli {

io::CsvDialect DataFileOptions::dialect() const {
  io::CsvDialect d;
  d.encoding = encoding;
  d.decimal_comma = decimal_comma;
  if (delimiter == "," || delimiter == ";") {
    d.delimiter = delimiter[0];
  } else if (delimiter == "tab" || delimiter == "\t") {
    d.delimiter = '\t';
  } else if (!delimiter.empty()) {
    throw Error("--delimiter '" + delimiter + "': give ',', ';' or tab");
  }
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
