// Plain-text tables for people: aligned columns, a header rule, nothing else.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace accelcal::cli {

class TextTable {
 public:
  enum class Align { left, right };

  TextTable& column(std::string header, Align align = Align::right);
  TextTable& row(std::vector<std::string> cells);
  void print(std::ostream& out, const std::string& indent = "  ") const;

 private:
  std::vector<std::string> headers_;
  std::vector<Align> aligns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace accelcal::cli
