#include <gtest/gtest.h>

#include "error_message.hpp"

#include <cmath>
#include <string>

#include "accelcal/uncertainty/model_file.hpp"

namespace accelcal::uncertainty {
namespace {

ModelFile parse(const std::string& text) {
  return parse_model_file(text, "m.toml");
}

std::string error_of(const std::string& text) {
  return testing::error_message([&] { parse(text); });
}

const std::string kOutput = "[[output]]\nname = \"y\"\nequation = \"a + b\"\n";

TEST(ModelFile, ReadsInputsInFileOrderWithComponents) {
  const auto m = parse(
      "title = \"t\"\ncoverage = 0.99\n" + kOutput +
      "[input.b]\nvalue = 2\nunit = \"V\"\nstd_uncertainty = 0.1\ndof = 9\n"
      "[input.a]\nvalue = 1\nunit = \"V\"\n"
      "[[input.a.component]]\nname = \"gain\"\ndistribution = \"rectangular\"\nhalf_width = 0.3\n"
      "[[input.a.component]]\nname = \"noise\"\nstd_uncertainty = 0.02\ndof = 4\n");
  EXPECT_EQ(m.title, "t");
  EXPECT_DOUBLE_EQ(m.options.coverage_probability, 0.99);
  ASSERT_EQ(m.inputs.size(), 2u);
  EXPECT_EQ(m.inputs[0].name, "b");  // file order, not sorted
  EXPECT_EQ(m.inputs[0].unit, "V");
  EXPECT_DOUBLE_EQ(m.inputs[0].components[0].dof, 9.0);
  ASSERT_EQ(m.inputs[1].components.size(), 2u);
  EXPECT_EQ(m.inputs[1].components[0].name, "gain");
  EXPECT_DOUBLE_EQ(m.inputs[1].components[0].std_uncertainty, 0.3 / std::sqrt(3.0));
  const auto y = m.function()(std::vector<double>{2.0, 1.0});
  EXPECT_DOUBLE_EQ(y[0], 3.0);
}

TEST(ModelFile, DistributionsAndDefaults) {
  const auto m = parse(kOutput +
                       "[input.a]\nvalue = 1\nexpanded_uncertainty = 0.2\ncoverage_factor = 2\n"
                       "[input.b]\ndistribution = \"rectangular\"\nlower = 1.0\nupper = 3.0\n");
  EXPECT_DOUBLE_EQ(m.inputs[0].components[0].std_uncertainty, 0.1);
  EXPECT_EQ(m.inputs[0].components[0].distribution, Distribution::normal);
  EXPECT_DOUBLE_EQ(m.inputs[1].value, 2.0);  // the midpoint
  EXPECT_DOUBLE_EQ(m.inputs[1].components[0].half_width, 1.0);
}

TEST(ModelFile, TypeAFromSamples) {
  const auto m = parse(kOutput + "[input.a]\nsamples = [1.0, 2.0, 3.0]\n[input.b]\nvalue = 0\n");
  EXPECT_DOUBLE_EQ(m.inputs[0].value, 2.0);
  EXPECT_DOUBLE_EQ(m.inputs[0].components[0].std_uncertainty, 1.0 / std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(m.inputs[0].components[0].dof, 2.0);
  EXPECT_TRUE(m.inputs[1].components.empty());  // exact
}

TEST(ModelFile, OutputsMayUseOtherOutputsInAnyOrder) {
  const auto m = parse(
      "[[output]]\nname = \"z\"\nequation = \"2 * y\"\n"
      "[[output]]\nname = \"y\"\nequation = \"a * b\"\n"
      "[input.a]\nvalue = 3\n[input.b]\nvalue = 4\n");
  const auto y = m.function()(std::vector<double>{3.0, 4.0});
  EXPECT_DOUBLE_EQ(y[0], 24.0);
  EXPECT_DOUBLE_EQ(y[1], 12.0);
}

TEST(ModelFile, WarnsAboutUnusedInputs) {
  const auto m =
      parse(kOutput + "[input.a]\nvalue = 1\n[input.b]\nvalue = 1\n[input.c]\nvalue = 1\n");
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0], "input 'c' is not used by any output");
}

TEST(ModelFile, ErrorsNameTheCulpritAndTheLine) {
  const std::string ab = "[input.a]\nvalue = 1\n[input.b]\nvalue = 1\n";
  EXPECT_EQ(error_of(kOutput + ab + "[input.c]\nvalue = 1\nhalfwidth = 2\n"),
            "m.toml:10:1 (field 'input.c.halfwidth'): unknown key 'halfwidth' in input.c: "
            "expected one of value, unit, description, distribution, std_uncertainty, "
            "expanded_uncertainty, coverage_factor, half_width, lower, upper, scale, dof, beta, "
            "samples, component");
  EXPECT_EQ(error_of(kOutput + "[input.a]\nvalue = 1\ndistribution = \"rectangular\"\nhalf_width "
                               "= -0.5\n[input.b]\nvalue = 1\n"),
            "m.toml:7:14 (field 'input.a.half_width'): 'half_width' must be >= 0, got -0.5");
  EXPECT_EQ(error_of(kOutput + "[input.a]\nvalue = \"one\"\n[input.b]\nvalue = 1\n"),
            "m.toml:5:9 (field 'input.a.value'): 'value' must be a number");
  EXPECT_EQ(error_of(kOutput + "[input.a]\nunit = \"V\"\n[input.b]\nvalue = 1\n"),
            "m.toml:4:1 (field 'input.a'): input 'a' needs a 'value' (its estimate)");
  EXPECT_EQ(error_of("[[output]]\nname = \"y\"\nequation = \"a + sinn(b)\"\n" + ab),
            "m.toml:3:17 (field 'output.y.equation'): unknown function 'sinn': expected one of "
            "sin cos tan asin acos atan atan2 exp log log10 sqrt abs pow min max (column 5 of "
            "the equation)");
  EXPECT_EQ(error_of("[[output]]\nname = \"y\"\nequation = \"a + E91\"\n" + ab),
            "m.toml:3:17 (field 'output.y.equation'): undefined name 'E91' in the equation of "
            "output 'y' (column 5): not an input or an output");
  EXPECT_EQ(error_of(kOutput + "[input.a]\nvalue = 1\ndistribution = \"uniform\"\n"
                               "half_width = 1\n[input.b]\nvalue = 1\n"),
            "m.toml:6:16 (field 'input.a.distribution'): unknown distribution 'uniform': "
            "expected normal, rectangular, triangular, arcsine, student_t, trapezoidal or type_a");
  EXPECT_EQ(error_of(kOutput + "[input.a]\nvalue = 1\nhalf_width = 1\n[input.b]\nvalue = 1\n"),
            "m.toml:4:1 (field 'input.a'): say which distribution these parameters describe: add "
            "distribution = \"rectangular\" (or triangular, arcsine, trapezoidal, student_t)");
  EXPECT_EQ(error_of(kOutput + "[input.a]\nvalue = 1\nstd_uncertainty = 1\nhalf_width = 2\n"
                               "[input.b]\nvalue = 1\n"),
            "m.toml:7:14 (field 'input.a.half_width'): 'half_width' does not apply to a normal "
            "distribution");
  EXPECT_EQ(error_of("title = 3\n"), "m.toml:1:9 (field 'title'): 'title' must be a string");
  EXPECT_TRUE(error_of("title = \"x\n").starts_with("m.toml:1:"));
  EXPECT_EQ(error_of("title = \"x\"\n"),
            "m.toml:1:1 (field 'output'): no [[output]]: a model needs at least one output with a "
            "name and an equation");
  EXPECT_EQ(error_of(kOutput + "[input.a]\nvalue = 1\ndistribution = \"rectangular\"\nlower = 0\n"
                               "upper = 4\n[input.b]\nvalue = 1\n"),
            "m.toml:7:9 (field 'input.a.lower'): 'value' 1 is not the midpoint 2 of [lower, "
            "upper]: leave 'value' out, or give half_width");
}

TEST(ModelFile, CycleBetweenOutputs) {
  const std::string text =
      "[[output]]\nname = \"y\"\nequation = \"z + a\"\n"
      "[[output]]\nname = \"z\"\nequation = \"2 * y\"\n[input.a]\nvalue = 1\n";
  EXPECT_EQ(error_of(text),
            "m.toml:3:13 (field 'output.y.equation'): the outputs refer to each other in a cycle: "
            "y -> z -> y");
}

TEST(ModelFile, CorrelationErrors) {
  const std::string ab = kOutput +
                         "[input.a]\nvalue = 1\nstd_uncertainty = 1\n"
                         "[input.b]\nvalue = 1\nstd_uncertainty = 1\n";
  EXPECT_EQ(error_of(ab + "[[correlation]]\ninputs = [\"a\", \"q\"]\ncoefficient = 0.5\n"),
            "m.toml:11:10 (field 'correlation[1].inputs'): 'q' is not an input");
  EXPECT_EQ(error_of(ab + "[[correlation]]\ninputs = [\"a\", \"b\"]\ncoefficient = 1.5\n"),
            "m.toml:12:15 (field 'correlation[1].coefficient'): 'coefficient' must lie in [-1, "
            "1], got 1.5");
  const std::string abc = ab + "[input.c]\nvalue = 1\nstd_uncertainty = 1\n";
  const std::string e = error_of(abc +
                                 "[[correlation]]\ninputs = [\"a\", \"b\"]\ncoefficient = 0.9\n"
                                 "[[correlation]]\ninputs = [\"b\", \"c\"]\ncoefficient = 0.9\n"
                                 "[[correlation]]\ninputs = [\"a\", \"c\"]\ncoefficient = -0.9\n");
  EXPECT_NE(e.find("not positive semi-definite"), std::string::npos) << e;
  EXPECT_NE(e.find("correlations among a, b, c"), std::string::npos) << e;
}

}  // namespace
}  // namespace accelcal::uncertainty
