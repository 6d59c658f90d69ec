// The spreadsheet writer, the back end accelcal::spreadsheet_xlsx (decision 0027):
// libxlsxwriter brings minizip and zlib, which a program that never writes a workbook need not
// load.
#pragma once

#include <string>
#include <vector>

#include "accelcal/io/table.hpp"

namespace accelcal::spreadsheet::detail {

/// What the back end hands the spreadsheet module. `workbook` gives the bytes of the workbook of
/// the tables, one worksheet each (throwing accelcal::Error naming the table and row that cannot be
/// written).
struct XlsxModule {
  std::string (*workbook)(const std::vector<io::Table>& tables);
};

}  // namespace accelcal::spreadsheet::detail

/// The back end's one entry point: weak, null in a program without the back end.
extern "C" [[gnu::weak]] const accelcal::spreadsheet::detail::XlsxModule*
accelcal_spreadsheet_xlsx_module();
