// io::Table and its two writers: CSV (RFC 4180) and the workbook (read back by the CLI tests
// with openpyxl; here what the writer refuses).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>

#include "accelcal/core/error.hpp"
#include "accelcal/io/table.hpp"
#include "accelcal/spreadsheet/xlsx.hpp"
#include "scratch.hpp"

namespace accelcal {
namespace {

using ::testing::HasSubstr;

io::Table two_columns() {
  io::Table t;
  t.name = "t";
  t.columns = {{"tau_s", "tau", "s"}, {"note"}};
  return t;
}

TEST(Table, CsvQuotesWhatWouldSplitAFieldAndKeepsEveryDigit) {
  io::Table t = two_columns();
  t.add_row({0.1, "a, \"b\""});
  t.add_row({{}, "line\nend"});
  t.add_row({1.0 / 3.0, {}});
  EXPECT_EQ(io::to_csv(t),
            "tau_s,note\n"
            "0.1,\"a, \"\"b\"\"\"\n"
            ",\"line\nend\"\n"
            "0.3333333333333333,\n");
}

TEST(Table, HeaderCarriesTheUnit) {
  const io::Table t = two_columns();
  EXPECT_EQ(io::header_with_unit(t.columns[0]), "tau (s)");
  EXPECT_EQ(io::header_with_unit(t.columns[1]), "note");
}

TEST(Table, RowOfTheWrongWidthIsRefused) {
  io::Table t = two_columns();
  try {
    t.add_row({1.0});
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("a row of 1 cells, where the table has 2 columns"));
  }
}

TEST(Workbook, SheetNameExcelCannotTakeIsRefusedAndNothingIsLeft) {
  const std::string path = testing::scratch_path("bad-name.xlsx");
  io::Table t = two_columns();
  t.name = "a/b";
  try {
    spreadsheet::write_xlsx(path, {t}, {});
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("table 'a/b' cannot be a worksheet"));
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  t.name = "t";
  EXPECT_THROW(spreadsheet::write_xlsx(path, {t, t}, {}), Error);  // the same name twice
  EXPECT_FALSE(std::filesystem::exists(path));
}

// The worksheet's XML inside a workbook, read with Python's zipfile (python3 is in
// scripts/install-deps).
std::string sheet_xml(const std::string& path) {
  const std::string cmd =
      "/usr/bin/python3 -c 'import sys, zipfile; "
      "sys.stdout.write(zipfile.ZipFile(sys.argv[1]).read(\"xl/worksheets/"
      "sheet1.xml\").decode())' " +
      path;
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    ::pclose(p);
  }
  return out;
}

TEST(Workbook, NumbersThatAreNotFiniteAreWrittenAsTheirWord) {
  // A workbook's number is finite: libxlsxwriter would write "INF" as a number's text, which
  // a spreadsheet refuses to open. The word goes in as text (a shared string, t="s"), as the
  // CSV has it.
  const std::string path = testing::scratch_path("inf.xlsx");
  std::filesystem::remove(path);
  io::Table t = two_columns();
  t.add_row({std::numeric_limits<double>::infinity(), "x"});
  t.add_row({2.5, "y"});
  spreadsheet::write_xlsx(path, {t}, {});
  const std::string xml = sheet_xml(path);
  EXPECT_THAT(xml, HasSubstr("<c r=\"A2\" t=\"s\">"));
  EXPECT_THAT(xml, HasSubstr("<c r=\"A3\"><v>2.5</v></c>"));
  EXPECT_THAT(xml, ::testing::Not(HasSubstr("INF")));
}

// The CLI's text tables are io::Tables printed for people: columns as wide as their widest cell
// in code points (µ is one), right-aligned unless asked otherwise, trailing blanks dropped; a
// row with another number of cells than the columns is refused (it was an assert, read out of
// bounds in a release build).
TEST(TableText, AlignsByCodePointsAndRefusesRaggedRows) {
  io::Table t;
  t.column("unit", io::Align::left).column("K0 (µg)");
  t.row({"001", "-260"}).row({"2002", "5"});
  std::ostringstream out;
  io::print_text(out, t);
  EXPECT_EQ(out.str(),
            "  unit  K0 (µg)\n"
            "  -------------\n"
            "  001      -260\n"
            "  2002        5\n");
  EXPECT_THROW(t.row({"003"}), Error);
}

// The same table that goes to CSV and a workbook prints for people: headers with their units,
// numbers in their shortest form (as in the CSV), an empty cell blank.
TEST(TableText, AResultsTablePrintsWithItsUnits) {
  io::Table t{
      "allan",
      {{"tau_s", "tau", "s"}, {"deviation", "ADEV", "V"}, {"note", "", "", io::Align::left}},
      {}};
  t.add_row({0.01, 1.25e-6, std::string("white")});
  t.add_row({0.1, io::TableCell(), std::string("")});
  std::ostringstream out;
  io::print_text(out, t, "");
  EXPECT_EQ(out.str(),
            "tau (s)  ADEV (V)  note\n"
            "------------------------\n"
            "   0.01  1.25e-06  white\n"
            "    0.1\n");
  EXPECT_EQ(io::to_csv(t), "tau_s,deviation,note\n0.01,1.25e-06,white\n0.1,,\n");
}

}  // namespace
}  // namespace accelcal
