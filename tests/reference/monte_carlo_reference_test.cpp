// Monte Carlo against [JCGM101] §9.2 and §9.3 and against the law of propagation for the seed's
// K1 model. Tolerances are the published rounding plus 4 standard deviations of the Monte Carlo
// noise at the M used, derived in each test.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "accelcal/uncertainty/model_file.hpp"
#include "accelcal/uncertainty/monte_carlo.hpp"

namespace accelcal::uncertainty {
namespace {

struct Run {
  PropagationResult guf;
  MonteCarloResult mc;
};

Run run(const std::string& example, std::uint64_t trials, std::uint64_t seed = 2008) {
  const ModelFile m = read_model_file(std::string(ACCELCAL_SOURCE_DIR) + "/examples/" + example);
  Run r;
  r.guf = propagate(m.inputs, m.correlations, m.function(), m.output_names(), m.output_units(),
                    m.options);
  MonteCarloOptions o;
  o.trials = trials;
  o.seed = seed;
  o.coverage_probability = 0.95;
  std::vector<Expression> e;
  for (const auto& out : m.outputs) e.push_back(out.expression);
  r.mc =
      run_monte_carlo(m.inputs, m.correlations, e, m.output_names(), m.output_units(), o, &r.guf);
  return r;
}

// [JCGM101] 9.2.2: four N(0, 1) inputs, MCM u(y) = 2.00, 95 % [-3.92, 3.92].
// M = 1e6: sigma(u) = u / sqrt(2M) = 0.0014; sigma of the 97.5 % quantile
// sqrt(p (1 - p) / M) / f(y_p) with f = phi(1.96) / 2 = 0.0292: 0.0053.
TEST(Jcgm101Mcm, AdditiveNormal) {
  const auto r = run("uncertainty/jcgm101-9.2-additive-normal.toml", 1'000'000);
  ASSERT_TRUE(r.mc.usable) << r.mc.reason;
  const auto& o = r.mc.outputs[0];
  EXPECT_NEAR(o.std_uncertainty, 2.00, 0.005 + 4 * 0.0014);
  EXPECT_NEAR(o.intervals.symmetric.low, -3.92, 0.005 + 4 * 0.0053);
  EXPECT_NEAR(o.intervals.symmetric.high, 3.92, 0.005 + 4 * 0.0053);
  EXPECT_NEAR(o.mean, 0.0, 4 * 2.0 / 1000.0);
  ASSERT_TRUE(o.validation);
  EXPECT_TRUE(o.validation->passed) << o.validation->verdict;
}

// [JCGM101] 9.2.3: four rectangular inputs of standard deviation 1, MCM u(y) = 2.00,
// 95 % [-3.88, 3.88] (narrower than the GUF's +-3.92). M = 4e6: sigma(u) <= u / sqrt(2M) =
// 0.0007; the sum of four rectangulars has density 0.031 at 3.88 (estimated by simulation, 2e6
// draws), so sigma of the quantile is sqrt(0.025 x 0.975 / 4e6) / 0.031 = 0.0025.
// The bound (0.005 + 0.010) keeps 3.92 out.
TEST(Jcgm101Mcm, AdditiveRectangular) {
  const auto r = run("uncertainty/jcgm101-9.2-additive-rectangular.toml", 4'000'000);
  ASSERT_TRUE(r.mc.usable) << r.mc.reason;
  const auto& o = r.mc.outputs[0];
  EXPECT_NEAR(o.std_uncertainty, 2.00, 0.005 + 4 * 0.0007);
  EXPECT_NEAR(o.intervals.symmetric.low, -3.88, 0.005 + 4 * 0.0025);
  EXPECT_NEAR(o.intervals.symmetric.high, 3.88, 0.005 + 4 * 0.0025);
  EXPECT_GT(std::abs(o.intervals.symmetric.high - 3.92), 0.02);
}

// [JCGM101] 9.3: MCM (1e6) delta_m = 1.2341 mg, u = 0.0754 mg, shortest 95 % [1.0834, 1.3825].
// sigma(u) measured over 12 seeds at M = 1e6: 0.00005 mg. The distribution is symmetric about
// 1.234 mg with a flat-topped centre, so where the shortest interval sits is poorly determined:
// its ends scatter with sigma 0.001 mg over 12 seeds (1.0831 to 1.0858), its width with sigma
// 0.0003 mg. The GUF's first-order interval is not validated (JCGM 101 9.3 says so too).
TEST(Jcgm101Mcm, MassCalibration) {
  const auto r = run("uncertainty/jcgm101-9.3-mass.toml", 1'000'000);
  ASSERT_TRUE(r.mc.usable) << r.mc.reason;
  const auto& o = r.mc.outputs[0];
  EXPECT_NEAR(o.mean, 1.2341, 0.00005 + 4 * 0.0754 / 1000.0);
  EXPECT_NEAR(o.std_uncertainty, 0.0754, 0.00005 + 4 * 0.00005);
  EXPECT_NEAR(o.intervals.shortest.low, 1.0834, 0.00005 + 4 * 0.001);
  EXPECT_NEAR(o.intervals.shortest.high, 1.3825, 0.00005 + 4 * 0.001);
  EXPECT_NEAR(o.intervals.shortest.high - o.intervals.shortest.low, 1.3825 - 1.0834,
              0.0001 + 4 * 0.0003);
  ASSERT_TRUE(o.validation);
  EXPECT_FALSE(o.validation->passed);
}

// The seed's K1 model, every quantity once: Monte Carlo u within 1 % of the GUF u_c, and the
// 95 % interval narrower than +-1.96 u_c, because the resistor's rectangular terms dominate
// (77 % of u_c^2) and a sum dominated by rectangulars has lighter tails than the normal.
// At M = 1e6 the relative noise of u is about 1/sqrt(2M) = 0.07 %, far inside 1 %.
TEST(SeedK1Mcm, AgreesWithGufAndIsNarrower) {
  const auto r = run("yu-xiong-2018/k1-proper.toml", 1'000'000);
  ASSERT_TRUE(r.mc.usable) << r.mc.reason;
  const auto& g = r.guf.outputs[0];
  const auto& o = r.mc.outputs[0];
  EXPECT_NEAR(o.std_uncertainty / g.std_uncertainty, 1.0, 0.01);
  const double half_width = 0.5 * (o.intervals.symmetric.high - o.intervals.symmetric.low);
  EXPECT_LT(half_width, 1.96 * g.std_uncertainty);
  EXPECT_LT(o.intervals.shortest.high - o.intervals.shortest.low, 2 * 1.96 * g.std_uncertainty);
}

}  // namespace
}  // namespace accelcal::uncertainty
