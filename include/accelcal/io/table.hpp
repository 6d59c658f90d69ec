// A table of results as spreadsheets and LIMS take it: named columns, each with its unit when
// every row shares one, and cells that are numbers, text or empty. One table is written as CSV
// (`--csv`, [RFC4180]) or as a worksheet (`--xlsx`, accelcal/spreadsheet/xlsx.hpp), so both
// carry the same numbers.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace accelcal::io {

struct TableColumn {
  TableColumn(std::string key_, std::string label_ = {}, std::string unit_ = {})
      : key(std::move(key_)), label(std::move(label_)), unit(std::move(unit_)) {}

  std::string key;    ///< the CSV header's name, e.g. tau_s
  std::string label;  ///< a spreadsheet's header without the unit, e.g. tau; empty: the key
  std::string unit;   ///< the unit every row's number has; empty: none, or a unit column says
};

/// An empty cell (no value, or no uncertainty), a number with all its digits, or text.
using TableCell = std::variant<std::monostate, double, std::string>;

struct Table {
  std::string name;  ///< what the table holds, a worksheet's name (at most 31 characters)
  std::vector<TableColumn> columns;
  std::vector<std::vector<TableCell>> rows;

  /// Appends a row; throws accelcal::Error when it has not one cell per column.
  void add_row(std::vector<TableCell> cells);
};

/// The header a spreadsheet shows for `c`: "tau (s)", or the key when it has no unit.
std::string header_with_unit(const TableColumn& c);

/// The table as CSV: the keys as its header, one line per row, a number as the shortest text
/// that reads back to the same double, text quoted where it holds a comma, a quote or a line end.
std::string to_csv(const Table& t);

}  // namespace accelcal::io
