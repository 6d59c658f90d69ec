#include "accelcal/io/table.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

#include "accelcal/core/error.hpp"

namespace accelcal::io {

namespace {

// [RFC4180] §2: a field with a comma, a quote or a line end is quoted, its quotes doubled.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

struct CellText {
  std::string operator()(std::monostate) const { return {}; }
  // fmt's shortest round-trip form: every digit the JSON has, read back equal.
  std::string operator()(double v) const { return fmt::format("{}", v); }
  std::string operator()(const std::string& s) const { return field(s); }
};

std::string line(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? "," : "") + cells[i];
  return s + "\n";
}

}  // namespace

void Table::add_row(std::vector<TableCell> cells) {
  if (cells.size() != columns.size()) {
    throw Error(fmt::format("table '{}': a row of {} cells, where the table has {} columns", name,
                            cells.size(), columns.size()));
  }
  rows.push_back(std::move(cells));
}

std::string header_with_unit(const TableColumn& c) {
  const std::string& label = c.label.empty() ? c.key : c.label;
  return c.unit.empty() ? label : label + " (" + c.unit + ")";
}

std::string to_csv(const Table& t) {
  std::vector<std::string> header;
  for (const auto& c : t.columns) header.push_back(field(c.key));
  std::string out = line(header);
  for (const auto& r : t.rows) {
    std::vector<std::string> cells;
    for (const auto& c : r) cells.push_back(std::visit(CellText{}, c));
    out += line(cells);
  }
  return out;
}

}  // namespace accelcal::io
