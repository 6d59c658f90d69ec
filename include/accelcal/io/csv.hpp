// A small, strict CSV reader (RFC 4180 subset) that remembers where every field came from, so
// that errors can name the file, line, column and field.
//
// Accepted: a UTF-8 byte-order mark, LF or CRLF line ends, blank lines, lines whose first
// character is '#' (comments), double-quoted fields with "" as an escaped quote (a quoted field
// may not span lines). Whitespace around a field is trimmed. A line longer than 1 MiB is refused
// (without reading it whole). The separator is ',', ';' or a tab, told from the header (or
// given); with ';' or a tab, numbers may have a decimal comma, as spreadsheets write them in
// European and other locales.
#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "accelcal/core/error.hpp"

namespace accelcal::io {

struct CsvField {
  std::string text;
  std::size_t column = 0;  ///< 1-based character column where the field starts
};

struct CsvRow {
  std::size_t line = 0;  ///< 1-based line number in the file
  std::vector<CsvField> fields;
};

/// How a file is written, as a spreadsheet saves it.
struct CsvDialect {
  /// A comma, a semicolon or a tab; 0: told from the header line (the one of them it contains
  /// most; a comma when it has none).
  char delimiter = 0;
  /// Read numbers with a decimal comma (0,1234). By default that is accepted when the separator
  /// is ';' or a tab, where a comma cannot separate fields; with ',' it cannot be asked for.
  bool decimal_comma = false;
  std::string encoding;  ///< an iconv name; empty: UTF-8, which is checked
  /// Columns renamed as the header is read, the file's name to the one a reader knows (a lab's
  /// "Spannung" read as output_V). A name the header does not have, or a new name it already
  /// has, is an error naming the header's columns.
  std::vector<std::pair<std::string, std::string>> columns;

  void validate() const;
};

/// A separator named as people write it: ",", ";", "tab" or a tab character; "": told from the
/// header line (0). Throws accelcal::Error starting with `what` (e.g. "--delimiter") for any
/// other.
char parse_delimiter(const std::string& name, const std::string& what);

/// Column renames written "Spannung=output_V,Winkel=angle_deg" (CsvDialect::columns); "": none.
/// Throws accelcal::Error starting with `what` for an item without '='.
std::vector<std::pair<std::string, std::string>> parse_column_renames(const std::string& text,
                                                                      const std::string& what);

/// The separator's name for messages: "','", "';'" or "tab".
std::string delimiter_name(char delimiter);

struct CsvTable {
  std::string file;  ///< name used in messages
  char delimiter = ',';
  bool decimal_comma = false;  ///< numbers may be written with a decimal comma
  CsvRow header;
  std::vector<CsvRow> rows;

  /// Index of a header name, or -1.
  int column_index(std::string_view name) const;
  /// Location of field `index` of `row` (for error messages), naming the header field.
  SourceLocation where(const CsvRow& row, std::size_t index) const;
};

/// Reads a table: first non-blank, non-comment line is the header; every data row must have as
/// many fields as the header. Throws accelcal::Error with the location on malformed input,
/// including an empty file.
CsvTable read_csv(std::istream& in, const std::string& file_name, const CsvDialect& dialect = {});
/// `encoding`: the file's character encoding (an iconv name; empty: UTF-8, which is checked).
CsvTable read_csv_file(const std::string& path, const std::string& encoding = "");
CsvTable read_csv_file(const std::string& path, const CsvDialect& dialect);

/// Parses a whole field as a finite decimal number (with a decimal comma where the table allows
/// it); throws accelcal::Error naming the location and what was expected otherwise (empty, not a
/// number, trailing characters, NaN, infinity, a decimal comma the table does not allow).
double parse_number(const CsvTable& table, const CsvRow& row, std::size_t index);

/// A field that names a unit (a serial number), as names are kept: Unicode NFC, white space
/// around it trimmed (text::normalise_name). Throws accelcal::Error naming the location when
/// it is empty or holds a control or zero-width character.
std::string parse_unit_name(const CsvTable& table, const CsvRow& row, std::size_t index);

/// Parses a whole field as an integer in [lo, hi]; throws accelcal::Error otherwise.
long parse_integer(const CsvTable& table, const CsvRow& row, std::size_t index, long lo, long hi);

}  // namespace accelcal::io
