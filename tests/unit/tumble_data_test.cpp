#include <gtest/gtest.h>

#include "error_message.hpp"

#include <cmath>

#include <sstream>

#include "accelcal/io/tumble_data.hpp"

namespace accelcal::io {
namespace {

TumbleData parse(const std::string& text) {
  std::istringstream in(text);
  return read_tumble_csv(in, "d.csv");
}

std::string error_of(const std::string& text) {
  return testing::error_message([&] { parse(text); });
}

TEST(TumbleData, WideFormWithReference) {
  const auto d = parse(
      "unit,run,E0_mV,E90_mV,E180_mV,E270_mV,K1_paper_mA_per_g\n"
      "001,1,0.0601,99.9047,-0.1018,-99.9304,0.199843\n");
  EXPECT_EQ(d.form, TumbleForm::wide_form);
  EXPECT_EQ(d.output_kind, units::OutputKind::voltage);
  EXPECT_EQ(d.output_unit, "mV");
  ASSERT_EQ(d.runs.size(), 1u);
  const auto& r = d.runs[0];
  EXPECT_EQ(r.unit, "001");  // kept as text: leading zeros are part of a serial number
  EXPECT_EQ(r.run, 1);
  ASSERT_EQ(r.positions.size(), 4u);
  EXPECT_DOUBLE_EQ(r.positions[1].angle_deg, 90.0);
  EXPECT_DOUBLE_EQ(r.positions[1].mean_output, 99.9047e-3);
  EXPECT_EQ(r.positions[1].where.field, "E90_mV");
  ASSERT_EQ(r.references.size(), 1u);
  EXPECT_EQ(r.references[0].quantity, "K1");
  EXPECT_EQ(r.references[0].label, "paper");
  EXPECT_DOUBLE_EQ(r.references[0].value_si, 0.199843e-3);
}

TEST(TumbleData, LongFormAveragesRepeatedRowsAndKeepsScatter) {
  const auto d = parse(
      "unit,run,angle_deg,output_V,temperature_C\n"
      "A7,1,0,0.0010,23.0\n"
      "A7,1,90,0.1000,23.2\n"
      "A7,1,90,0.1002,23.4\n"
      "A7,1,180,-0.0010,23.0\n"
      "A7,1,270,-0.1000,23.0\n"
      "A7,2,0,0.0011,23.0\n");
  EXPECT_EQ(d.form, TumbleForm::long_form);
  ASSERT_EQ(d.runs.size(), 2u);
  const auto& p90 = d.runs[0].positions[1];
  EXPECT_EQ(p90.samples, 2u);
  EXPECT_NEAR(p90.mean_output, 0.1001, 1e-15);
  ASSERT_TRUE(p90.s_output);
  EXPECT_NEAR(*p90.s_output, 0.0002 / std::sqrt(2.0), 1e-15);
  ASSERT_TRUE(p90.temperature_C);
  EXPECT_NEAR(*p90.temperature_C, 23.3, 1e-12);
  EXPECT_EQ(p90.where.line, 3u);
  EXPECT_FALSE(d.runs[0].positions[0].s_output);
  EXPECT_EQ(d.runs[1].positions.size(), 1u);
}

TEST(TumbleData, CurrentOutputs) {
  const auto d = parse("unit,run,angle_deg,output_mA\nX,1,90,1.2\n");
  EXPECT_EQ(d.output_kind, units::OutputKind::current);
  EXPECT_DOUBLE_EQ(d.runs[0].positions[0].mean_output, 1.2e-3);
}

// Columns a form does not read are ignored and named in a note; outputs in different units are
// each read in their own, and the odd one is named (one mislabelled column is the usual cause).
TEST(TumbleData, NotesNameIgnoredColumnsAndMixedUnits) {
  const auto d = parse("unit,run,angle_deg,output_V,remarks\nX,1,0,0.1,ok\n");
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].find("ignored column 'remarks'"), std::string::npos);
  const auto w = parse("unit,run,E0_mV,E90_mV,E180_V,E270_mV\nX,1,0.06,99.9,-0.0001,-99.9\n");
  ASSERT_EQ(w.notes.size(), 1u);
  EXPECT_NE(w.notes[0].find("column 'E180_V' is in V where the other outputs are in mV"),
            std::string::npos);
  EXPECT_DOUBLE_EQ(w.runs[0].positions[2].mean_output, -0.0001);
}

TEST(TumbleData, ErrorsNameTheCulprit) {
  EXPECT_EQ(error_of("unit,run,angle_deg\n"),
            "d.csv:1:1 (field 'output_<unit>'): missing column 'output_<unit>' (e.g. output_V, "
            "output_mV, output_mA)");
  EXPECT_EQ(error_of("unit,run,angle_deg,output_mv\nX,1,0,1\n"),
            "d.csv:1:20 (field 'output_mv'): column 'output_mv' has an unknown unit: expected "
            "output_<unit> with <unit> one of V, mV, uV, A, mA, uA");
  EXPECT_EQ(error_of("unit,run,E0_mV,E90_mV,E180_mV\nX,1,0,1,2\n"),
            "d.csv:1:1 (field 'E270_<unit>'): missing column 'E270_<unit>': a four-point "
            "wide-form file needs E0, E90, E180 and E270");
  EXPECT_EQ(error_of("unit,run,E0_mV,E90_mV,E180_mV,E270_mA\nX,1,0,1,2,3\n"),
            "d.csv:1:31 (field 'E270_mA'): column 'E270_mA' is a current but 'E0_mV' is not: all "
            "outputs must be voltages or all currents");
  EXPECT_EQ(error_of("unit,run,E0_mV,E90_mV,E90_mV,E180_mV,E270_mV\n"),
            "d.csv:1:23 (field 'E90_mV'): column 'E90_mV' appears twice (also column 16)");
  EXPECT_EQ(error_of("unit,run,E0_mV,E90_mV,E180_mV,E270_mV\n"),
            "d.csv:2:1: no data rows after the header");
  EXPECT_EQ(error_of("unit,run,E0_mV,E90_mV,E180_mV,E270_mV\nX,1,0,1,2,3\nX,1,0,1,2,3\n"),
            "d.csv:3:3 (field 'run'): unit X run 1 appears twice (first on line 2): each run has "
            "one row in the wide form");
  // A column the form does not have is ignored with a note; when a needed one is missing the
  // message names what the header had instead.
  EXPECT_EQ(error_of("unit,run,angle_deg,ouput_V\n"),
            "d.csv:1:1 (field 'output_<unit>'): missing column 'output_<unit>' (e.g. output_V, "
            "output_mV, output_mA); the header has 'ouput_V', which is not a column of the form");
  EXPECT_TRUE(error_of("a,b\n1,2\n").starts_with("d.csv:1:1: cannot tell the file's form"));
  EXPECT_EQ(error_of("unit,run,angle_deg,output_V\n,1,0,1\n"),
            "d.csv:2:1 (field 'unit'): missing unit identifier");
  EXPECT_EQ(error_of("unit,run,angle_deg,output_V\nX,0,0,1\n"),
            "d.csv:2:3 (field 'run'): '0' is not a whole number in [1, 1000000000]");
}

}  // namespace
}  // namespace accelcal::io
