// Plain-text tables for people, as the CLI prints them: aligned columns, a header rule, nothing
// else. (io::Table is the same results for machines: CSV and worksheets.)
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace accelcal::io {

class TextTable {
 public:
  enum class Align { left, right };

  TextTable& column(std::string header, Align align = Align::right);
  /// Appends a row; throws accelcal::Error when it has not one cell per column.
  TextTable& row(std::vector<std::string> cells);
  void print(std::ostream& out, const std::string& indent = "  ") const;

 private:
  std::vector<std::string> headers_;
  std::vector<Align> aligns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace accelcal::io
