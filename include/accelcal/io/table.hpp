// A table of results: named columns, each with its unit when every row shares one, and cells
// that are numbers, text or empty. One table type for every reader: it is printed for people
// (print_text, the CLI's tables), written as CSV (`--csv`, [RFC4180]) or as a worksheet
// (`--xlsx`, accelcal/spreadsheet/xlsx.hpp), so that each carries the same cells.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace accelcal::io {

/// Where a column's cells sit in the text for people: numbers to the right, words to the left.
enum class Align { left, right };

struct TableColumn {
  TableColumn(std::string key_, std::string label_ = {}, std::string unit_ = {},
              Align align_ = Align::right)
      : key(std::move(key_)), label(std::move(label_)), unit(std::move(unit_)), align(align_) {}

  std::string key;    ///< the CSV header's name, e.g. tau_s
  std::string label;  ///< a spreadsheet's header without the unit, e.g. tau; empty: the key
  std::string unit;   ///< the unit every row's number has; empty: none, or a unit column says
  Align align;        ///< in print_text
};

/// An empty cell (no value, or no uncertainty), a number with all its digits, or text.
using TableCell = std::variant<std::monostate, double, std::string>;

struct Table {
  std::string name;  ///< what the table holds, a worksheet's name (at most 31 characters)
  std::vector<TableColumn> columns;
  std::vector<std::vector<TableCell>> rows;

  /// Appends a row; throws accelcal::Error when it has not one cell per column.
  void add_row(std::vector<TableCell> cells);
  /// Appends a column headed `header` (its key), for a table people read: t.column("run")...
  Table& column(std::string header, Align align = Align::right);
  /// add_row, for chaining.
  Table& row(std::vector<TableCell> cells);
};

/// The header a spreadsheet shows for `c`: "tau (s)", or the key when it has no unit.
std::string header_with_unit(const TableColumn& c);

/// The table for people, as the CLI prints it: each column as wide as its widest cell in code
/// points (µ is one), headed by header_with_unit, a rule under the header, the cells padded to
/// their column's alignment two blanks apart, each line after `indent` and without trailing
/// blanks. Text is shown as it is, a number in its shortest form, an empty cell as blanks.
void print_text(std::ostream& out, const Table& t, const std::string& indent = "  ");

/// The table as CSV: the keys as its header, one line per row, a number as the shortest text
/// that reads back to the same double, text quoted where it holds a comma, a quote or a line end.
std::string to_csv(const Table& t);

}  // namespace accelcal::io
