// Workbooks: the writer is the back end accelcal::spreadsheet_xlsx (xlsx_module.hpp).
#include "accelcal/spreadsheet/xlsx.hpp"

#include "accelcal/core/error.hpp"
#include "backend.hpp"
#include "xlsx_module.hpp"

namespace accelcal::spreadsheet {

namespace {

const detail::XlsxModule& module() {
  if (accelcal_spreadsheet_xlsx_module == nullptr) {
    throw Error(accelcal::detail::missing_backend("spreadsheet writer", "spreadsheet_xlsx",
                                                  "ACCELCAL_WITH_XLSX"));
  }
  return *accelcal_spreadsheet_xlsx_module();
}

}  // namespace

void write_xlsx(const std::string& path, const std::vector<io::Table>& tables,
                const file::OutputOptions& options) {
  file::check_output(path, options);  // before any work: an input or an existing file is refused
  file::write_output(path, module().workbook(tables), options);
}

}  // namespace accelcal::spreadsheet
