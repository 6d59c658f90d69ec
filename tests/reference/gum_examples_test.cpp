// The uncertainty engine against published results: [JCGM100] H.1, [JCGM101] 9.2 and 9.3 (GUF
// results), and [YuXiong2018] eq. (18). Each test reads the model file shipped in examples/, so
// the examples are checked too. Tolerances are half a unit in the last published digit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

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
