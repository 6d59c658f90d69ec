// Workbooks from the program: the writer is the module libaccelcal_spreadsheet_xlsx.so
// (xlsx_module.hpp), loaded the first time one is written.
#include "accelcal/spreadsheet/xlsx.hpp"

#include "accelcal/core/error.hpp"
#include "module_loader.hpp"
#include "xlsx_module.hpp"

namespace accelcal::spreadsheet {

namespace {

// Loaded once; the module stays loaded for the program's life.
const detail::XlsxModule& module() {
  static const auto loaded = accelcal::detail::load_module<detail::XlsxModule>(
      {"libaccelcal_spreadsheet_xlsx.so", "ACCELCAL_XLSX_MODULE", ACCELCAL_INSTALL_LIBDIR,
       ACCELCAL_XLSX_MODULE_BUILT, "accelcal_spreadsheet_xlsx_module", "spreadsheet module"},
      ACCELCAL_VERSION);
  if (loaded.module == nullptr) throw Error(loaded.error);
  return *loaded.module;
}

}  // namespace

void write_xlsx(const std::string& path, const std::vector<io::Table>& tables,
                const file::OutputOptions& options) {
  file::check_output(path, options);  // before any work: an input or an existing file is refused
  file::write_output(path, module().workbook(tables), options);
}

}  // namespace accelcal::spreadsheet
