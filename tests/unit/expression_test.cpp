#include <gtest/gtest.h>

#include "error_message.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "accelcal/uncertainty/expression.hpp"

namespace accelcal::uncertainty {
namespace {

double eval(const std::string& text, const std::vector<double>& x = {}) {
  return Expression::parse(text).evaluate<double>(std::span<const double>(x));
}

std::string error_of(const std::string& text) {
  return testing::error_message([&] {
    Expression::parse(text, SourceLocation{"m.toml", 7, 13, "output.K1.equation"});
  });
}

TEST(Expression, PrecedenceAndAssociativity) {
  EXPECT_DOUBLE_EQ(eval("1 + 2 * 3"), 7.0);
  EXPECT_DOUBLE_EQ(eval("(1 + 2) * 3"), 9.0);
  EXPECT_DOUBLE_EQ(eval("10 - 4 - 3"), 3.0);
  EXPECT_DOUBLE_EQ(eval("24 / 4 / 3"), 2.0);
  EXPECT_DOUBLE_EQ(eval("2 ^ 3 ^ 2"), 512.0);  // right-associative
  EXPECT_DOUBLE_EQ(eval("-2 ^ 2"), -4.0);      // -(2^2)
  EXPECT_DOUBLE_EQ(eval("2 ^ -1"), 0.5);
  EXPECT_DOUBLE_EQ(eval("--3"), 3.0);
  EXPECT_DOUBLE_EQ(eval("+3 * -2"), -6.0);
  EXPECT_DOUBLE_EQ(eval("1.5e-3 * 2"), 3e-3);
  EXPECT_DOUBLE_EQ(eval(".5 + 1."), 1.5);
}

TEST(Expression, FunctionsAndConstants) {
  EXPECT_DOUBLE_EQ(eval("sin(pi / 2)"), 1.0);
  EXPECT_DOUBLE_EQ(eval("cos(0) + tan(0)"), 1.0);
  EXPECT_DOUBLE_EQ(eval("asin(1)"), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(eval("acos(1) + atan(1)"), std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(eval("atan2(1, -1)"), 3 * std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(eval("exp(log(3))"), 3.0);
  EXPECT_DOUBLE_EQ(eval("log10(1000)"), 3.0);
  EXPECT_DOUBLE_EQ(eval("sqrt(16) + abs(-2)"), 6.0);
  EXPECT_DOUBLE_EQ(eval("pow(2, 10)"), 1024.0);
  EXPECT_DOUBLE_EQ(eval("min(3, 2) + max(3, 2)"), 5.0);
}

TEST(Expression, VariablesBySlotInOrderOfFirstUse) {
  const auto e = Expression::parse("b * a + b");
  ASSERT_EQ(e.names().size(), 2u);
  EXPECT_EQ(e.names()[0], "b");
  EXPECT_EQ(e.names()[1], "a");
  EXPECT_EQ(e.name_column(1), 5u);
  const std::vector<double> x{2.0, 5.0};  // b, a
  EXPECT_DOUBLE_EQ(e.evaluate<double>(std::span<const double>(x)), 12.0);
}

TEST(Expression, ConstantExponentWorksForNegativeBase) {
  const std::vector<double> x{-3.0};
  EXPECT_DOUBLE_EQ(Expression::parse("x^2").evaluate<double>(std::span<const double>(x)), 9.0);
  EXPECT_DOUBLE_EQ(Expression::parse("x^(1+2)").evaluate<double>(std::span<const double>(x)), -27);
}

// Derivatives of the tree by dual numbers against the derivative written by hand.
TEST(Expression, ExactDerivativeThroughTheTree) {
  const auto e = Expression::parse("(cos(t0)*(E90 - E270)) / (2*g*R) + sqrt(E90^2) * atan2(t0, R)");
  // slots: t0, E90, E270, g, R
  const std::vector<double> x{1e-3, 0.1, -0.1, 1.0, 500.0};
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<ad::Dual<double>> xd;
    for (std::size_t k = 0; k < x.size(); ++k) xd.emplace_back(x[k], k == i ? 1.0 : 0.0);
    const double d = e.evaluate<ad::Dual<double>>(std::span<const ad::Dual<double>>(xd)).d;
    const double t0 = x[0], e90 = x[1], e270 = x[2], g = x[3], r = x[4];
    const double a = std::atan2(t0, r);
    const double expected[] = {
        -std::sin(t0) * (e90 - e270) / (2 * g * r) + e90 * r / (t0 * t0 + r * r),
        std::cos(t0) / (2 * g * r) + a, -std::cos(t0) / (2 * g * r),
        -std::cos(t0) * (e90 - e270) / (2 * g * g * r),
        -std::cos(t0) * (e90 - e270) / (2 * g * r * r) - e90 * t0 / (t0 * t0 + r * r)};
    EXPECT_NEAR(d, expected[i], 1e-15 * std::max(1.0, std::abs(expected[i]))) << e.names()[i];
  }
}

TEST(Expression, SubstituteInlinesOtherExpressions) {
  const auto inner = Expression::parse("a * 2");  // over new list [a, b]
  const auto outer = Expression::parse("K + b");  // K is replaced by inner
  const auto s = outer.substitute({-1, 1}, {&inner, nullptr}, {"a", "b"});
  const std::vector<double> x{3.0, 4.0};
  EXPECT_DOUBLE_EQ(s.evaluate<double>(std::span<const double>(x)), 10.0);
}

TEST(Expression, ErrorsPointAtTheColumn) {
  EXPECT_EQ(error_of("sinn(x)"),
            "m.toml:7:13 (field 'output.K1.equation'): unknown function 'sinn': expected one of "
            "sin cos tan asin acos atan atan2 exp log log10 sqrt abs pow min max (column 1 of "
            "the equation)");
  EXPECT_EQ(error_of("(a + b"),
            "m.toml:7:19 (field 'output.K1.equation'): missing ')' to close the '(' at column 1 "
            "(column 7 of the equation)");
  EXPECT_EQ(error_of("a + * b"),
            "m.toml:7:17 (field 'output.K1.equation'): unexpected '*': expected a number, a name "
            "or '(' (column 5 of the equation)");
  EXPECT_EQ(error_of("a b"),
            "m.toml:7:15 (field 'output.K1.equation'): unexpected 'b': expected an operator or "
            "the end (column 3 of the equation)");
  EXPECT_EQ(error_of(""),
            "m.toml:7:13 (field 'output.K1.equation'): the equation is empty: expected an "
            "expression (column 1 of the equation)");
  EXPECT_NE(error_of("atan2(x)").find("atan2() takes 2 arguments, got 1"), std::string::npos);
  EXPECT_NE(error_of("2x").find("unexpected 'x' after the number '2'"), std::string::npos);
  EXPECT_NE(error_of("1e999").find("malformed or out-of-range number"), std::string::npos);
  EXPECT_NE(error_of("a +").find("the equation ends where an operand was expected"),
            std::string::npos);
  EXPECT_NE(error_of("sin(x").find("missing ')' to close the call of sin()"), std::string::npos);
  EXPECT_NE(error_of("a # b").find("unexpected '#'"), std::string::npos);
}

TEST(Expression, NestingIsBounded) {
  const std::string deep = std::string(5000, '(') + "x" + std::string(5000, ')');
  EXPECT_NE(error_of(deep).find("nests deeper than"), std::string::npos);
  const std::string minus = std::string(5000, '-') + "x";
  EXPECT_NE(error_of(minus).find("nests deeper than"), std::string::npos);
}

}  // namespace
}  // namespace accelcal::uncertainty
