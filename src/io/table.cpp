#include "accelcal/io/table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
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

// A cell as text: for CSV (quoted where RFC 4180 asks) or for people (as it is).
struct CellText {
  bool csv = true;
  std::string operator()(std::monostate) const { return {}; }
  // fmt's shortest round-trip form: every digit the JSON has, read back equal.
  std::string operator()(double v) const { return fmt::format("{}", v); }
  std::string operator()(const std::string& s) const { return csv ? field(s) : s; }
};

std::string line(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? "," : "") + cells[i];
  return s + "\n";
}

// Display width of UTF-8 text: counts code points, not bytes (the tables use µ, θ, δ, ²).
std::size_t display_width(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

void pad(std::ostream& out, const std::string& text, std::size_t width, Align align) {
  const std::size_t fill = width - std::min(width, display_width(text));
  if (align == Align::right) out << std::string(fill, ' ');
  out << text;
  if (align == Align::left) out << std::string(fill, ' ');
}

}  // namespace

Table& Table::column(std::string header, Align align) {
  columns.emplace_back(std::move(header), std::string(), std::string(), align);
  return *this;
}

Table& Table::row(std::vector<TableCell> cells) {
  add_row(std::move(cells));
  return *this;
}

void print_text(std::ostream& out, const Table& t, const std::string& indent) {
  std::vector<std::string> header;
  for (const auto& c : t.columns) header.push_back(header_with_unit(c));
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : t.rows) {
    rows.emplace_back();
    for (const auto& c : r) rows.back().push_back(std::visit(CellText{false}, c));
  }
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    width[c] = display_width(header[c]);
    for (const auto& r : rows) width[c] = std::max(width[c], display_width(r[c]));
  }
  // Cells padded to their column; the line's trailing blanks dropped.
  auto line = [&](const std::vector<std::string>& cells) {
    std::ostringstream s;
    s << indent;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c > 0) s << "  ";
      pad(s, cells[c], width[c], t.columns[c].align);
    }
    std::string text = s.str();
    text.erase(text.find_last_not_of(' ') + 1);
    out << text << '\n';
  };
  line(header);
  std::size_t total = 0;
  for (std::size_t c = 0; c < width.size(); ++c) total += width[c] + (c > 0 ? 2 : 0);
  out << indent << std::string(total, '-') << '\n';
  for (const auto& r : rows) line(r);
}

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
