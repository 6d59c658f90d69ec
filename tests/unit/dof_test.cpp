// Degrees of freedom with correlated inputs and with second-order terms, and the cases where
// the law of propagation says nothing (a zero first-order u_c, a singular sensitivity).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "error_message.hpp"

#include <cmath>
#include <string>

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

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& w : v) s += w + "\n";
  return s;
}

const std::string kSum = "[[output]]\nname = \"y\"\nequation = \"a + b\"\n";

// Correlated inputs whose nu differ: no formula for nu_eff holds, so there is none, k is the
// normal distribution's, and a warning says so. Before, Welch-Satterthwaite ignored the
// correlation and gave nu_eff = 5.9 here (k = 2.57).
TEST(CorrelatedDof, UnavailableWhenTheInputsNuDiffer) {
  const auto r = evaluate(kSum +
                          "[input.a]\nvalue = 1\nstd_uncertainty = 0.1\ndof = 4\n"
                          "[input.b]\nvalue = 2\nstd_uncertainty = 0.1\ndof = 9\n"
                          "[[correlation]]\ninputs = [\"a\", \"b\"]\ncoefficient = 0.5\n");
  const auto& y = r.outputs[0];
  EXPECT_EQ(y.dof_method, DofMethod::unavailable);
  EXPECT_TRUE(std::isinf(y.dof_eff));
  EXPECT_NEAR(y.coverage_factor, 1.959964, 1e-6);
  EXPECT_THAT(joined(y.warnings), HasSubstr("y has no nu_eff"));
  EXPECT_THAT(joined(y.warnings), HasSubstr("--mc"));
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
