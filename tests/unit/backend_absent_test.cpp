// A program that links a module without its back end (decision 0027): the weak entry point is
// null, and each use says which target would bring it, instead of failing to link or crashing.
// This test executable links accelcal::store, spreadsheet, certificate and serve and none of
// store_postgresql, spreadsheet_xlsx, certificate_dcc, serve_http.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "accelcal/certificate/dcc.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/io/table.hpp"
#include "accelcal/serve/server.hpp"
#include "accelcal/spreadsheet/xlsx.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal {
namespace {

using ::testing::HasSubstr;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(BackendAbsent, EachUseNamesTheTargetThatBringsIt) {
  EXPECT_THAT(message_of([] { store::Store s("postgresql://127.0.0.1:9/none"); }),
              HasSubstr("the PostgreSQL back end is not in this program: link "
                        "accelcal::store_postgresql"));
  const std::string workbook =
      (std::filesystem::temp_directory_path() / "backend-absent.xlsx").string();
  std::filesystem::remove(workbook);
  EXPECT_THAT(message_of([&] { spreadsheet::write_xlsx(workbook, {}, {}); }),
              HasSubstr("link accelcal::spreadsheet_xlsx"));
  EXPECT_FALSE(std::filesystem::exists(workbook));
  EXPECT_THAT(message_of([] { (void)certificate::read_dcc("<dcc/>", "x.xml"); }),
              HasSubstr("link accelcal::certificate_dcc"));
  serve::ServeOptions o;
  o.database = (std::filesystem::temp_directory_path() / "backend-absent.db").string();
  o.port = 0;
  EXPECT_THAT(message_of([&] { serve::Server s(o); }), HasSubstr("link accelcal::serve_http"));
  // SQLite is the store's own: it opens without any back end.
  const std::string db = (std::filesystem::temp_directory_path() / "backend-absent.db").string();
  std::filesystem::remove(db);
  EXPECT_NO_THROW(store::Store s(db));
}

}  // namespace
}  // namespace accelcal
