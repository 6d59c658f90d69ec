#include <gtest/gtest.h>

#include "error_message.hpp"

#include <sstream>

#include "accelcal/io/csv.hpp"

namespace accelcal::io {
namespace {

CsvTable parse(const std::string& text) {
  std::istringstream in(text);
  return read_csv(in, "t.csv");
}

std::string error_of(const std::string& text) {
  return testing::error_message([&] { parse(text); });
}

TEST(Csv, HeaderRowsAndColumns) {
  const auto t = parse("a,b,c\n1, 2 ,3\n");
  ASSERT_EQ(t.header.fields.size(), 3u);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0].line, 2u);
  EXPECT_EQ(t.rows[0].fields[1].text, "2");
  EXPECT_EQ(t.rows[0].fields[1].column, 4u);  // the field starts after "1, "
  EXPECT_EQ(t.column_index("c"), 2);
  EXPECT_EQ(t.column_index("d"), -1);
}

TEST(Csv, BomCrlfBlankLinesAndComments) {
  const auto t = parse("\xEF\xBB\xBFunit,run\r\n# a comment\r\n\r\n001,1\r\n");
  EXPECT_EQ(t.header.fields[0].text, "unit");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0].line, 4u);
  EXPECT_EQ(t.rows[0].fields[1].text, "1");
}

TEST(Csv, QuotedFields) {
  const auto t = parse("name,x\n\"a, \"\"b\"\"\",1\n");
  EXPECT_EQ(t.rows[0].fields[0].text, "a, \"b\"");
  EXPECT_EQ(t.rows[0].fields[1].text, "1");
}

// The separator is told from the header; with ';' or a tab a decimal comma is read, and a
// decimal comma where ',' separates the fields is refused, saying why.
TEST(Csv, SeparatorAndDecimalComma) {
  const auto semi = parse("a;b\n1,5;-0,25\n");
  EXPECT_EQ(semi.delimiter, ';');
  EXPECT_DOUBLE_EQ(parse_number(semi, semi.rows[0], 0), 1.5);
  EXPECT_DOUBLE_EQ(parse_number(semi, semi.rows[0], 1), -0.25);
  const auto tab = parse("a\tb\n1.5\t2\n");
  EXPECT_EQ(tab.delimiter, '\t');
  EXPECT_DOUBLE_EQ(parse_number(tab, tab.rows[0], 0), 1.5);
  const auto comma = parse("a,b\n\"1,5\",2\n");
  EXPECT_EQ(comma.delimiter, ',');
  EXPECT_NE(testing::error_message([&] {
              parse_number(comma, comma.rows[0], 0);
            }).find("has a decimal comma, which this file's separator does not allow"),
            std::string::npos);
  EXPECT_NE(testing::error_message([&] {
              parse_number(semi, parse("a;b\n1.234,5;1\n").rows[0], 0);
            }).find("digit grouping such as 1.234,5 is not read"),
            std::string::npos);
  CsvDialect wrong;
  wrong.delimiter = ',';
  wrong.decimal_comma = true;
  EXPECT_THROW(wrong.validate(), Error);
}

TEST(Csv, ErrorsNameLineAndColumn) {
  EXPECT_EQ(error_of(""), "t.csv:1:1: file is empty: expected a header line naming the columns");
  // More fields than the header in a ',' file: often numbers written with a decimal comma.
  EXPECT_EQ(error_of("a,b\n1,2,3\n"),
            "t.csv:2: row has 3 fields, the header has 2 (fields separated by ',', as the header "
            "is; numbers with a decimal comma need ';' between fields)");
  EXPECT_EQ(error_of("a,b\n\"1,2\n"),
            "t.csv:2:1: unterminated quoted field: a closing '\"' is missing on this line");
  EXPECT_EQ(error_of("a,,b\n"), "t.csv:1:3: empty column name in the header");
}

TEST(Csv, NumbersAreStrict) {
  const auto t = parse("x\n99.9047\n+1.5e-3\n-0.1\nabc\n1.2.3\nnan\ninf\n\n1e999\n--1\n+-1\n");
  EXPECT_DOUBLE_EQ(parse_number(t, t.rows[0], 0), 99.9047);
  EXPECT_DOUBLE_EQ(parse_number(t, t.rows[1], 0), 1.5e-3);
  EXPECT_DOUBLE_EQ(parse_number(t, t.rows[2], 0), -0.1);
  for (std::size_t i = 3; i < t.rows.size(); ++i) {
    EXPECT_THROW(parse_number(t, t.rows[i], 0), Error) << t.rows[i].fields[0].text;
  }
  try {
    parse_number(t, t.rows[5], 0);
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "t.csv:7:1 (field 'x'): 'nan' is not a finite number: NaN and infinity are not "
              "accepted");
  }
}

TEST(Csv, MissingValueIsNamed) {
  const auto t = parse("a,b\n1,\n");
  try {
    parse_number(t, t.rows[0], 1);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "t.csv:2:3 (field 'b'): missing value: expected a number");
  }
}

TEST(Csv, Integers) {
  const auto t = parse("run\n3\n0\n2.5\n");
  EXPECT_EQ(parse_integer(t, t.rows[0], 0, 1, 10), 3);
  EXPECT_THROW(parse_integer(t, t.rows[1], 0, 1, 10), Error);
  EXPECT_THROW(parse_integer(t, t.rows[2], 0, 1, 10), Error);
}

// The separators and column renames a lab writes on a command line (docs/formats.md).
TEST(Csv, DelimiterAndColumnRenamesAsWritten) {
  EXPECT_EQ(parse_delimiter("", "--delimiter"), 0);
  EXPECT_EQ(parse_delimiter(";", "--delimiter"), ';');
  EXPECT_EQ(parse_delimiter("tab", "--delimiter"), '\t');
  EXPECT_EQ(testing::error_message([] { parse_delimiter("|", "--delimiter"); }),
            "--delimiter '|': give ',', ';' or tab");
  const auto renames = parse_column_renames("Spannung=output_V,Winkel=angle_deg", "--columns");
  ASSERT_EQ(renames.size(), 2u);
  EXPECT_EQ(renames[1].first, "Winkel");
  EXPECT_EQ(renames[1].second, "angle_deg");
  EXPECT_TRUE(parse_column_renames("", "--columns").empty());
  EXPECT_EQ(testing::error_message([] { parse_column_renames("a=b,c", "--columns"); }),
            "--columns 'c': give FILE_NAME=NAME, e.g. Spannung=output_V");
}

}  // namespace
}  // namespace accelcal::io
