// The uncertainty engine against published results: [JCGM100] H.1, [JCGM101] 9.2 and 9.3 (GUF
// results), and [YuXiong2018] eq. (18). Each test reads the model file shipped in examples/, so
// the examples are checked too. Tolerances are half a unit in the last published digit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "accelcal/uncertainty/coverage.hpp"
#include "accelcal/uncertainty/model_file.hpp"

namespace accelcal::uncertainty {
namespace {

ModelFile example(const std::string& relative) {
  return read_model_file(std::string(ACCELCAL_SOURCE_DIR) + "/examples/" + relative);
}

OutputResult evaluate(const ModelFile& m, PropagationOptions o) {
  return propagate(m.inputs, m.correlations, m.function(), m.output_names(), m.output_units(), o)
      .outputs.at(0);
}

OutputResult evaluate(const ModelFile& m) {
  return evaluate(m, m.options);
}

constexpr double nm = 1e-6;  // mm

// [JCGM100] H.3.4: the thermometer's correction b = y1 + y2 (t - t0) at t = 30 degC from the
// line's coefficients and their correlation: b = -0.1494 degC, u = 0.0041 degC. The model is
// written as the GUM writes it, with t and t0 in degC: their difference is a temperature
// difference and y1 plus it a temperature (issue 45: the sum was refused before).
TEST(GumH3, CorrectionOfTheThermometerAsWritten) {
  const ModelFile m = example("uncertainty/gum-h3-thermometer-correction.toml");
  EXPECT_EQ(m.output_units().at(0), "degC");
  const auto r = evaluate(m);
  EXPECT_NEAR(r.value, -0.1494, 0.00005);
  EXPECT_NEAR(r.std_uncertainty, 0.0041, 0.00005);
}

// [JCGM100] H.1: l = 50.000838 mm, u_c = 32 nm, nu_eff = 16, k99 = 2.92, U99 = 93 nm.
TEST(GumH1, EndGaugeFirstOrder) {
  const auto r = evaluate(example("uncertainty/gum-h1-end-gauge.toml"));
  EXPECT_NEAR(r.value, 50.000838, 0.0000005);
  EXPECT_NEAR(r.std_uncertainty, 32 * nm, 0.5 * nm);
  EXPECT_EQ(std::floor(r.dof_eff), 16.0);
  EXPECT_NEAR(r.coverage_factor, 2.92, 0.005);
  // U99 = k u_c = 92.5 nm unrounded; the published 93 nm is 2.92 x 32 nm, u_c rounded first.
  // The rounding of u_c (+-0.5 nm) carries +-1.46 nm into U.
  EXPECT_NEAR(r.expanded_uncertainty, 93 * nm, 2.92 * 0.5 * nm);
  EXPECT_NEAR(r.expanded_uncertainty, r.coverage_factor * r.std_uncertainty, 1e-18);
}

// [JCGM100] H.1.7: with the second-order terms u_c = 34 nm.
TEST(GumH1, EndGaugeSecondOrder) {
  const ModelFile m = example("uncertainty/gum-h1-end-gauge.toml");
  PropagationOptions o = m.options;
  o.order = 2;
  const auto r = evaluate(m, o);
  EXPECT_NEAR(r.std_uncertainty, 34 * nm, 0.5 * nm);
  EXPECT_NEAR(r.first_order_std_uncertainty, 32 * nm, 0.5 * nm);
}

// [JCGM100] H.1 with the second-order terms: each has the degrees of freedom of the inputs it
// involves, so nu_eff is no longer raised by terms counted as exactly known (it was 21.77 with
// them so, against 16.75 at first order). Worked here by hand from H.1's inputs: the model
// l = l_s + d - l_s (d_alpha theta + alpha_s d_theta) is linear in each input, so the only
// second-order terms are the pairs' (d2l/dxi dxj)^2 u_i^2 u_j^2, with nu = 1/(1/nu_i + 1/nu_j).
TEST(GumH1, SecondOrderTermsHaveTheirInputsDegreesOfFreedom) {
  const ModelFile m = example("uncertainty/gum-h1-end-gauge.toml");
  PropagationOptions o = m.options;
  o.order = 2;
  const auto r = evaluate(m, o);
  const double inf = kInfiniteDof;
  const double l_s = 50.000623, theta = -0.1, alpha_s = 11.5e-6;
  const double u_ls = 25e-6, u_da = 1e-6 / std::sqrt(3.0), u_as = 2e-6 / std::sqrt(3.0);
  const double u_th = std::hypot(0.2, 0.5 / std::sqrt(2.0)), u_dt = 0.05 / std::sqrt(3.0);
  auto pair_dof = [](double a, double b) { return 1.0 / (1.0 / a + 1.0 / b); };
  const std::vector<VarianceTerm> terms{
      // first order, (c u)^2: l_s, the three parts of d, d_alpha (c = -l_s theta), d_theta
      // (c = -l_s alpha_s); alpha_s and theta have c = 0 at d_theta = d_alpha = 0
      {u_ls * u_ls, 18},
      {5.8e-6 * 5.8e-6, 24},
      {3.9e-6 * 3.9e-6, 5},
      {6.7e-6 * 6.7e-6, 8},
      {std::pow(l_s * theta * u_da, 2), 50},
      {std::pow(l_s * alpha_s * u_dt, 2), 2},
      // second order: d_alpha x theta, alpha_s x d_theta, l_s x d_alpha, l_s x d_theta
      {std::pow(l_s * u_da * u_th, 2), pair_dof(50, inf)},
      {std::pow(l_s * u_as * u_dt, 2), pair_dof(inf, 2)},
      {std::pow(theta * u_ls * u_da, 2), pair_dof(18, 50)},
      {std::pow(alpha_s * u_ls * u_dt, 2), pair_dof(18, 2)},
  };
  double sum = 0.0;
  for (const auto& t : terms) sum += t.variance;
  EXPECT_NEAR(r.std_uncertainty, std::sqrt(sum), 1e-15);
  EXPECT_NEAR(r.dof_eff, satterthwaite(terms), 1e-9);
  // The same terms counted as exactly known give what the engine gave before, 21.77 (measured
  // with the previous build; the first-order 16.75 is H.1.6's 16 before truncation).
  std::vector<VarianceTerm> exact = terms;
  for (std::size_t t = 6; t < exact.size(); ++t) exact[t].dof = inf;
  EXPECT_NEAR(satterthwaite(exact), 21.77, 0.005);
  EXPECT_LT(r.dof_eff, satterthwaite(exact));
  EXPECT_NE(r.dof_note.find("second-order term"), std::string::npos);
}

// [JCGM100] H.2, Table H.3 (approach 1): R = 127.732 ohm, X = 219.847 ohm, Z = 254.260 ohm,
// u(R) = 0.071 ohm, u(X) = 0.295 ohm, u(Z) = 0.236 ohm, r(R, X) = -0.588, r(R, Z) = -0.485,
// r(X, Z) = 0.993; Table H.2: r(V, I) = -0.36, r(V, phi) = 0.86, r(I, phi) = -0.65. Tolerances
// half a unit in the last published digit. The current is given in mA, so R = V / I in ohm
// needs the unit conversion. The three inputs are one set of five simultaneous observations:
// nu_eff = 4, between the smallest input nu (4) and their sum (12); Welch-Satterthwaite, which
// ignores the correlations, gave R nu_eff = 0.12 (k = 12.7).
TEST(GumH2, ResistanceAndReactanceFromSimultaneousObservations) {
  const ModelFile m = example("uncertainty/gum-h2-resistance-reactance.toml");
  ASSERT_EQ(m.correlations.size(), 3u);
  EXPECT_NEAR(m.correlations[0].coefficient, -0.36, 0.005);
  EXPECT_NEAR(m.correlations[1].coefficient, 0.86, 0.005);
  EXPECT_NEAR(m.correlations[2].coefficient, -0.65, 0.005);
  const auto r = propagate(m.inputs, m.correlations, m.function(), m.output_names(),
                           m.output_units(), m.options);
  ASSERT_EQ(r.outputs.size(), 3u);
  const double value[] = {127.732, 219.847, 254.260};
  const double u[] = {0.071, 0.295, 0.236};
  // Table H.2's data give u(X) = 0.2956 ohm, which rounds to 0.296; the table states 0.295, so
  // u(X) is held to one unit in the last published digit, the others to half a unit.
  const double u_tolerance[] = {0.0005, 0.001, 0.0005};
  for (std::size_t k = 0; k < 3; ++k) {
    SCOPED_TRACE(r.outputs[k].name);
    EXPECT_NEAR(r.outputs[k].value, value[k], 0.0005);
    EXPECT_NEAR(r.outputs[k].std_uncertainty, u[k], u_tolerance[k]);
    EXPECT_EQ(r.outputs[k].dof_method, DofMethod::correlated_groups);
    EXPECT_NEAR(r.outputs[k].dof_eff, 4.0, 1e-9);
    EXPECT_NEAR(r.outputs[k].coverage_factor, 2.776, 0.0005);  // t_0.975(4)
  }
  EXPECT_NEAR(r.correlation(0, 1), -0.588, 0.0005);
  EXPECT_NEAR(r.correlation(0, 2), -0.485, 0.0005);
  EXPECT_NEAR(r.correlation(1, 2), 0.993, 0.0005);
}

// [JCGM101] 9.3 GUF: delta_m = 1.2340 mg, u = 0.0539 mg, 95 % [1.1285, 1.3395] mg; with
// higher-order terms u = 0.0750 mg, [1.0870, 1.3810] mg. The published interval ends are
// y +- 1.96 u with u rounded first, so they carry +-1.96 x 0.00005 mg besides their own rounding.
TEST(Jcgm101Mass, FirstAndHigherOrder) {
  const ModelFile m = example("uncertainty/jcgm101-9.3-mass.toml");
  const auto r1 = evaluate(m);
  EXPECT_NEAR(r1.value, 1.2340, 0.00005);
  EXPECT_NEAR(r1.std_uncertainty, 0.0539, 0.00005);
  EXPECT_NEAR(r1.interval_low, 1.1285, 0.00005 + 1.96 * 0.00005);
  EXPECT_NEAR(r1.interval_high, 1.3395, 0.00005 + 1.96 * 0.00005);
  PropagationOptions o = m.options;
  o.order = 2;
  const auto r2 = evaluate(m, o);
  EXPECT_NEAR(r2.std_uncertainty, 0.0750, 0.00005);
  EXPECT_NEAR(r2.interval_low, 1.0870, 0.00005 + 1.96 * 0.00005);
  EXPECT_NEAR(r2.interval_high, 1.3810, 0.00005 + 1.96 * 0.00005);
}

// [JCGM101] 9.2.2 and 9.2.3 GUF: u(y) = 2.00 and the 95 % interval [-3.92, 3.92] for both.
TEST(Jcgm101Additive, NormalAndRectangularInputs) {
  for (const char* file : {"uncertainty/jcgm101-9.2-additive-normal.toml",
                           "uncertainty/jcgm101-9.2-additive-rectangular.toml"}) {
    SCOPED_TRACE(file);
    const auto r = evaluate(example(file));
    EXPECT_NEAR(r.std_uncertainty, 2.00, 0.005);
    EXPECT_NEAR(r.interval_low, -3.92, 0.005);
    EXPECT_NEAR(r.interval_high, 3.92, 0.005);
  }
}

// [YuXiong2018] §3.5: eq. (18) as published, u_c = 2.6e-8 A/g (2.66e-8 from the printed u(x),
// stated truncated to two digits), U = 5.2e-5 mA/g with k = 2 from the published u_c.
TEST(SeedK1, PublishedBudgetAsAModel) {
  const auto r = evaluate(example("yu-xiong-2018/k1-published.toml"));
  EXPECT_NEAR(r.value, 2.0e-4, 1e-18);
  EXPECT_NEAR(r.std_uncertainty,
              std::sqrt(4 * 6.4e-9 * 6.4e-9 + 4 * 2.8e-9 * 2.8e-9 + 2 * 1.6e-8 * 1.6e-8), 1e-20);
  EXPECT_EQ(std::floor(r.std_uncertainty * 1e9) / 10.0, 2.6);
  EXPECT_DOUBLE_EQ(r.coverage_factor, 2.0);
}

// The same sources entered once each: only E90, E270 and R carry first-order sensitivity at
// theta0 = 0 and nominal outputs. By hand: u(E) = 1.1e-5/sqrt(3) V with c = 1/(2R) each, u(R) =
// sqrt(0.06^2 + 0.0375^2)/sqrt(3) ohm with c = -0.2/(2 R^2): u_c = 1.8646e-8 A/g.
TEST(SeedK1, ProperModelEntersEachQuantityOnce) {
  const auto r = evaluate(example("yu-xiong-2018/k1-proper.toml"));
  const double u_e = 1.1e-5 / std::sqrt(3.0) / 1000.0;
  const double u_r = std::hypot(0.06, 0.0375) / std::sqrt(3.0) * 0.2 / (2 * 500.0 * 500.0);
  EXPECT_NEAR(r.std_uncertainty, std::sqrt(2 * u_e * u_e + u_r * u_r), 1e-22);
  EXPECT_NEAR(r.std_uncertainty, 1.8646e-8, 0.00005e-8);
  EXPECT_NEAR(r.value, 2.0e-4, 1e-18);
}

}  // namespace
}  // namespace accelcal::uncertainty
