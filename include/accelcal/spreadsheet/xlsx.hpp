// Tables as an Excel workbook (Office Open XML, .xlsx), written with libxlsxwriter
// (docs/decisions/0013-spreadsheets-with-libxlsxwriter.md): one worksheet per table, the header
// row bold and frozen with each column's unit in it ("tau (s)"), numbers stored as numbers
// (16 significant digits, libxlsxwriter's form: one more than a spreadsheet shows), text as
// text and empty cells left empty.
#pragma once

#include <string>
#include <vector>

#include "accelcal/core/file.hpp"
#include "accelcal/io/table.hpp"

namespace accelcal::spreadsheet {

/// Writes `tables` to `path` as a workbook, whole or not at all (file::write_output's rules:
/// never over an input, an existing file only with force). Throws accelcal::Error naming the
/// path when it cannot be written, and the table when a worksheet cannot be made (an empty or
/// repeated name, one longer than 31 characters or holding one of []:*?/\).
void write_xlsx(const std::string& path, const std::vector<io::Table>& tables,
                const file::OutputOptions& options);

}  // namespace accelcal::spreadsheet
