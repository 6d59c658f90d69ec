#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "accelcal/uncertainty/monte_carlo.hpp"
#include "accelcal/uncertainty/random.hpp"
#include "error_message.hpp"
#include "uncertainty/batch_eval.hpp"
#include "uncertainty/batch_math.hpp"
#include "uncertainty/sampler.hpp"

namespace accelcal::uncertainty {
namespace {

// xoshiro256++ from state {1, 2, 3, 4}: the first output is rotl(1 + 4, 23) + 1 = 41943041, and
// the second, stepped by hand from the algorithm, 6291457 + rotl(...) as computed below.
TEST(Random, Xoshiro256ppFirstOutputs) {
  auto g = Xoshiro256pp::from_state({1, 2, 3, 4});
  EXPECT_EQ(g(), 41943041ULL);
  // After one step the state is s0 = 7, s1 = 0, s2 = 262146, s3 = rotl(6, 45).
  const std::uint64_t s3 = rotl(6, 45);
  EXPECT_EQ(g(), rotl(7 + s3, 23) + 7);
}

// Lane l of the 8-lane generator is the scalar generator seeded with stream_seed(seed, l).
TEST(Random, LanesAreScalarStreams) {
  Xoshiro256ppX8 lanes(42);
  std::vector<double> u(8 * 5);
  lanes.fill_uniform(u.data(), u.size());
  for (std::size_t l = 0; l < 8; ++l) {
    Xoshiro256pp g(stream_seed(42, l));
    for (std::size_t step = 0; step < 5; ++step) {
      EXPECT_EQ(u[step * 8 + l], static_cast<double>(g() >> 11) * 0x1.0p-53);
    }
  }
}

// add_uniform adds w U + c of the very uniforms fill_uniform writes, the stream left where
// fill_uniform leaves it (n not a multiple of the lanes included).
TEST(Random, AddUniformAddsTheSameDraws) {
  for (const std::size_t n : {std::size_t{1024}, std::size_t{13}}) {
    Xoshiro256ppX8 a(9), b(9);
    std::vector<double> u(n), x(n, 0.25);
    a.fill_uniform(u.data(), n);
    b.add_uniform(x.data(), n, 2e-5, -1e-5);
    for (std::size_t t = 0; t < n; ++t) EXPECT_EQ(x[t], 0.25 + (2e-5 * u[t] + -1e-5)) << t;
    a.fill_uniform(u.data(), 8);
    std::vector<double> next(8);
    b.fill_uniform(next.data(), 8);
    EXPECT_EQ(u[0], next[0]);
  }
}

// 1e6 uniforms: mean 1/2 and variance 1/12 within 5 sigma of their sampling error
// (sigma of the mean 1/sqrt(12 n), of the variance sqrt(1/180 n)).
TEST(Random, UniformsAreUniform) {
  Xoshiro256ppX8 lanes(7);
  const std::size_t n = 1'000'000;
  std::vector<double> u(n);
  lanes.fill_uniform(u.data(), n);
  double mean = 0.0;
  for (double v : u) mean += v;
  mean /= n;
  double var = 0.0;
  for (double v : u) var += (v - mean) * (v - mean);
  var /= n - 1;
  EXPECT_NEAR(mean, 0.5, 5.0 / std::sqrt(12.0 * n));
  EXPECT_NEAR(var, 1.0 / 12.0, 5.0 * std::sqrt(1.0 / (180.0 * n)));
  EXPECT_GE(*std::min_element(u.begin(), u.end()), 0.0);
  EXPECT_LT(*std::max_element(u.begin(), u.end()), 1.0);
}

double ulps(double a, double b) {
  if (a == b) return 0.0;
  return std::abs(a - b) / std::numeric_limits<double>::epsilon() /
         std::max(std::abs(b), std::numeric_limits<double>::min());
}

// The vector sine and cosine against the C library within 2 ulp (relative), and exactly where
// they fall back to it.
TEST(BatchMath, SinCosWithinTwoUlp) {
  std::mt19937_64 rng(3);
  std::vector<double> x;
  for (double s : {1e-8, 1e-3, 0.7, 3.0, 50.0, 1e3, 1e6}) {
    std::uniform_real_distribution<double> d(-s, s);
    for (int i = 0; i < 20000; ++i) x.push_back(d(rng));
  }
  for (double v : {0.0, -0.0, std::numbers::pi / 2, std::numbers::pi, 1e7, -3e9}) x.push_back(v);
  std::vector<double> s(x.size()), c(x.size());
  batch::sin(x.data(), s.data(), x.size());
  batch::cos(x.data(), c.data(), x.size());
  double worst_s = 0.0, worst_c = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    // Relative ulps are meaningless at a zero of the function: compare absolutely there.
    const double es = std::sin(x[i]);
    const double ec = std::cos(x[i]);
    worst_s = std::max(worst_s, std::abs(es) < 1e-3 ? 0.0 : ulps(s[i], es));
    worst_c = std::max(worst_c, std::abs(ec) < 1e-3 ? 0.0 : ulps(c[i], ec));
    ASSERT_LE(std::abs(s[i] - es), 4e-16 * std::max(1.0, std::abs(x[i]) * 1e-6)) << x[i];
    ASSERT_LE(std::abs(c[i] - ec), 4e-16 * std::max(1.0, std::abs(x[i]) * 1e-6)) << x[i];
  }
  EXPECT_LE(worst_s, 2.0);
  EXPECT_LE(worst_c, 2.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double out = 0.0;
  batch::sin(&nan, &out, 1);
  EXPECT_TRUE(std::isnan(out));
}

// An array all in one quadrant (small angles, or a nominal angle plus small ones) is computed
// with one polynomial and one sign: the same bits as the element-wise selection, which an array
// spanning quadrants takes, and within 2 ulp of the C library.
TEST(BatchMath, OneQuadrantGivesTheSameBits) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> d(-1e-4, 1e-4);
  for (int k = -5; k <= 5; ++k) {
    for (const double centre : {0.0, 1e-7, 0.3}) {
      const double c = k * std::numbers::pi / 2 + centre;
      std::vector<double> x(1000);
      for (double& v : x) v = c + d(rng);
      std::vector<double> mixed = x;
      mixed.push_back(c + 1.5);  // another quadrant: the element-wise path
      for (const bool cosine : {false, true}) {
        std::vector<double> one(x.size()), all(mixed.size());
        (cosine ? batch::cos : batch::sin)(x.data(), one.data(), x.size());
        (cosine ? batch::cos : batch::sin)(mixed.data(), all.data(), mixed.size());
        for (std::size_t i = 0; i < x.size(); ++i) {
          ASSERT_EQ(std::bit_cast<std::uint64_t>(one[i]), std::bit_cast<std::uint64_t>(all[i]))
              << (cosine ? "cos(" : "sin(") << x[i] << ")";
          const double ref = cosine ? std::cos(x[i]) : std::sin(x[i]);
          ASSERT_LE(std::abs(one[i] - ref),
                    2.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(ref), 1e-3))
              << x[i];
        }
      }
    }
  }
}

// The batch evaluator against the scalar tree on random inputs, every operation used.
TEST(BatchEvaluator, MatchesTheScalarTree) {
  const auto e = Expression::parse(
      "(cos(t0)*(a - b) - sin(t0)*(c + 1)) / (2*g*r) + a^2 - sqrt(abs(b)) + exp(-c) + log(r) "
      "+ log10(r) + atan2(a, b) + min(a, b) * max(a, c) + tan(t0) + asin(t0) + acos(t0) "
      "+ atan(a) + pow(r, c) - -a / b");
  // slots: t0, a, b, c, g, r
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> d(-0.9, 0.9);
  const std::size_t n = 777;
  std::vector<std::vector<double>> x(6, std::vector<double>(n));
  for (std::size_t t = 0; t < n; ++t) {
    for (std::size_t i = 0; i < 6; ++i) x[i][t] = d(rng);
    x[4][t] = 1.0 + 0.1 * x[4][t];
    x[5][t] = 500.0 + x[5][t];
  }
  std::vector<const double*> ptr;
  for (auto& v : x) ptr.push_back(v.data());
  std::vector<double> out(n);
  BatchEvaluator be(e);
  be.evaluate(ptr, out.data(), n);
  for (std::size_t t = 0; t < n; ++t) {
    std::vector<double> xt;
    for (std::size_t i = 0; i < 6; ++i) xt.push_back(x[i][t]);
    const double ref = e.evaluate<double>(std::span<const double>(xt));
    // sin and cos differ from the C library by up to 2 ulp; the sum carries it.
    EXPECT_NEAR(out[t], ref, 1e-13 * std::max(1.0, std::abs(ref)));
  }
}

Input input_with(const std::string& name, double value, Component c) {
  Input in;
  in.name = name;
  in.value = value;
  in.components.push_back(c);
  return in;
}

// Draws of every distribution have the estimate as mean and u as standard deviation, within
// 5 sigma of their sampling error at n = 2e5: sigma of the mean is u/sqrt(n); sigma of the
// standard deviation is u sqrt((kurtosis - 1)/(4 n)), largest here for the t with 8 dof
// (kurtosis 3 + 6/(8 - 4) = 4.5, so 0.94 u/sqrt(n)); the bound uses 3 u/sqrt(n) for all.
TEST(InputSampler, EveryDistributionHasItsMeanAndStandardDeviation) {
  const std::vector<Input> inputs{
      input_with("n", 1.0, normal_component(0.2)),
      input_with("r", -2.0, rectangular_component(0.3)),
      input_with("t", 0.5, triangular_component(0.6)),
      input_with("a", 0.0, arcsine_component(1.0)),
      input_with("z", 3.0, trapezoidal_component(0.8, 0.4)),
      input_with("s", 0.0, student_t_component(1.0, 8)),
  };
  // A t with nu dof has variance nu/(nu - 2) times its scale squared ([JCGM101] 6.4.9).
  const std::vector<double> sd{0.2,
                               0.3 / std::sqrt(3.0),
                               0.6 / std::sqrt(6.0),
                               1.0 / std::sqrt(2.0),
                               0.8 * std::sqrt((1 + 0.16) / 6.0),
                               std::sqrt(8.0 / 6.0)};
  const InputSampler sampler(inputs, Eigen::MatrixXd::Identity(6, 6));
  const std::size_t n = 200 * InputSampler::kChunk;
  std::vector<std::vector<double>> all(6);
  std::vector<std::vector<double>> chunk(6, std::vector<double>(InputSampler::kChunk));
  std::vector<double*> ptr;
  for (auto& c : chunk) ptr.push_back(c.data());
  std::vector<double> scratch;
  TrialStreams streams(5, 0);
  for (std::size_t done = 0; done < n; done += InputSampler::kChunk) {
    sampler.sample(streams, ptr, InputSampler::kChunk, scratch);
    for (std::size_t i = 0; i < 6; ++i)
      all[i].insert(all[i].end(), chunk[i].begin(), chunk[i].end());
  }
  for (std::size_t i = 0; i < 6; ++i) {
    double mean = 0.0;
    for (double v : all[i]) mean += v;
    mean /= n;
    double var = 0.0;
    for (double v : all[i]) var += (v - mean) * (v - mean);
    var /= n - 1;
    SCOPED_TRACE(inputs[i].name);
    EXPECT_NEAR(mean, inputs[i].value, 5.0 * sd[i] / std::sqrt(double(n)));
    EXPECT_NEAR(std::sqrt(var), sd[i], 5.0 * 3.0 * sd[i] / std::sqrt(double(n)));
  }
}

// Correlated normal inputs by the copula: their sample correlation is r within 5 sigma
// ((1 - r^2)/sqrt(n)); a correlated input with two components cannot be drawn.
TEST(InputSampler, CorrelatedNormals) {
  const std::vector<Input> inputs{input_with("a", 0.0, normal_component(1.0)),
                                  input_with("b", 0.0, normal_component(2.0))};
  Eigen::MatrixXd r(2, 2);
  r << 1.0, 0.6, 0.6, 1.0;
  const InputSampler sampler(inputs, r);
  std::vector<double> a(InputSampler::kChunk), b(InputSampler::kChunk);
  std::vector<double*> ptr{a.data(), b.data()};
  std::vector<double> scratch;
  TrialStreams streams(9, 0);
  double saa = 0, sbb = 0, sab = 0;
  const int chunks = 100;
  for (int c = 0; c < chunks; ++c) {
    sampler.sample(streams, ptr, InputSampler::kChunk, scratch);
    for (std::size_t t = 0; t < a.size(); ++t) {
      saa += a[t] * a[t];
      sbb += b[t] * b[t];
      sab += a[t] * b[t];
    }
  }
  const double n = chunks * double(InputSampler::kChunk);
  EXPECT_NEAR(sab / std::sqrt(saa * sbb), 0.6, 5 * (1 - 0.36) / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sbb / n), 2.0, 5 * 2.0 / std::sqrt(2 * n));

  Input two = input_with("c", 0.0, normal_component(1.0));
  two.components.push_back(rectangular_component(1.0));
  EXPECT_NE(testing::error_message([&] {
              InputSampler({inputs[0], two}, r);
            }).find("'c' has 2 components"),
            std::string::npos);
}

// Order statistics by hand: 1..1000 shuffled, p = 0.95 gives q = 950, M - q = 50, r = 25: the
// symmetric interval is [y_25, y_975] = [25, 975]; every [y_r, y_(r+950)] is 950 wide, so the
// shortest is a tie, which keeps the symmetric interval.
TEST(CoverageIntervals, OrderStatisticsByHand) {
  std::vector<double> y(1000);
  for (int i = 0; i < 1000; ++i) y[i] = i + 1;
  std::shuffle(y.begin(), y.end(), std::mt19937_64(1));
  const auto iv = coverage_intervals(y, 0.95, 1.0, 1000.0);
  EXPECT_EQ(iv.symmetric.low, 25.0);
  EXPECT_EQ(iv.symmetric.high, 975.0);
  EXPECT_EQ(iv.shortest.low, 25.0);
  EXPECT_EQ(iv.shortest.high, 975.0);
  // Pull the 50 largest values down onto 951: every window [y_r, y_(r+950)] with r <= 50 then
  // ends at 951, so the last, [y_50, y_1000] = [50, 951] (901 wide), is the shortest.
  std::vector<double> squeezed = y;
  for (auto& v : squeezed) v = std::min(v, 951.0);
  const auto iv_sq = coverage_intervals(squeezed, 0.95, 1.0, 951.0);
  EXPECT_EQ(iv_sq.shortest.low, 50.0);
  EXPECT_EQ(iv_sq.shortest.high, 951.0);
  // M = 1001, p = 0.9: q = floor(900.9 + 0.5) = 901, M - q = 100 (even), r = 50.
  y.push_back(1001);
  const auto iv2 = coverage_intervals(y, 0.9, 1.0, 1001.0);
  EXPECT_EQ(iv2.symmetric.low, 50.0);
  EXPECT_EQ(iv2.symmetric.high, 951.0);
}

// Against a full sort on skewed data: both intervals equal to the brute-force answer.
// 200 001 values are sorted whole; from 4 x 65536 on, the tails are found with a histogram first.
class CoverageIntervalsOf : public ::testing::TestWithParam<std::size_t> {};

TEST_P(CoverageIntervalsOf, MatchFullSortOnSkewedData) {
  std::mt19937_64 rng(17);
  std::exponential_distribution<double> ex(1.0);
  std::vector<double> y(GetParam());
  for (auto& v : y) v = ex(rng);
  const double lo = *std::min_element(y.begin(), y.end());
  const double hi = *std::max_element(y.begin(), y.end());
  for (double p : {0.95, 0.99, 0.6827, 0.5}) {
    const auto iv = coverage_intervals(y, p, lo, hi);
    std::vector<double> s = y;
    std::sort(s.begin(), s.end());
    const std::size_t m = s.size();
    const auto q = static_cast<std::size_t>(std::floor(p * m + 0.5));
    const std::size_t r = (m - q + 1) / 2;
    EXPECT_EQ(iv.symmetric.low, s[r - 1]);
    EXPECT_EQ(iv.symmetric.high, s[r + q - 1]);
    std::size_t best = r;  // ties keep the symmetric interval
    for (std::size_t k = 1; k <= m - q; ++k) {
      if (s[k + q - 1] - s[k - 1] < s[best + q - 1] - s[best - 1]) best = k;
    }
    EXPECT_EQ(iv.shortest.low, s[best - 1]);
    EXPECT_EQ(iv.shortest.high, s[best + q - 1]);
    // Exponential: the shortest interval starts among the smallest values.
    EXPECT_LT(best, (m - q) / 20 + 10);
  }
  EXPECT_THROW(coverage_intervals(std::vector<double>{1.0, 2.0}, 0.95, 1.0, 2.0), Error);
}

INSTANTIATE_TEST_SUITE_P(SortedWholeAndByHistogram, CoverageIntervalsOf,
                         ::testing::Values(200001, 400001));

// [JCGM101] 7.9.2: u(y) = 1.5 with n_dig = 2 is 15 x 10^-1, so delta = 0.05.
TEST(MonteCarlo, NumericalTolerance) {
  EXPECT_DOUBLE_EQ(numerical_tolerance(1.5, 2), 0.05);
  EXPECT_DOUBLE_EQ(numerical_tolerance(0.0539, 2), 0.0005);
  EXPECT_DOUBLE_EQ(numerical_tolerance(2.0, 1), 0.5);
  EXPECT_DOUBLE_EQ(numerical_tolerance(1.8646e-8, 2), 0.05e-8);
}

struct SmallModel {
  std::vector<Input> inputs;
  std::vector<Expression> expressions;
};

SmallModel product_model() {
  SmallModel m;
  m.inputs = {input_with("a", 2.0, rectangular_component(0.5)),
              input_with("b", 3.0, normal_component(0.2))};
  m.inputs[1].components.push_back(triangular_component(0.1));
  m.expressions.push_back(Expression::parse("a * b"));
  m.expressions.push_back(Expression::parse("a + sin(b)"));
  return m;
}

MonteCarloResult run(const SmallModel& m, MonteCarloOptions o) {
  return run_monte_carlo(m.inputs, {}, m.expressions, {"y", "z"}, {"", ""}, o);
}

// The same seed gives bit-identical results whatever the number of threads, for fixed and
// adaptive runs; another seed gives other numbers.
TEST(MonteCarlo, SameSeedSameResultsOnAnyThreadCount) {
  const SmallModel m = product_model();
  for (bool adaptive : {false, true}) {
    MonteCarloOptions o;
    o.trials = 300'001;
    o.adaptive = adaptive;
    o.digits = 2;
    o.seed = 12345;
    o.threads = 1;
    const auto one = run(m, o);
    o.threads = 2;
    const auto two = run(m, o);
    o.threads = 3;
    const auto three = run(m, o);
    ASSERT_TRUE(one.usable);
    EXPECT_EQ(one.trials, two.trials);
    EXPECT_EQ(one.trials, three.trials);
    for (std::size_t k = 0; k < 2; ++k) {
      for (const auto* other : {&two, &three}) {
        EXPECT_EQ(one.outputs[k].mean, other->outputs[k].mean);
        EXPECT_EQ(one.outputs[k].std_uncertainty, other->outputs[k].std_uncertainty);
        EXPECT_EQ(one.outputs[k].intervals.symmetric.low,
                  other->outputs[k].intervals.symmetric.low);
        EXPECT_EQ(one.outputs[k].intervals.shortest.high,
                  other->outputs[k].intervals.shortest.high);
        EXPECT_EQ(one.outputs[k].histogram.counts, other->outputs[k].histogram.counts);
      }
    }
    EXPECT_EQ(one.correlation(0, 1), two.correlation(0, 1));
    o.seed = 54321;
    EXPECT_NE(run(m, o).outputs[0].mean, one.outputs[0].mean);
  }
}

// Issue 45: an input given as a standard uncertainty with finite degrees of freedom is, for
// Monte Carlo, a scaled and shifted t ([JCGM101] 6.4.9.7); it was drawn normal, so that the
// interval of y = x with nu = 4 was the normal 1.96 u. Its 95 % probabilistically symmetric
// half-width is t_0.975(4) u = 2.776 u (the t quantile); alone and in a correlated pair.
TEST(MonteCarlo, FiniteDegreesOfFreedomAreDrawnAsT) {
  SmallModel m;
  m.inputs = {input_with("x", 0.0, normal_component(1.0, 4.0))};
  m.expressions.push_back(Expression::parse("x"));
  MonteCarloOptions o;
  o.trials = 2'000'000;
  o.seed = 7;
  const auto r = run_monte_carlo(m.inputs, {}, m.expressions, {"y"}, {""}, o);
  ASSERT_TRUE(r.usable) << r.reason;
  const auto& i = r.outputs[0].intervals.symmetric;
  // 2e6 trials: the 2.5 % quantile of t_4 to about 0.5 %.
  EXPECT_NEAR(0.5 * (i.high - i.low), 2.7764451, 0.02);
  // In a correlated group (the copula), the same margin.
  SmallModel pair;
  pair.inputs = {input_with("x", 0.0, normal_component(1.0, 4.0)),
                 input_with("w", 0.0, normal_component(1.0))};
  pair.expressions.push_back(Expression::parse("x"));
  const std::vector<Correlation> c{{"x", "w", 0.5}};
  const auto rc = run_monte_carlo(pair.inputs, c, pair.expressions, {"y"}, {""}, o);
  ASSERT_TRUE(rc.usable) << rc.reason;
  const auto& ic = rc.outputs[0].intervals.symmetric;
  EXPECT_NEAR(0.5 * (ic.high - ic.low), 2.7764451, 0.02);
}

TEST(MonteCarlo, AdaptiveStopsAndSaysHowManyTrials) {
  MonteCarloOptions o;
  o.adaptive = true;
  o.digits = 2;
  const auto r = run(product_model(), o);
  EXPECT_TRUE(r.converged);
  EXPECT_GE(r.batches, 2u);
  EXPECT_EQ(r.trials, r.batches * r.batch_trials);
  EXPECT_EQ(r.batch_trials, 10000u);  // max(100 / (1 - 0.95), 1e4)
  // A cap below what two digits need: stops there, not converged, and says so.
  o.digits = 5;
  o.max_trials = 40000;
  const auto capped = run(product_model(), o);
  EXPECT_FALSE(capped.converged);
  EXPECT_EQ(capped.trials, 40000u);
  ASSERT_FALSE(capped.warnings.empty());
}

TEST(MonteCarlo, ModelUndefinedForSomeDrawsIsNotUsable) {
  SmallModel m;
  m.inputs = {input_with("a", 0.1, normal_component(1.0))};
  m.expressions.push_back(Expression::parse("sqrt(a)"));
  MonteCarloOptions o;
  o.trials = 10000;
  const auto r = run_monte_carlo(m.inputs, {}, m.expressions, {"y"}, {""}, o);
  EXPECT_FALSE(r.usable);
  EXPECT_NE(r.reason.find("not a finite number"), std::string::npos);
}

TEST(MonteCarlo, HistogramCountsEveryTrial) {
  MonteCarloOptions o;
  o.trials = 50000;
  const auto r = run(product_model(), o);
  std::uint64_t total = 0;
  for (auto c : r.outputs[0].histogram.counts) total += c;
  EXPECT_EQ(total, 50000u);
  EXPECT_LT(r.outputs[0].histogram.low, r.outputs[0].intervals.shortest.low);
}

// Each trial is in the plot bin its value says, (y - lo) 64 / (hi - lo) truncated, the largest
// in the last: the values drawn again here from the run's own streams (y = a, one rectangular
// component), with enough trials (300 000) for the fine histogram the plot is summed from.
TEST(MonteCarlo, HistogramBinsEachTrialAsItsValueSays) {
  SmallModel m;
  m.inputs = {input_with("a", 2.0, rectangular_component(0.5))};
  m.expressions.push_back(Expression::parse("a"));
  MonteCarloOptions o;
  o.trials = 300'000;
  o.seed = 77;
  const auto r = run_monte_carlo(m.inputs, {}, m.expressions, {"y"}, {""}, o);
  ASSERT_TRUE(r.usable);
  const InputSampler sampler(m.inputs, Eigen::MatrixXd::Identity(1, 1));
  std::vector<double> y;
  std::vector<double> x(InputSampler::kChunk), scratch;
  const std::vector<double*> slots{x.data()};
  for (std::uint64_t block = 0; y.size() < o.trials; ++block) {
    TrialStreams streams(o.seed, block);
    for (std::size_t t = 0; t < 65536 && y.size() < o.trials; t += InputSampler::kChunk) {
      sampler.sample(streams, slots, InputSampler::kChunk, scratch);
      y.insert(y.end(), x.begin(), x.end());
    }
  }
  y.resize(o.trials);
  const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
  const auto& h = r.outputs[0].histogram;
  EXPECT_EQ(h.low, *lo);
  EXPECT_EQ(h.high, *hi);
  std::vector<std::uint64_t> counts(64, 0);
  const double scale = 64.0 / (*hi - *lo);
  for (double v : y) {
    const double at = (v - *lo) * scale;
    counts[at >= 63.0 ? 63 : static_cast<std::size_t>(at)]++;
  }
  EXPECT_EQ(h.counts, counts);
}

TEST(MonteCarlo, RejectsBadOptions) {
  MonteCarloOptions o;
  o.trials = 1;
  EXPECT_THROW(run(product_model(), o), Error);
  o = {};
  o.coverage_probability = 1.0;
  EXPECT_THROW(run(product_model(), o), Error);
  o = {};
  o.trials = 10;  // M - pM < 1 at p = 0.95
  EXPECT_THROW(run(product_model(), o), Error);
}

}  // namespace
}  // namespace accelcal::uncertainty
