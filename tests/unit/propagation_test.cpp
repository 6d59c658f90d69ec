#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/uncertainty/propagation.hpp"

namespace accelcal::uncertainty {
namespace {

Input input(const std::string& name, double value, double u) {
  Input in;
  in.name = name;
  in.value = value;
  if (u > 0) in.components.push_back(normal_component(u));
  return in;
}

// A model written in C++, templated on its scalar: the engine differentiates it exactly.
ModelFunction sum_and_difference() {
  return ModelFunction(2, [](auto x) {
    using T = std::remove_cv_t<typename decltype(x)::element_type>;
    return std::vector<T>{x[0] + x[1], x[0] - x[1]};
  });
}

ModelFunction product() {
  return ModelFunction(1, [](auto x) {
    using T = std::remove_cv_t<typename decltype(x)::element_type>;
    return std::vector<T>{x[0] * x[1]};
  });
}

PropagationResult run(const std::vector<Input>& in, const std::vector<Correlation>& corr,
                      const ModelFunction& f, PropagationOptions o = {}) {
  std::vector<std::string> names, units;
  for (std::size_t k = 0; k < f.outputs(); ++k) {
    names.push_back("y" + std::to_string(k));
    units.push_back("");
  }
  return propagate(in, corr, f, names, units, o);
}

// [JCGM100] eq. (13) for y = x1 + x2: u^2 = u1^2 + u2^2 + 2 r u1 u2.
TEST(Propagation, CorrelatedSum) {
  const std::vector<Input> in{input("a", 1.0, 1.0), input("b", 2.0, 2.0)};
  const auto r = run(in, {{"a", "b", 0.5}}, sum_and_difference());
  EXPECT_DOUBLE_EQ(r.outputs[0].value, 3.0);
  EXPECT_DOUBLE_EQ(r.outputs[0].std_uncertainty, std::sqrt(1 + 4 + 2 * 0.5 * 2));
  EXPECT_DOUBLE_EQ(r.outputs[1].std_uncertainty, std::sqrt(1 + 4 - 2 * 0.5 * 2));
  // The budget's shares, correlation row included, add up to 100 %.
  double total = 0;
  for (const auto& row : r.outputs[0].budget) total += row.percent;
  EXPECT_NEAR(total, 100.0, 1e-12);
  ASSERT_EQ(r.outputs[0].budget.size(), 3u);
  EXPECT_EQ(r.outputs[0].budget[2].kind, BudgetRow::Kind::correlation);
  EXPECT_DOUBLE_EQ(r.outputs[0].budget[2].contribution, 2.0);
}

// An output moved to another unit of its quantity (A/g to mA/g, a factor of 1000): values and
// uncertainties scale by it, a correlation row's c_i c_j and its variance by its square, the
// shares stay; the sum of correlated a and b as above.
TEST(Propagation, ExpressedInAnotherUnit) {
  const std::vector<Input> in{input("a", 1.0, 1.0), input("b", 2.0, 2.0)};
  auto r = run(in, {{"a", "b", 0.5}}, sum_and_difference());
  r.outputs[0].unit = "A/g";
  const OutputResult m = expressed_in(r.outputs[0], "mA/g");
  EXPECT_EQ(m.unit, "mA/g");
  EXPECT_DOUBLE_EQ(m.value, 3000.0);
  EXPECT_DOUBLE_EQ(m.std_uncertainty, 1000.0 * std::sqrt(7.0));
  EXPECT_DOUBLE_EQ(m.expanded_uncertainty, 1000.0 * r.outputs[0].expanded_uncertainty);
  EXPECT_DOUBLE_EQ(m.interval_high, 1000.0 * r.outputs[0].interval_high);
  EXPECT_DOUBLE_EQ(m.budget[0].sensitivity, 1000.0);
  EXPECT_DOUBLE_EQ(m.budget[0].contribution, 1000.0);
  EXPECT_DOUBLE_EQ(m.budget[2].sensitivity, 1.0e6);   // c_a c_b
  EXPECT_DOUBLE_EQ(m.budget[2].contribution, 2.0e6);  // a variance
  EXPECT_DOUBLE_EQ(m.budget[2].percent, r.outputs[0].budget[2].percent);
  EXPECT_EQ(m.coverage_factor, r.outputs[0].coverage_factor);
  EXPECT_THROW(expressed_in(r.outputs[0], "V"), Error);  // another quantity
}

// [JCGM102]: y1 = a + b and y2 = a - b with independent a, b have covariance u_a^2 - u_b^2.
TEST(Propagation, CovarianceOfOutputs) {
  const std::vector<Input> in{input("a", 1.0, 1.0), input("b", 2.0, 2.0)};
  const auto r = run(in, {}, sum_and_difference());
  EXPECT_DOUBLE_EQ(r.covariance(0, 1), 1.0 - 4.0);
  EXPECT_DOUBLE_EQ(r.correlation(0, 1), -3.0 / 5.0);
  EXPECT_DOUBLE_EQ(r.correlation(0, 0), 1.0);
}

// y = a b with independent normal inputs: the exact variance is b^2 u_a^2 + a^2 u_b^2 +
// u_a^2 u_b^2, and [JCGM100] eq. (14) adds exactly the last term.
TEST(Propagation, SecondOrderTermsOfAProduct) {
  const std::vector<Input> in{input("a", 2.0, 0.5), input("b", 0.1, 0.3)};
  PropagationOptions o;
  o.order = 2;
  o.second_order_warning = 0.01;
  const auto r = run(in, {}, product(), o);
  const double first = 0.1 * 0.1 * 0.25 + 4.0 * 0.09;
  EXPECT_DOUBLE_EQ(r.outputs[0].first_order_std_uncertainty, std::sqrt(first));
  EXPECT_NEAR(r.outputs[0].std_uncertainty, std::sqrt(first + 0.25 * 0.09), 1e-15);
  EXPECT_EQ(r.outputs[0].budget.back().kind, BudgetRow::Kind::higher_order);
  EXPECT_EQ(r.outputs[0].warnings.size(), 1u);  // the terms change u_c by 3.1 % > 1 %
}

TEST(Propagation, WarnsWhenFirstOrderMissesSecondOrderTerms) {
  // a = 0: first order sees nothing of b.
  const std::vector<Input> in{input("a", 0.0, 0.5), input("b", 0.1, 0.3)};
  const auto r = run(in, {}, product());
  ASSERT_EQ(r.outputs[0].warnings.size(), 1u);
  EXPECT_NE(r.outputs[0].warnings[0].find("they are not included"), std::string::npos);
}

TEST(Propagation, CoverageFactorFixedOrFromStudentT) {
  std::vector<Input> in{input("a", 1.0, 1.0)};
  in[0].components[0].dof = 10;
  auto one = ModelFunction(1, [](auto x) {
    using T = std::remove_cv_t<typename decltype(x)::element_type>;
    return std::vector<T>{x[0]};
  });
  auto r = run(in, {}, one);
  EXPECT_DOUBLE_EQ(r.outputs[0].dof_eff, 10.0);
  EXPECT_NEAR(r.outputs[0].coverage_factor, 2.228, 0.0005);  // t_0.975(10), GUM Table G.2
  PropagationOptions o;
  o.coverage_factor = 2.0;
  r = run(in, {}, one, o);
  EXPECT_DOUBLE_EQ(r.outputs[0].expanded_uncertainty, 2.0);
  EXPECT_FALSE(r.outputs[0].coverage_probability);
}

TEST(Propagation, SortsBudgetByShare) {
  const std::vector<Input> in{input("a", 1.0, 1.0), input("b", 2.0, 2.0)};
  PropagationOptions o;
  o.sort = PropagationOptions::Sort::share;
  const auto r = run(in, {}, sum_and_difference(), o);
  EXPECT_EQ(r.outputs[0].budget[0].input, "b");
}

TEST(CorrelationMatrix, RejectsContradictions) {
  const std::vector<Input> in{input("a", 0, 1), input("b", 0, 1), input("c", 0, 1)};
  // a ~ b and b ~ c strongly, a ~ c strongly anti-correlated: impossible.
  try {
    correlation_matrix(in, {{"a", "b", 0.9}, {"b", "c", 0.9}, {"a", "c", -0.9}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not positive semi-definite"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("a, b, c"), std::string::npos) << e.what();
  }
  EXPECT_THROW(correlation_matrix(in, {{"a", "z", 0.1}}), Error);
  EXPECT_THROW(correlation_matrix(in, {{"a", "a", 0.1}}), Error);
  EXPECT_THROW(correlation_matrix(in, {{"a", "b", 1.1}}), Error);
  EXPECT_THROW(correlation_matrix(in, {{"a", "b", 0.1}, {"b", "a", 0.2}}), Error);
  EXPECT_NO_THROW(correlation_matrix(in, {{"a", "b", 1.0}}));  // singular but valid
}

TEST(Propagation, SecondOrderNeedsIndependentInputs) {
  const std::vector<Input> in{input("a", 1.0, 1.0), input("b", 2.0, 2.0)};
  PropagationOptions o;
  o.order = 2;
  EXPECT_THROW(run(in, {{"a", "b", 0.5}}, sum_and_difference(), o), Error);
}

TEST(Propagation, NonFiniteOutputIsAnError) {
  const std::vector<Input> in{input("a", -1.0, 0.1)};
  auto f = ModelFunction(1, [](auto x) {
    using std::log;
    using ad::log;
    using T = std::remove_cv_t<typename decltype(x)::element_type>;
    return std::vector<T>{log(x[0])};
  });
  EXPECT_THROW(run(in, {}, f), Error);
}

}  // namespace
}  // namespace accelcal::uncertainty
