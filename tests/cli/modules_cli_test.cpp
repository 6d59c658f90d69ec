// The program's modules (decisions 0017, 0020, 0021): the libraries they bring are not the
// program's, so that a run that needs none of them does not load them, and a missing module is
// said so with where it was looked for. The web view's HTTP server and the spreadsheet writer
// were linked into the program until decision 0021 (with them OpenSSL, zlib, Brotli and
// minizip: about 5 ms of every run's start-up).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

#include "run_command.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(CliModules, TheProgramLinksNoneOfTheModulesLibraries) {
  const auto ldd = run_program("ldd", {ACCELCAL_BINARY});
  ASSERT_EQ(ldd.status, 0) << ldd.err;
  for (const char* library : {"libcpp-httplib", "libssl", "libcrypto", "libbrotli", "libz.",
                              "libxlsxwriter", "libminizip", "libxml2", "libpq"}) {
    EXPECT_THAT(ldd.out, Not(HasSubstr(library)));
  }
}

TEST(CliModules, AMissingServeOrSpreadsheetModuleIsSaidSo) {
  ::setenv("ACCELCAL_SERVE_MODULE", "/nonexistent/libaccelcal_serve_http.so", 1);
  const auto serve =
      run_accelcal({"serve", "--db", temp_path("no-serve-module.db"), "--port", "0"});
  ::unsetenv("ACCELCAL_SERVE_MODULE");
  EXPECT_EQ(serve.status, 2);
  EXPECT_THAT(serve.err, HasSubstr("the web view's HTTP module is not installed"));
  EXPECT_THAT(serve.err, HasSubstr("/nonexistent/libaccelcal_serve_http.so"));
  EXPECT_THAT(serve.err, HasSubstr("set ACCELCAL_SERVE_MODULE"));

  const std::string workbook = temp_path("no-module.xlsx");
  std::filesystem::remove(workbook);
  ::setenv("ACCELCAL_XLSX_MODULE", "/nonexistent/libaccelcal_spreadsheet_xlsx.so", 1);
  const auto fit = run_accelcal({"fit", source_path("examples/yu-xiong-2018/table1.csv"),
                                 "--resistance-ohm", "500", "--xlsx", workbook});
  ::unsetenv("ACCELCAL_XLSX_MODULE");
  EXPECT_EQ(fit.status, 2);
  EXPECT_THAT(fit.err, HasSubstr("the spreadsheet module is not installed"));
  EXPECT_THAT(fit.err, HasSubstr("set ACCELCAL_XLSX_MODULE"));
  EXPECT_FALSE(std::filesystem::exists(workbook));
}

}  // namespace
}  // namespace accelcal::testing
