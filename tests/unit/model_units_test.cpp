// Units in model files: parsed by UDUNITS-2, equations checked for dimensional consistency,
// commensurable units converted (docs/uncertainty-file.md, Units). The expected values are
// exact; tolerances of 1e-15 to 1e-12 (relative to the values) allow the few roundings of the
// conversion factors' binary multiplication, nothing more.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "error_message.hpp"

#include <cmath>
#include <string>

#include "accelcal/core/error.hpp"
#include "accelcal/uncertainty/model_file.hpp"
#include "accelcal/units/unit.hpp"

namespace accelcal::uncertainty {
namespace {

using ::testing::HasSubstr;

ModelFile parse(const std::string& text) {
  return parse_model_file(text, "m.toml");
}

std::string error_of(const std::string& text) {
  return testing::error_message([&] { parse(text); });
}

double value_of(const ModelFile& m, std::size_t output = 0) {
  std::vector<double> x;
  for (const auto& in : m.inputs) x.push_back(in.value);
  return m.function()(x).at(output);
}

std::string model(const std::string& equation, const std::string& out_unit,
                  const std::string& inputs) {
  return "[[output]]\nname = \"y\"\nunit = \"" + out_unit + "\"\nequation = \"" + equation +
         "\"\n" + inputs;
}

std::string input(const std::string& name, double value, const std::string& unit) {
  return "[input." + name + "]\nvalue = " + std::to_string(value) + "\nunit = \"" + unit +
         "\"\nstd_uncertainty = 0.001\n";
}

// The issue's case: 1 mm + 500 um in mm is 1.5, with micro written as u or as µ.
TEST(ModelUnits, CommensurableInputsAreConverted) {
  for (const char* micro : {"um", "µm"}) {
    SCOPED_TRACE(micro);
    const auto m = parse(model("a + b", "mm", input("a", 1, "mm") + input("b", 500, micro)));
    EXPECT_NEAR(value_of(m), 1.5, 1e-15);
  }
  // The output's unit converts too: the same sum in um is 1500.
  const auto um = parse(model("a + b", "um", input("a", 1, "mm") + input("b", 500, "um")));
  EXPECT_NEAR(value_of(um), 1500.0, 1e-12);
}

// Sensitivities follow the conversion: dy/db is 0.001 mm per um.
TEST(ModelUnits, SensitivitiesAreInTheInputsOwnUnits) {
  const auto m = parse(model("a + b", "mm", input("a", 1, "mm") + input("b", 500, "um")));
  const auto r = propagate(m.inputs, m.correlations, m.function(), m.output_names(),
                           m.output_units(), m.options);
  EXPECT_NEAR(r.outputs[0].budget[1].sensitivity, 1e-3, 1e-18);
  EXPECT_NEAR(r.outputs[0].std_uncertainty, std::hypot(0.001, 1e-6), 1e-15);
}

TEST(ModelUnits, InconsistentSumNamesTheTermsAndBothUnits) {
  const std::string e = error_of(model("a + b", "mm", input("a", 1, "mm") + input("b", 2, "s")));
  EXPECT_THAT(e, HasSubstr("m.toml:4:"));
  EXPECT_THAT(e, HasSubstr("not dimensionally consistent"));
  EXPECT_THAT(e, HasSubstr("'a' (mm)"));
  EXPECT_THAT(e, HasSubstr("'b' (s)"));
}

TEST(ModelUnits, FunctionArgumentsMustBePureNumbers) {
  const std::string e = error_of(model("sin(a)", "", input("a", 1, "m")));
  EXPECT_THAT(e, HasSubstr("argument of 'sin(a)' is 'a' (m)"));
  EXPECT_THAT(e, HasSubstr("must be a pure number"));
  // An angle in degrees is converted: sin(30 deg) = 0.5; percent and ppm scale to 1.
  EXPECT_NEAR(value_of(parse(model("sin(a)", "", input("a", 30, "deg")))), 0.5, 1e-15);
  EXPECT_NEAR(value_of(parse(model("sin(a)", "", input("a", 30, "degree")))), 0.5, 1e-15);
  EXPECT_NEAR(value_of(parse(model("exp(a)", "", input("a", 100, "%")))), std::exp(1.0), 1e-15);
}

TEST(ModelUnits, PowersAndRoots) {
  const auto m = parse(model("sqrt(a^2 + b^2)", "m", input("a", 3, "m") + input("b", 4000, "mm")));
  EXPECT_NEAR(value_of(m), 5.0, 1e-14);
  EXPECT_THAT(error_of(model("sqrt(a)", "", input("a", 4, "m"))),
              HasSubstr("sqrt of 'a' (m): that unit has no square root"));
  EXPECT_THAT(error_of(model("a^2.5", "", input("a", 4, "m"))), HasSubstr("to the power 2.5"));
  EXPECT_THAT(error_of(model("a^1e10", "", input("a", 4, "m"))), HasSubstr("to the power 1e+10"));
  EXPECT_NEAR(value_of(parse(model("a^(1/3)", "m", input("a", 8, "m3")))), 2.0, 1e-15);
}

TEST(ModelUnits, DeclaredOutputUnitMustMatchTheEquation) {
  const std::string e = error_of(model("a / b", "A/g", input("a", 1, "V") + input("b", 2, "ohm")));
  EXPECT_THAT(e, HasSubstr("output 'y' is declared in A/g"));
  EXPECT_THAT(e, HasSubstr("but its equation gives A"));
}

// In accelcal files g is the standard acceleration of gravity g_n = 9.80665 m/s^2 ([SI2019]):
// mg and ug are its multiples; the gram is spelled gram, and kg stays the kilogram.
TEST(ModelUnits, LittleGIsStandardGravity) {
  EXPECT_NEAR(value_of(parse(model("a", "g", input("a", 9.80665, "m/s^2")))), 1.0, 1e-15);
  EXPECT_NEAR(value_of(parse(model("a", "mg", input("a", 9.80665, "m/s2")))), 1000.0, 1e-12);
  EXPECT_NEAR(value_of(parse(model("a", "ug", input("a", 1, "mg")))), 1000.0, 1e-12);
  EXPECT_NEAR(value_of(parse(model("a + b", "kg", input("a", 1, "kg") + input("b", 500, "gram")))),
              1.5, 1e-15);
  const std::string e = error_of(model("a + b", "kg", input("a", 1, "kg") + input("b", 500, "g")));
  EXPECT_THAT(e, HasSubstr("'b' (g)"));
  EXPECT_THAT(e, HasSubstr("measure different quantities"));
}

// K1 of the tumble model in A/g: (E90 - E270) / (2 g R) with g = 1 g and R in ohm is the
// number it was before units were checked (0.2 V / (2 * 500 ohm) = 2e-4 A/g).
TEST(ModelUnits, ScaleFactorInAmperesPerG) {
  const auto m = parse(model("(E90 - E270) / (2 * g * R)", "A/g",
                             input("E90", 0.1, "V") + input("E270", -0.1, "V") +
                                 "[input.g]\nvalue = 1\nunit = \"g\"\n" + input("R", 500, "ohm")));
  EXPECT_DOUBLE_EQ(value_of(m), 2e-4);
  const auto mA = parse(model("(E90 - E270) / (2 * g * R)", "mA/g",
                              input("E90", 0.1, "V") + input("E270", -0.1, "V") +
                                  "[input.g]\nvalue = 1\nunit = \"g\"\n" + input("R", 500, "ohm")));
  EXPECT_DOUBLE_EQ(value_of(mA), 0.2);
}

TEST(ModelUnits, UnknownUnitIsRefusedWhereItIsWritten) {
  const std::string e = error_of(model("a", "", input("a", 1, "furlongs_per_week")));
  EXPECT_THAT(e, HasSubstr("(field 'input.a.unit'): unknown unit 'furlongs_per_week'"));
  EXPECT_THAT(error_of(model("a", "parsec/fortnite", input("a", 1, "m"))),
              HasSubstr("(field 'output[1].unit'): unknown unit"));
}

// Temperatures on a scale with an origin (issue 45): their difference is a difference, a
// difference added to one is a temperature, and nothing else that would need the origins.
TEST(ModelUnits, TemperaturesAndTheirDifferences) {
  const std::string temperatures = input("t", 30, "degC") + input("t0", 20, "degC");
  EXPECT_NEAR(value_of(parse(model("t - t0", "K", temperatures))), 10.0, 1e-12);
  EXPECT_NEAR(value_of(parse(model("t - t0", "mK", temperatures))), 10000.0, 1e-9);
  // A temperature plus a difference in another unit of its size: 20 degC + 500 mK.
  EXPECT_NEAR(value_of(parse(model("t0 + d", "degC", temperatures + input("d", 500, "mK")))), 20.5,
              1e-12);
  EXPECT_NEAR(value_of(parse(model("d + t0", "degC", temperatures + input("d", 1, "K")))), 21.0,
              1e-12);
  // As UDUNITS-2 types a product, a temperature times a number is kelvin-sized: no origin.
  EXPECT_NEAR(value_of(parse(model("2 * t0", "K", temperatures))), 40.0, 1e-12);
  // The output's declared unit must match what the equation gives: a temperature is not K.
  EXPECT_THAT(error_of(model("t0 + d", "K", temperatures + input("d", 1, "K"))),
              HasSubstr("declared in K"));
  // Taking a temperature from a difference, or mixing scales with different origins, would
  // need the origins: refused.
  EXPECT_THAT(error_of(model("d - t0", "K", temperatures + input("d", 1, "K"))),
              HasSubstr("a difference may be added to a temperature or taken from it"));
  EXPECT_THAT(error_of(model("t0 + f", "degC", temperatures + input("f", 68, "degF"))),
              HasSubstr("scales with different origins"));
  EXPECT_THAT(error_of(model("max(t0, d)", "degC", temperatures + input("d", 1, "K"))),
              HasSubstr("a temperature on a scale with an origin (degC) and a temperature "
                        "difference"));
  // A temperature difference times a coefficient per degC is a number, as in JCGM 100 H.1.
  EXPECT_NEAR(value_of(parse(
                  model("1 + a * t", "", input("a", 1e-5, "1/degC") + input("t", -0.1, "degC")))),
              1.0 - 1e-6, 1e-18);
}

// Outputs used by other outputs carry their declared unit into them.
TEST(ModelUnits, OutputsReferringToOutputs) {
  const auto m = parse(
      "[[output]]\nname = \"y\"\nunit = \"mm\"\nequation = \"a\"\n"
      "[[output]]\nname = \"z\"\nunit = \"m\"\nequation = \"y + a\"\n" +
      input("a", 1, "mm"));
  EXPECT_NEAR(value_of(m, 0), 1.0, 1e-15);
  EXPECT_NEAR(value_of(m, 1), 0.002, 1e-18);
}

TEST(Units, ParseAndConvert) {
  using units::Unit;
  EXPECT_DOUBLE_EQ(Unit::parse("V").factor_to(Unit::parse("mV")), 1000.0);
  EXPECT_DOUBLE_EQ(Unit::parse("kOhm").factor_to(Unit::parse("ohm")), 1000.0);
  EXPECT_TRUE(Unit::parse("").dimensionless());
  EXPECT_TRUE(Unit::parse("degC").has_offset());
  EXPECT_FALSE(Unit::parse("degC").without_offset().has_offset());
  EXPECT_EQ(Unit::parse("degC").without_offset().factor_to(Unit::parse("K")), 1.0);
  EXPECT_FALSE(Unit::parse("K").has_offset());
  EXPECT_FALSE(Unit::parse("m").commensurable(Unit::parse("s")));
  EXPECT_FALSE(Unit::try_parse("no_such_unit"));
  // Parsed by UDUNITS-2, but not the unit of a quantity: refused.
  for (const char* odd : {"s since 2000-01-01", "m @ 2", "lg(re 1 mW)"}) {
    EXPECT_THROW(Unit::parse(odd), Error) << odd;
  }
  EXPECT_NEAR(Unit::parse("g").factor_to(Unit::parse("m/s^2")), 9.80665, 1e-15);
}

}  // namespace
}  // namespace accelcal::uncertainty
