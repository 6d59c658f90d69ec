// Degrees of freedom with correlated inputs and with second-order terms, and the cases where
// the law of propagation says nothing (a zero first-order u_c, a singular sensitivity).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "error_message.hpp"

#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "accelcal/uncertainty/coverage.hpp"
#include "accelcal/uncertainty/model_file.hpp"

namespace accelcal::uncertainty {
namespace {

using ::testing::HasSubstr;

PropagationResult evaluate(const std::string& text, int order = 1) {
  const ModelFile m = parse_model_file(text, "m.toml");
  PropagationOptions o = m.options;
  o.order = order;
  return propagate(m.inputs, m.correlations, m.function(), m.output_names(), m.output_units(), o);
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& w : v) s += w + "\n";
  return s;
}

const std::string kSum = "[[output]]\nname = \"y\"\nequation = \"a + b\"\n";

// Correlated inputs whose nu differ: no exact formula holds, so the group counts with the
// smallest nu of its components (a conservative rule, stated in dof_note). Before, there was no
// nu_eff and k = 1.96, whose interval covered about 93 % for a 95 % statement
// (CorrelatedDof.TheSmallestNuRuleCoversWhatItStates).
TEST(CorrelatedDof, SmallestNuWhenTheInputsNuDiffer) {
  const auto r = evaluate(kSum +
                          "[input.a]\nvalue = 1\nstd_uncertainty = 0.1\ndof = 4\n"
                          "[input.b]\nvalue = 2\nstd_uncertainty = 0.1\ndof = 9\n"
                          "[[correlation]]\ninputs = [\"a\", \"b\"]\ncoefficient = 0.5\n");
  const auto& y = r.outputs[0];
  EXPECT_EQ(y.dof_method, DofMethod::smallest_nu_in_group);
  EXPECT_EQ(y.dof_eff, 4.0);
  EXPECT_NEAR(y.coverage_factor, 2.776445, 1e-6);  // t_0.975(4), [JCGM100] Table G.2: 2.78
  EXPECT_THAT(y.dof_note, HasSubstr("a, b count as one group with the smallest nu of its "
                                    "components, 4 (their nu differ"));
  EXPECT_THAT(joined(y.warnings), ::testing::Not(HasSubstr("no nu_eff")));
}

// A model file says whether correlated inputs come from one joint sample: false takes the
// smallest-nu rule even where their nu agree; true with nu that differ is a contradiction;
// unsaid, one sample is assumed where the nu agree, and the note says it was assumed.
TEST(CorrelatedDof, AJointSampleIsStatedOrAssumedAndSaid) {
  const std::string inputs =
      "[input.a]\nvalue = 1\nstd_uncertainty = 0.1\ndof = 4\n"
      "[input.b]\nvalue = 2\nstd_uncertainty = 0.2\ndof = 4\n";
  const std::string pair = "[[correlation]]\ninputs = [\"a\", \"b\"]\ncoefficient = 0.5\n";
  const auto assumed = evaluate(kSum + inputs + pair).outputs[0];
  EXPECT_EQ(assumed.dof_method, DofMethod::correlated_groups);
  EXPECT_THAT(assumed.dof_note, HasSubstr("assumed to be from one set of simultaneous"));
  const auto stated = evaluate(kSum + inputs + pair + "joint_sample = true\n").outputs[0];
  EXPECT_THAT(stated.dof_note, HasSubstr("as stated, from one set of simultaneous"));
  const auto apart = evaluate(kSum + inputs + pair + "joint_sample = false\n").outputs[0];
  EXPECT_EQ(apart.dof_method, DofMethod::smallest_nu_in_group);
  EXPECT_THAT(apart.dof_note, HasSubstr("evaluated apart, joint_sample = false"));
  std::string differ = inputs;
  replace_all(differ, "dof = 4\n[input.b]", "dof = 9\n[input.b]");
  EXPECT_THAT(
      testing::error_message([&] { evaluate(kSum + differ + pair + "joint_sample = true\n"); }),
      HasSubstr("do not share one nu"));
  EXPECT_THAT(
      testing::error_message([&] { evaluate(kSum + inputs + pair + "joint_sample = 1\n"); }),
      HasSubstr("'joint_sample' is true"));
}

// The coverage the rule gives, simulated: x1 the mean of 6 and x2 of 11 observations of a pair
// correlated 0.8 (the first 6 pairs shared), so r(x1, x2) = 0.8 sqrt(6/11) and nu = 5 and 10.
// Over 20000 repetitions the interval y +- k u_c of y = x1 + x2 must cover the true 0 at least
// 94.5 % of the time for its 95 % (the binomial standard error is 0.15 %); with k = 1.96, as
// before, it covers about 93 %.
TEST(CorrelatedDof, TheSmallestNuRuleCoversWhatItStates) {
  std::mt19937_64 rng(20261224);
  std::normal_distribution<double> z;
  const double rho = 0.8, r = rho * std::sqrt(6.0 / 11.0);
  const int trials = 20000;
  int covered = 0, covered_normal = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> a, b;
    for (int k = 0; k < 11; ++k) {
      const double z1 = z(rng), z2 = z(rng);
      if (k < 6) a.push_back(z1);
      b.push_back(rho * z1 + std::sqrt(1.0 - rho * rho) * z2);
    }
    const TypeA x1 = type_a_component(a), x2 = type_a_component(b);
    Input i1{"x1", "", x1.mean, {x1.component}, ""}, i2{"x2", "", x2.mean, {x2.component}, ""};
    const auto out =
        propagate({i1, i2}, {{"x1", "x2", r}},
                  ModelFunction(1,
                                [](auto x) {
                                  using T = std::remove_cv_t<typename decltype(x)::element_type>;
                                  return std::vector<T>{x[0] + x[1]};
                                }),
                  {"y"}, {""}, PropagationOptions{})
            .outputs[0];
    covered += std::abs(out.value) <= out.expanded_uncertainty ? 1 : 0;
    covered_normal += std::abs(out.value) <= 1.959964 * out.std_uncertainty ? 1 : 0;
  }
  const double coverage = static_cast<double>(covered) / trials;
  const double normal = static_cast<double>(covered_normal) / trials;
  std::cout << "[ coverage ] smallest nu: " << coverage << ", k = 1.96: " << normal << "\n";
  EXPECT_GE(coverage, 0.945);
  EXPECT_LT(normal, 0.94);
}

// Correlated inputs from one set of n = 5 simultaneous observations (nu = 4 each) and an
// independent Type B input of infinite nu: the group counts once with nu = 4, so nu_eff =
// u_c^4 / (V_group^2 / 4), between the smallest nu and the sum of the inputs' nu.
TEST(CorrelatedDof, GroupOfSimultaneousObservations) {
  const auto r = evaluate(
      "[[output]]\nname = \"y\"\nequation = \"a + b + c\"\n"
      "[input.a]\nvalue = 1\nstd_uncertainty = 0.1\ndof = 4\n"
      "[input.b]\nvalue = 2\nstd_uncertainty = 0.2\ndof = 4\n"
      "[input.c]\nvalue = 3\nstd_uncertainty = 0.1\n"
      "[[correlation]]\ninputs = [\"a\", \"b\"]\ncoefficient = -0.5\n");
  const auto& y = r.outputs[0];
  const double group = 0.01 + 0.04 + 2 * -0.5 * 0.1 * 0.2;  // c^T U c of a and b: 0.03
  const double uc2 = group + 0.01;
  EXPECT_EQ(y.dof_method, DofMethod::correlated_groups);
  EXPECT_NEAR(y.dof_eff, uc2 * uc2 / (group * group / 4.0), 1e-12);
  EXPECT_GE(y.dof_eff, 4.0);
  EXPECT_THAT(y.dof_note, HasSubstr("a, b count as one group with nu = 4"));
}

// nu_eff below 1 (a Type B input given dof = 0.5) is not raised to 1 silently.
TEST(CorrelatedDof, NuBelowOneIsSaid) {
  const auto r = evaluate(kSum +
                          "[input.a]\nvalue = 1\nstd_uncertainty = 0.1\ndof = 0.5\n"
                          "[input.b]\nvalue = 2\n");
  EXPECT_NEAR(r.outputs[0].dof_eff, 0.5, 1e-15);
  EXPECT_THAT(joined(r.outputs[0].warnings), HasSubstr("below 1: k = 12.706"));
}

// At a stationary point the first-order u_c is exactly 0: 1 - cos(T) at T = 0 and the
// comparison loss x1^2 at x1 = 0. The output warns instead of stating U = 0.
TEST(SilentZeros, FirstOrderZeroIsWarned) {
  for (const char* eq : {"1 - cos(T)", "T^2"}) {
    SCOPED_TRACE(eq);
    const auto r = evaluate(std::string("[[output]]\nname = \"y\"\nequation = \"") + eq +
                            "\"\n[input.T]\nvalue = 0\nstd_uncertainty = 0.01\n");
    const auto& y = r.outputs[0];
    EXPECT_EQ(y.first_order_std_uncertainty, 0.0);
    EXPECT_THAT(joined(y.warnings), HasSubstr("the first-order u_c of y is 0"));
    EXPECT_THAT(joined(y.warnings), HasSubstr("--order 2"));
    // With the second-order terms u_c is sqrt(1/2 f''^2 u^4): f'' = 1 for 1 - cos, 2 for T^2.
    const auto r2 = evaluate(std::string("[[output]]\nname = \"y\"\nequation = \"") + eq +
                                 "\"\n[input.T]\nvalue = 0\nstd_uncertainty = 0.01\n",
                             2);
    const double f2 = std::string(eq) == "T^2" ? 2.0 : 1.0;
    EXPECT_NEAR(r2.outputs[0].std_uncertainty, std::sqrt(0.5) * f2 * 1e-4, 1e-18);
  }
}

// A + sqrt(Z) at Z = 0: the sensitivity to Z is infinite; the error names Z, not A (whose
// sensitivity was 1 + 0/0 = NaN before).
TEST(SilentZeros, SingularSensitivityNamesItsInput) {
  const std::string e = testing::error_message([] {
    evaluate(
        "[[output]]\nname = \"y\"\nequation = \"A + sqrt(Z)\"\n"
        "[input.A]\nvalue = 1\nstd_uncertainty = 0.1\n"
        "[input.Z]\nvalue = 0\nstd_uncertainty = 0.1\n");
  });
  EXPECT_THAT(e, HasSubstr("the sensitivity of output 'y' to input 'Z' is not finite"));
}

TEST(Satterthwaite, OverVarianceTerms) {
  // [JCGM100] eq. (G.2b) as the special case: contributions 3 and 4 with nu 3 and 8.
  const std::vector<VarianceTerm> t{{9.0, 3.0}, {16.0, 8.0}};
  EXPECT_NEAR(satterthwaite(t), 625.0 / (81.0 / 3.0 + 256.0 / 8.0), 1e-12);
  const std::vector<double> c{3.0, 4.0}, nu{3.0, 8.0};
  EXPECT_NEAR(satterthwaite(t), welch_satterthwaite(5.0, c, nu), 1e-12);
  EXPECT_TRUE(std::isinf(satterthwaite(std::vector<VarianceTerm>{{1.0, kInfiniteDof}})));
}

}  // namespace
}  // namespace accelcal::uncertainty
