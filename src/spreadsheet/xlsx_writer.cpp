// The spreadsheet writer, the back end accelcal::spreadsheet_xlsx (xlsx_module.hpp):
// io's tables as an Excel workbook by libxlsxwriter (decision 0013).
#include "xlsx_module.hpp"

#include <fmt/format.h>
#include <stdlib.h>
#include <xlsxwriter.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"

namespace accelcal::spreadsheet {

namespace {

// A scratch directory of its own (mkdtemp), removed with everything in it however the write
// ends: libxlsxwriter writes to a file name, and the workbook reaches `path` only whole.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "accelcal-xlsx-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw Error("cannot make a scratch directory for the workbook in " +
                  std::filesystem::temp_directory_path().string() +
                  " (set TMPDIR to one that can be written)");
    }
    path_ = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Closes (and so frees) a workbook that was not written, on an error's way out.
struct WorkbookGuard {
  lxw_workbook* workbook;
  ~WorkbookGuard() {
    if (workbook != nullptr) workbook_close(workbook);
  }
};

void check_sheet_name(lxw_workbook* wb, const io::Table& t) {
  const lxw_error e = workbook_validate_sheet_name(wb, t.name.c_str());
  if (e != LXW_NO_ERROR) {
    throw Error(fmt::format("table '{}' cannot be a worksheet: {}", t.name, lxw_strerror(e)));
  }
}

// Characters wide enough for the longest of a column's header and text cells (numbers show in
// a spreadsheet's general format, 11 characters), within what a screen shows.
double column_width(const io::Table& t, std::size_t c) {
  std::size_t width = io::header_with_unit(t.columns[c]).size();
  for (const auto& r : t.rows) {
    if (const auto* s = std::get_if<std::string>(&r[c])) width = std::max(width, s->size());
    if (std::holds_alternative<double>(r[c])) width = std::max<std::size_t>(width, 11);
  }
  return static_cast<double>(std::min<std::size_t>(width + 2, 60));
}

void check(lxw_error e, const io::Table& t, std::size_t row) {
  if (e != LXW_NO_ERROR) {
    throw Error(fmt::format("table '{}' row {}: {}", t.name, row, lxw_strerror(e)));
  }
}

void write_sheet(lxw_workbook* wb, lxw_format* header, const io::Table& t) {
  check_sheet_name(wb, t);
  lxw_worksheet* ws = workbook_add_worksheet(wb, t.name.c_str());
  if (ws == nullptr) throw Error(fmt::format("table '{}' cannot be a worksheet", t.name));
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    const auto col = static_cast<lxw_col_t>(c);
    check(worksheet_write_string(ws, 0, col, io::header_with_unit(t.columns[c]).c_str(), header), t,
          0);
    worksheet_set_column(ws, col, col, column_width(t, c), nullptr);
  }
  worksheet_freeze_panes(ws, 1, 0);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto row = static_cast<lxw_row_t>(r + 1);
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      const auto col = static_cast<lxw_col_t>(c);
      const io::TableCell& cell = t.rows[r][c];
      if (const auto* v = std::get_if<double>(&cell); v && std::isfinite(*v)) {
        check(worksheet_write_number(ws, row, col, *v, nullptr), t, r + 1);
      } else if (v) {
        // A workbook's numbers are finite: inf and nan go in as the CSV's words, as text.
        const std::string word = fmt::format("{}", *v);
        check(worksheet_write_string(ws, row, col, word.c_str(), nullptr), t, r + 1);
      } else if (const auto* s = std::get_if<std::string>(&cell); s && !s->empty()) {
        check(worksheet_write_string(ws, row, col, s->c_str(), nullptr), t, r + 1);
      }
    }
  }
}

// The workbook's bytes: libxlsxwriter writes to a file name, a scratch file here.
std::string workbook(const std::vector<io::Table>& tables) {
  const ScratchDirectory scratch;
  const std::string scratch_file = (scratch.path() / "workbook.xlsx").string();
  const std::string scratch_dir = scratch.path().string();
  lxw_workbook_options wo{};
  wo.tmpdir = const_cast<char*>(scratch_dir.c_str());
  WorkbookGuard guard{workbook_new_opt(scratch_file.c_str(), &wo)};
  if (guard.workbook == nullptr) throw Error("cannot start a workbook in " + scratch_dir);
  lxw_format* header = workbook_add_format(guard.workbook);
  format_set_bold(header);
  for (const auto& t : tables) write_sheet(guard.workbook, header, t);
  const lxw_error e = workbook_close(guard.workbook);
  guard.workbook = nullptr;
  if (e != LXW_NO_ERROR) throw Error(fmt::format("cannot write the workbook: {}", lxw_strerror(e)));
  return file::read_text(scratch_file);
}

constexpr detail::XlsxModule kModule{workbook};

}  // namespace

}  // namespace accelcal::spreadsheet

extern "C" const accelcal::spreadsheet::detail::XlsxModule* accelcal_spreadsheet_xlsx_module() {
  return &accelcal::spreadsheet::kModule;
}
