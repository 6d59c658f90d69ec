#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/stats/allan.hpp"
#include "accelcal/stats/allan_edf.hpp"
#include "accelcal/stats/power_law_noise.hpp"

namespace accelcal::stats {
namespace {

// The paper's Tables 1-3 stand in for the basic sum when J = 3m exceeds 100. Each entry used
// (d = 2) against the full sum: the tables are asymptotic forms; over these cases they agree
// to 1.9 % at worst (measured), so 3 % leaves room for rounding in the published entries.
TEST(GreenhallEdf, TablesAgreeWithTheFullSum) {
  for (bool modified : {false, true}) {
    for (int alpha : {1, 0, -1, -2}) {
      for (std::size_t m : {40u, 100u, 400u}) {
        const std::size_t n = 200000;
        const double shortcut = greenhall_edf(alpha, m, n, modified);
        const double full = detail::greenhall_edf_full_sum(alpha, m, n, modified);
        EXPECT_NEAR(shortcut / full, 1.0, 0.03)
            << "modified " << modified << " alpha " << alpha << " m " << m;
      }
    }
  }
}

// White rate noise, overlapping Allan variance: SP 1065 Table 5's closed form (Howe's
// approximation) and the Greenhall algorithm agree to 0.5 % up to m = N/100 and 2 % at N/10 (the
// approximation drifts at the longest tau: 5 % at N/3); at m = 1
// the estimator's EDF is 2M/3 exactly (lag-1 correlation -1/2 of the differences).
TEST(GreenhallEdf, WhiteRateMatchesTheClosedForm) {
  const double n = 10000;
  for (std::size_t m : {1u, 2u, 8u, 33u, 34u, 100u, 1000u}) {
    const double md = static_cast<double>(m);
    const double closed = (3.0 * (n - 1.0) / (2.0 * md) - 2.0 * (n - 2.0) / n) * 4.0 * md * md /
                          (4.0 * md * md + 5.0);
    EXPECT_NEAR(greenhall_edf(0, m, 10001, false) / closed, 1.0, m <= 100 ? 0.005 : 0.02) << m;
  }
  EXPECT_NEAR(greenhall_edf(0, 1, 10001, false), 2.0 * 9999.0 / 3.0, 0.5);
}

// The EDF against simulation: 3000 records of 2048 samples of each noise type; the EDF of an
// estimate s^2 is 2 E[s^2]^2 / Var[s^2]. With 3000 records the empirical EDF carries a relative
// standard error of about 2.6 % (s^2 is nearly normal), so 10 % is nearly 4 of them.
TEST(GreenhallEdf, AgreesWithSimulatedRecords) {
  struct Case {
    int alpha;
    double beta;  // of the simulated rate: S_y ~ f^-beta
  };
  for (const Case c : {Case{0, 0.0}, Case{-1, 1.0}, Case{-2, 2.0}}) {
    for (AllanKind kind : {AllanKind::oadev, AllanKind::mdev}) {
      const std::vector<std::size_t> factors{4, 32};
      std::vector<std::vector<double>> var(factors.size());
      for (std::uint64_t r = 0; r < 3000; ++r) {
        const auto y = power_law_noise(2048, c.beta, 1.0, 1000 * r + 7);
        const auto points = allan_deviation(y, 1.0, kind, factors);
        for (std::size_t k = 0; k < factors.size(); ++k)
          var[k].push_back(points[k].deviation * points[k].deviation);
      }
      for (std::size_t k = 0; k < factors.size(); ++k) {
        const double mean = std::accumulate(var[k].begin(), var[k].end(), 0.0) / 3000.0;
        double ss = 0.0;
        for (double v : var[k]) ss += (v - mean) * (v - mean);
        const double edf_sim = 2.0 * mean * mean / (ss / 2999.0);
        const double edf = greenhall_edf(c.alpha, factors[k], 2049, kind == AllanKind::mdev);
        EXPECT_NEAR(edf_sim / edf, 1.0, 0.10)
            << "alpha " << c.alpha << (kind == AllanKind::mdev ? " mdev" : " oadev") << " m "
            << factors[k] << ": simulated " << edf_sim << ", Greenhall " << edf;
      }
    }
  }
}

// At m = 1 the modified variance is the overlapping one, and so is its EDF, for every noise.
TEST(GreenhallEdf, ModifiedIsOverlappingAtOne) {
  for (int alpha : {2, 1, 0, -1, -2}) {
    EXPECT_NEAR(greenhall_edf(alpha, 1, 5000, true) / greenhall_edf(alpha, 1, 5000, false), 1.0,
                alpha == 1 ? 0.2 : 1e-12)
        << alpha;
  }
}

std::vector<double> phase_of(const std::vector<double>& y) {
  std::vector<double> x(y.size() + 1, 0.0);
  for (std::size_t i = 0; i < y.size(); ++i) x[i + 1] = x[i] + y[i];
  return x;
}

// The lag-1 autocorrelation method names each simulated noise type at m = 1, and the rate noises
// (the accelerometer's white noise, bias instability and random walk) at m = 8 as well. The two
// phase noises merge as m grows (both give the -1 slope); the method separates them reliably
// only at the shortest tau.
TEST(NoiseIdentification, NamesEachPowerLaw) {
  const std::size_t n = 1 << 16;
  const auto white = power_law_noise(n + 1, 0.0, 1.0, 1);
  const auto flicker = power_law_noise(n + 1, 1.0, 1.0, 2);
  std::vector<double> white_phase(n), flicker_phase(n);  // rate = difference of the noise
  for (std::size_t i = 0; i < n; ++i) {
    white_phase[i] = white[i + 1] - white[i];
    flicker_phase[i] = flicker[i + 1] - flicker[i];
  }
  const struct {
    std::vector<double> y;
    int alpha;
    std::size_t largest_m;
  } cases[] = {{white_phase, 2, 1},
               {flicker_phase, 1, 1},
               {std::vector<double>(white.begin(), white.end() - 1), 0, 8},
               {std::vector<double>(flicker.begin(), flicker.end() - 1), -1, 8},
               {power_law_noise(n, 2.0, 1.0, 3), -2, 8}};
  for (const auto& c : cases) {
    const auto x = phase_of(c.y);
    for (std::size_t m = 1; m <= c.largest_m; m *= 8) {
      const auto id = identify_noise_alpha(x, m);
      ASSERT_TRUE(id.has_value());
      EXPECT_EQ(*id, c.alpha) << "m " << m;
    }
  }
  EXPECT_FALSE(identify_noise_alpha(phase_of(std::vector<double>(100, 1.0)), 8));  // 12 averages
}

// Kasdin's flicker rate noise of sigma_w has h_-1 = sigma_w^2 / pi and so a flat Allan floor
// sqrt(2 ln 2 h_-1) = 0.6643 sigma_w; its random walk sigma_w sqrt(m / 3). Checked on the
// simulated records within the 68 % intervals of the estimates (widened to 3 sigma).
TEST(PowerLawNoise, LevelsMatchTheirSpectra) {
  const auto flicker = power_law_noise(1 << 18, 1.0, 2.0, 11);
  const std::vector<std::size_t> m{16, 64, 256};
  for (const auto& p : allan_deviation(flicker, 1.0, AllanKind::oadev, m)) {
    const double expected = 2.0 * std::sqrt(2.0 * std::log(2.0) / std::acos(-1.0));
    ASSERT_TRUE(p.ci_low && p.ci_high);
    const double u = 0.5 * (*p.ci_high - *p.ci_low);
    EXPECT_NEAR(p.deviation, expected, 3.0 * u) << p.m;
  }
  const auto walk = power_law_noise(1 << 16, 2.0, 1.0, 12);
  for (const auto& p : allan_deviation(walk, 1.0, AllanKind::oadev, m)) {
    const double u = 0.5 * (*p.ci_high - *p.ci_low);
    EXPECT_NEAR(p.deviation, std::sqrt(static_cast<double>(p.m) / 3.0), 3.0 * u) << p.m;
  }
  EXPECT_THROW(power_law_noise(10, 2.5, 1.0, 1), Error);
}

// Total variance at short tau (issue figures, from SP 1065 Table 11 against the overlapping
// Allan variance's EDF for white rate noise in a record of 1e6 samples): Table 11 gives
// 1.5e6 at m = 1 where the estimator is the overlapping Allan variance, whose EDF is 6.7e5, and
// overstates by 2.25, 1.31 and 1.08 times at m = 1, 2, 4. The ratios are checked to the two
// digits given; the EDF used is the Allan variance's there, and Table 11's from m = 32.
TEST(TotdevEdf, ShortTauIsTheAllanVariances) {
  const std::size_t n = 1000000;
  const double adev_at_1 = greenhall_edf(0, 1, n + 1, false);
  EXPECT_NEAR(adev_at_1, 6.7e5, 0.05e5);
  EXPECT_DOUBLE_EQ(totdev_edf(0, 1, n), adev_at_1);
  const std::vector<std::pair<std::size_t, double>> ratios{{1, 2.25}, {2, 1.31}, {4, 1.08}};
  for (const auto& [m, ratio] : ratios) {
    const double table11 = 1.5 * static_cast<double>(n) / static_cast<double>(m);
    const double used = totdev_edf(0, m, n);
    EXPECT_NEAR(table11 / used, ratio, 0.006) << "m = " << m;
    EXPECT_DOUBLE_EQ(used, greenhall_edf(0, m, n + 1, false)) << "m = " << m;
  }
  // From m = 32 Table 11 (1.5 T/tau for white rate noise) is within 0.2 % of the Allan
  // variance's EDF, and the larger of the two is taken.
  const double t64 = 1.5 * static_cast<double>(n) / 64.0;
  EXPECT_NEAR(totdev_edf(0, 64, n) / t64, 1.0, 0.002);
  EXPECT_GE(totdev_edf(0, 64, n), t64);
  // Flicker and random-walk rate noise follow Table 11 at long tau.
  EXPECT_GE(totdev_edf(-1, 1000, n), 1.17 * 1000.0 - 0.22);
  EXPECT_GE(totdev_edf(-2, 1000, n), 0.93 * 1000.0 - 0.36);
}

TEST(GreenhallEdf, BadInput) {
  EXPECT_THROW(greenhall_edf(3, 4, 1000, false), Error);
  EXPECT_THROW(greenhall_edf(0, 600, 1000, false), Error);  // needs N >= 2m + 1 phase points
}

}  // namespace
}  // namespace accelcal::stats
