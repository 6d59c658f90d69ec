// The spreadsheet writer as a module of its own, libaccelcal_spreadsheet_xlsx.so, loaded the
// first time a workbook is written (decision 0021): libxlsxwriter brings OpenSSL's libcrypto
// and minizip, whose loading cost every run of the program about 3 ms of start-up, workbook or
// not. Its undefined symbols (io's headers, file reading, accelcal::Error) are the program's,
// which exports them.
#pragma once

#include <string>
#include <vector>

#include "accelcal/io/table.hpp"

namespace accelcal::spreadsheet::detail {

/// What the module hands the program; `version` is the project version it was built with.
/// `workbook` gives the bytes of the workbook of the tables, one worksheet each (throwing
/// accelcal::Error naming the table and row that cannot be written).
struct XlsxModule {
  const char* version;
  std::string (*workbook)(const std::vector<io::Table>& tables);
};

}  // namespace accelcal::spreadsheet::detail

/// The module's one entry point, found by name with dlsym.
extern "C" const accelcal::spreadsheet::detail::XlsxModule* accelcal_spreadsheet_xlsx_module();
