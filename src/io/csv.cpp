#include "accelcal/io/csv.hpp"

#include "accelcal/core/file.hpp"

#include <fmt/format.h>

#include <sstream>

#include "accelcal/core/text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

namespace accelcal::io {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Splits one line into fields, recording the 1-based start column of each.
CsvRow split_line(std::string_view line, std::size_t line_no, const std::string& file,
                  char delimiter) {
  CsvRow row;
  row.line = line_no;
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (true) {
    std::size_t start = i;
    while (start < n && is_space(line[start])) ++start;
    CsvField field;
    field.column = start + 1;
    if (start < n && line[start] == '"') {
      std::string text;
      std::size_t j = start + 1;
      bool closed = false;
      while (j < n) {
        if (line[j] == '"') {
          if (j + 1 < n && line[j + 1] == '"') {
            text += '"';
            j += 2;
            continue;
          }
          closed = true;
          ++j;
          break;
        }
        text += line[j++];
      }
      if (!closed) {
        throw Error("unterminated quoted field: a closing '\"' is missing on this line",
                    SourceLocation{file, line_no, start + 1, ""});
      }
      while (j < n && is_space(line[j])) ++j;
      if (j < n && line[j] != delimiter) {
        throw Error("unexpected character after a quoted field: expected " +
                        delimiter_name(delimiter) + " or end of line",
                    SourceLocation{file, line_no, j + 1, ""});
      }
      field.text = std::move(text);
      row.fields.push_back(std::move(field));
      if (j >= n) break;
      i = j + 1;
    } else {
      std::size_t comma = line.find(delimiter, i);
      std::size_t end = comma == std::string_view::npos ? n : comma;
      field.text = std::string(trim(line.substr(i, end - i)));
      row.fields.push_back(std::move(field));
      if (comma == std::string_view::npos) break;
      i = comma + 1;
    }
  }
  return row;
}

}  // namespace

char parse_delimiter(const std::string& name, const std::string& what) {
  if (name == "," || name == ";") return name[0];
  if (name == "tab" || name == "\t") return '\t';
  if (!name.empty()) throw Error(what + " '" + name + "': give ',', ';' or tab");
  return 0;
}

std::vector<std::pair<std::string, std::string>> parse_column_renames(const std::string& text,
                                                                      const std::string& what) {
  std::vector<std::pair<std::string, std::string>> renames;
  std::size_t start = 0;
  while (!text.empty() && start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) {
      throw Error(what + " '" + item + "': give FILE_NAME=NAME, e.g. Spannung=output_V");
    }
    renames.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    start = end + 1;
  }
  return renames;
}

std::string delimiter_name(char delimiter) {
  if (delimiter == '\t') return "a tab";
  return std::string("'") + delimiter + "'";
}

void CsvDialect::validate() const {
  if (delimiter != 0 && delimiter != ',' && delimiter != ';' && delimiter != '\t') {
    throw Error("the separator must be ',', ';' or a tab (--delimiter tab), not '" +
                std::string(1, delimiter) + "'");
  }
  for (const auto& [from, to] : columns) {
    if (from.empty() || to.empty()) {
      throw Error(
          "a column to rename needs both names, the file's and the one to read it as "
          "(e.g. Spannung=output_V)");
    }
  }
  if (decimal_comma && delimiter == ',') {
    throw Error(
        "a decimal comma cannot be read when ',' also separates the fields: a spreadsheet that "
        "writes 0,5 separates with ';' (give --delimiter ';', or leave the separator to the "
        "header)");
  }
}

namespace {

// The separator the header line uses: the one of ',', ';' and tab it has most of outside quoted
// fields; ',' when it has none.
char detect_delimiter(std::string_view header) {
  std::size_t comma = 0, semicolon = 0, tab = 0;
  bool quoted = false;
  for (char c : header) {
    if (c == '"') quoted = !quoted;
    if (quoted) continue;
    comma += c == ',';
    semicolon += c == ';';
    tab += c == '\t';
  }
  if (semicolon > comma && semicolon >= tab) return ';';
  if (tab > comma && tab > semicolon) return '\t';
  return ',';
}

}  // namespace

int CsvTable::column_index(std::string_view name) const {
  for (std::size_t i = 0; i < header.fields.size(); ++i) {
    if (header.fields[i].text == name) return static_cast<int>(i);
  }
  return -1;
}

SourceLocation CsvTable::where(const CsvRow& row, std::size_t index) const {
  SourceLocation loc{file, row.line, 0, ""};
  if (index < row.fields.size()) loc.column = row.fields[index].column;
  if (index < header.fields.size()) loc.field = header.fields[index].text;
  return loc;
}

namespace {

// Reads one line, refusing one longer than `limit` bytes without holding more than that: a
// binary or runaway file is reported at its line instead of filling memory.
bool read_line(std::istream& in, std::string& line, std::size_t limit, const std::string& file,
               std::size_t line_no) {
  line.clear();
  std::streambuf* buf = in.rdbuf();
  bool any = false;
  for (int c = buf->sbumpc(); c != std::char_traits<char>::eof(); c = buf->sbumpc()) {
    any = true;
    if (c == '\n') return true;
    if (line.size() >= limit) {
      throw Error("line is longer than " + std::to_string(limit >> 20) +
                      " MiB: this is not a CSV file of readings (a binary file, or line ends "
                      "missing?)",
                  SourceLocation{file, line_no, 0, ""});
    }
    line.push_back(static_cast<char>(c));
  }
  return any;
}

constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;

}  // namespace

namespace {

std::string column_list(const CsvRow& header) {
  std::string s;
  for (const auto& f : header.fields) s += (s.empty() ? "" : ", ") + f.text;
  return s;
}

// CsvDialect::columns applied to the header.
void rename_columns(CsvRow& header, const std::vector<std::pair<std::string, std::string>>& names,
                    const std::string& file_name) {
  for (const auto& [from, to] : names) {
    auto is = [&](const std::string& name) {
      return [&name](const CsvField& f) { return f.text == name; };
    };
    const auto at = std::find_if(header.fields.begin(), header.fields.end(), is(from));
    if (at == header.fields.end()) {
      throw Error(fmt::format("no column '{}' to read as '{}': the header has {}", from, to,
                              column_list(header)),
                  SourceLocation{file_name, header.line, 1, from});
    }
    if (from != to &&
        std::find_if(header.fields.begin(), header.fields.end(), is(to)) != header.fields.end()) {
      throw Error(fmt::format("column '{}' cannot be read as '{}': the header has a column '{}' "
                              "already",
                              from, to, to),
                  SourceLocation{file_name, header.line, at->column, from});
    }
    at->text = to;
  }
}

}  // namespace

CsvTable read_csv(std::istream& in, const std::string& file_name, const CsvDialect& dialect) {
  dialect.validate();
  CsvTable table;
  table.file = file_name;
  table.delimiter = dialect.delimiter;
  std::string line;
  std::size_t line_no = 0;
  bool have_header = false;
  while (read_line(in, line, kMaxLineBytes, file_name, line_no + 1)) {
    ++line_no;
    std::string_view view(line);
    if (line_no == 1 && view.starts_with("\xEF\xBB\xBF")) view.remove_prefix(3);
    if (!view.empty() && view.back() == '\r') view.remove_suffix(1);
    if (trim(view).empty() || view.front() == '#') continue;
    if (view.find('\0') != std::string_view::npos) {
      throw Error("line contains a NUL byte: this is not a text CSV file",
                  SourceLocation{file_name, line_no, 0, ""});
    }
    // Text is UTF-8 inside the program: a file saved in another encoding (a GBK header, a
    // Latin-1 unit name) is refused here, at its first such byte, with the way to read it.
    if (const std::size_t bad = text::first_invalid_utf8(view); bad != std::string_view::npos) {
      throw Error(fmt::format("byte 0x{:02x} is not UTF-8: the file is in another encoding; "
                              "give --encoding gbk (or latin1, windows-1252, ...) to read it",
                              static_cast<unsigned char>(view[bad])),
                  SourceLocation{file_name, line_no, bad + 1, ""});
    }
    if (!have_header && table.delimiter == 0) table.delimiter = detect_delimiter(view);
    CsvRow row = split_line(view, line_no, file_name, table.delimiter);
    if (!have_header) {
      for (const auto& f : row.fields) {
        if (f.text.empty()) {
          throw Error("empty column name in the header",
                      SourceLocation{file_name, line_no, f.column, ""});
        }
      }
      rename_columns(row, dialect.columns, file_name);
      table.header = std::move(row);
      have_header = true;
      continue;
    }
    if (row.fields.size() != table.header.fields.size()) {
      throw Error("row has " + std::to_string(row.fields.size()) + " fields, the header has " +
                      std::to_string(table.header.fields.size()) + " (fields separated by " +
                      delimiter_name(table.delimiter) + ", as the header is" +
                      (table.delimiter == ',' && row.fields.size() > table.header.fields.size()
                           ? "; numbers with a decimal comma need ';' between fields"
                           : "") +
                      ")",
                  SourceLocation{file_name, line_no, 0, ""});
    }
    table.rows.push_back(std::move(row));
  }
  if (in.bad()) throw Error("read error", SourceLocation{file_name, line_no, 0, ""});
  if (!have_header) {
    throw Error("file is empty: expected a header line naming the columns",
                SourceLocation{file_name, 1, 1, ""});
  }
  table.decimal_comma = dialect.decimal_comma || table.delimiter != ',';
  return table;
}

CsvTable read_csv_file(const std::string& path, const std::string& encoding) {
  CsvDialect d;
  d.encoding = encoding;
  return read_csv_file(path, d);
}

CsvTable read_csv_file(const std::string& path, const CsvDialect& dialect) {
  if (!dialect.encoding.empty()) {
    std::istringstream in(text::to_utf8(file::read_text(path), dialect.encoding, path));
    return read_csv(in, path, dialect);
  }
  std::ifstream in = file::open_for_reading(path);
  return read_csv(in, path, dialect);
}

std::string parse_unit_name(const CsvTable& table, const CsvRow& row, std::size_t index) {
  const std::string& given = row.fields[index].text;
  if (given.empty()) throw Error("missing unit identifier", table.where(row, index));
  const text::Name n = text::normalise_name(given);
  if (!n.problem.empty()) {
    throw Error("unit identifier \"" + text::printable(given) +
                    "\" is not a usable name: " + n.problem + " (write it as printable text)",
                table.where(row, index));
  }
  return n.value;
}

double parse_number(const CsvTable& table, const CsvRow& row, std::size_t index) {
  const std::string& field = row.fields.at(index).text;
  const SourceLocation loc = table.where(row, index);
  if (field.empty()) throw Error("missing value: expected a number", loc);
  const std::size_t comma = field.find(',');
  if (comma != std::string::npos) {
    if (!table.decimal_comma) {
      throw Error("'" + field +
                      "' has a decimal comma, which this file's separator does not allow: "
                      "save it with ';' between fields, or quote the field and give "
                      "--decimal-comma",
                  loc);
    }
    if (field.find(',', comma + 1) != std::string::npos || field.find('.') != std::string::npos) {
      throw Error("'" + field +
                      "' is not a number: one decimal comma and no other separator (digit "
                      "grouping such as 1.234,5 is not read)",
                  loc);
    }
  }
  std::string decimal = field;
  if (comma != std::string::npos) decimal[comma] = '.';
  const std::string& text = decimal;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (*first == '+') {  // from_chars does not take a leading '+'
    ++first;
    if (first == last || *first == '+' || *first == '-') {
      throw Error("'" + field + "' is not a number: expected a decimal such as 99.9047", loc);
    }
  }
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range) {
    throw Error("number '" + field + "' is out of the range of a double", loc);
  }
  if (ec != std::errc() || ptr != last) {
    throw Error("'" + field + "' is not a number: expected a decimal such as 99.9047 or 1.2e-3",
                loc);
  }
  if (!std::isfinite(value)) {
    throw Error("'" + field + "' is not a finite number: NaN and infinity are not accepted", loc);
  }
  return value;
}

long parse_integer(const CsvTable& table, const CsvRow& row, std::size_t index, long lo, long hi) {
  const std::string& text = row.fields.at(index).text;
  const SourceLocation loc = table.where(row, index);
  if (text.empty()) throw Error("missing value: expected a whole number", loc);
  long value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || value < lo || value > hi) {
    throw Error("'" + text + "' is not a whole number in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]",
                loc);
  }
  return value;
}

}  // namespace accelcal::io
