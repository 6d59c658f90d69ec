// The two programs (decision 0027): accelcal links none of the optional back ends, so that a
// run that needs none of them does not load their libraries; a command line that needs one is
// run by accelcal-full, and a missing accelcal-full is said so with where it was looked for.
// Until decision 0027 the back ends were modules loaded with dlopen (decisions 0017, 0020,
// 0021).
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

TEST(CliBackends, TheProgramLinksNoneOfTheBackEndsLibraries) {
  const auto ldd = run_program("ldd", {ACCELCAL_BINARY});
  ASSERT_EQ(ldd.status, 0) << ldd.err;
  for (const char* library : {"libcpp-httplib", "libssl", "libbrotli", "libz.", "libxlsxwriter",
                              "libminizip", "libxml2", "libpq"}) {
    EXPECT_THAT(ldd.out, Not(HasSubstr(library)));
  }
}

TEST(CliBackends, TheFullProgramLinksEveryBackEnd) {
  const auto ldd = run_program("ldd", {ACCELCAL_FULL_BINARY});
  ASSERT_EQ(ldd.status, 0) << ldd.err;
  for (const char* library : {"libcpp-httplib", "libxlsxwriter", "libxml2", "libpq"}) {
    EXPECT_THAT(ldd.out, HasSubstr(library));
  }
}

// Each way a command line comes to need a back end: the command (dcc, certificate, serve), a
// PostgreSQL database, a workbook. Without accelcal-full each is refused before any work; the
// commands that need no back end run on.
TEST(CliBackends, AMissingFullProgramIsSaidSo) {
  const std::string workbook = temp_path("no-full-program.xlsx");
  const std::string db = temp_path("no-full-program.db");
  std::filesystem::remove(workbook);
  std::filesystem::remove(db);
  ::setenv("ACCELCAL_FULL_PROGRAM", "/nonexistent/accelcal-full", 1);
  const auto serve = run_accelcal({"serve", "--db", db, "--port", "0"});
  const auto dcc =
      run_accelcal({"dcc", "read", source_path("tests/reference/dcc/dmm-calibration.xml")});
  const auto pg = run_accelcal({"db", "list", "--db", "postgresql://accelcal@127.0.0.1:9/none"});
  const auto pg_equals = run_accelcal({"db", "list", "--db=postgres://127.0.0.1:9/none"});
  const auto fit = run_accelcal({"fit", source_path("examples/yu-xiong-2018/table1.csv"),
                                 "--resistance-ohm", "500", "--xlsx", workbook});
  const auto sqlite =
      run_accelcal({"db", "import", source_path("examples/long-form/sn1042.csv"), "--db", db});
  const auto version = run_accelcal({"--version"});
  ::unsetenv("ACCELCAL_FULL_PROGRAM");
  for (const auto* r : {&serve, &dcc, &pg, &pg_equals, &fit}) {
    EXPECT_EQ(r->status, 2) << r->err;
    EXPECT_THAT(r->err, HasSubstr("needs accelcal-full"));
    EXPECT_THAT(r->err, HasSubstr("/nonexistent/accelcal-full"));
    EXPECT_THAT(r->err, HasSubstr("set ACCELCAL_FULL_PROGRAM"));
  }
  EXPECT_FALSE(std::filesystem::exists(workbook));
  EXPECT_EQ(sqlite.status, 0) << sqlite.err;
  EXPECT_EQ(version.status, 0) << version.err;
}

// ACCELCAL_FULL_PROGRAM naming the front program itself: refused at the second dispatch
// instead of the program running itself for ever.
TEST(CliBackends, AFullProgramWithoutBackEndsIsRefused) {
  ::setenv("ACCELCAL_FULL_PROGRAM", ACCELCAL_BINARY, 1);
  const auto r =
      run_accelcal({"dcc", "read", source_path("tests/reference/dcc/dmm-calibration.xml")});
  ::unsetenv("ACCELCAL_FULL_PROGRAM");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("was run as accelcal-full but has no back ends"));
}

// Through accelcal-full the same command lines work: a workbook is written, a DCC read.
TEST(CliBackends, TheFullProgramRunsThem) {
  const std::string workbook = temp_path("through-full-program.xlsx");
  std::filesystem::remove(workbook);
  const auto fit = run_accelcal({"fit", source_path("examples/yu-xiong-2018/table1.csv"),
                                 "--resistance-ohm", "500", "--xlsx", workbook});
  EXPECT_EQ(fit.status, 0) << fit.err;
  EXPECT_GT(std::filesystem::file_size(workbook), 0u);
  const auto dcc = run_accelcal(
      {"dcc", "read", source_path("tests/reference/dcc/dmm-calibration.xml"), "--json"});
  EXPECT_EQ(dcc.status, 0) << dcc.err;
}

}  // namespace
}  // namespace accelcal::testing
