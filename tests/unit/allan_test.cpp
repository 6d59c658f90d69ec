#include <gtest/gtest.h>

#include <set>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/stats/allan.hpp"
#include "accelcal/stats/allan_edf.hpp"
#include "accelcal/stats/power_law_noise.hpp"
#include "stats/allan_sums.hpp"

namespace accelcal::stats {
namespace {

std::vector<double> white(std::size_t n, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> d(0.0, sigma);
  std::vector<double> y(n);
  for (auto& v : y) v = d(rng);
  return y;
}

// White noise of sigma at rate f: ADEV(tau) = sigma / sqrt(tau f) (SP 1065 Table 2, white FM).
// Each point must lie within 3 of its 68 % half-widths of that line.
TEST(Allan, WhiteNoiseFollowsSigmaOverRootTau) {
  const double rate = 10.0;
  const auto y = white(1 << 18, 2.0, 1);
  const auto factors = allan_factors("octave", y.size(), AllanKind::oadev);
  const auto a = allan_deviation(y, rate, AllanKind::oadev, factors);
  ASSERT_GE(a.size(), 15u);
  for (const auto& p : a) {
    if (p.edf < 10) continue;
    const double expected = 2.0 / std::sqrt(p.tau_s * rate);
    ASSERT_TRUE(p.ci_low && p.ci_high);
    EXPECT_NEAR(p.deviation, expected, 3.0 * 0.5 * (*p.ci_high - *p.ci_low)) << p.tau_s;
    EXPECT_LT(*p.ci_low, p.deviation);
    EXPECT_GT(*p.ci_high, p.deviation);
  }
}

// A random walk (integrated white noise) has the +1/2 slope.
TEST(Allan, RandomWalkHasPlusHalfSlope) {
  auto y = white(1 << 17, 1.0, 2);
  for (std::size_t i = 1; i < y.size(); ++i) y[i] += y[i - 1];
  const std::vector<std::size_t> m{64, 1024};
  const auto a = allan_deviation(y, 1.0, AllanKind::oadev, m);
  const double slope = std::log(a[1].deviation / a[0].deviation) / std::log(1024.0 / 64.0);
  EXPECT_NEAR(slope, 0.5, 0.1);
}

// For white FM, Mod AVAR / AVAR tends to 1/2 and the total deviation to the ADEV (SP 1065 §5.2).
TEST(Allan, ModifiedAndTotalAgainstOverlapping) {
  const auto y = white(1 << 17, 1.0, 3);
  const std::vector<std::size_t> m{64};
  const double adev = allan_deviation(y, 1.0, AllanKind::oadev, m)[0].deviation;
  const double mdev = allan_deviation(y, 1.0, AllanKind::mdev, m)[0].deviation;
  const double tdev = allan_deviation(y, 1.0, AllanKind::totdev, m)[0].deviation;
  EXPECT_NEAR(mdev / adev, 1.0 / std::sqrt(2.0), 0.05);
  EXPECT_NEAR(tdev / adev, 1.0, 0.05);
}

// At m = 1 the total deviation is the overlapping Allan deviation itself (the basis of its EDF
// there, accelcal/stats/allan_edf.hpp), and the modified deviation has its confidence interval
// from its own EDF as the others do.
TEST(Allan, TotalIsOverlappingAtOneAndEveryKindHasAnInterval) {
  const auto y = white(1 << 14, 1.0, 5);
  const std::vector<std::size_t> one{1};
  const auto adev = allan_deviation(y, 1.0, AllanKind::oadev, one)[0];
  const auto tdev = allan_deviation(y, 1.0, AllanKind::totdev, one)[0];
  EXPECT_NEAR(tdev.deviation / adev.deviation, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(tdev.edf, adev.edf);
  const std::vector<std::size_t> m{4};
  for (auto kind : {AllanKind::oadev, AllanKind::mdev, AllanKind::totdev}) {
    const auto p = allan_deviation(y, 1.0, kind, m)[0];
    ASSERT_TRUE(p.ci_low && p.ci_high);
    EXPECT_LT(*p.ci_low, p.deviation);
    EXPECT_GT(*p.ci_high, p.deviation);
    EXPECT_GT(p.edf, 1000.0);
  }
}

// The velocity random walk of white noise sigma at rate f is sigma / sqrt(f) per sqrt(Hz).
TEST(Allan, NoiseTermOfWhiteNoise) {
  const double rate = 100.0;
  const auto y = white(1 << 18, 0.5, 4);
  const auto a = allan_deviation(y, rate, AllanKind::oadev,
                                 allan_factors("octave", y.size(), AllanKind::oadev));
  const auto terms = noise_terms(a);
  ASSERT_FALSE(terms.empty());
  EXPECT_EQ(terms[0].name, "velocity_random_walk");
  EXPECT_NEAR(terms[0].value, 0.5 / std::sqrt(rate), 3 * terms[0].std_uncertainty + 1e-12);
}

// White noise plus a rate random walk: the rate's increments per sample have standard deviation
// K sqrt(tau0), and on the +1/2 slope ADEV(tau) = K sqrt(tau / 3) (IEEE Std 952 annex C), so the
// acceleration random walk read there is K, within its stated uncertainty (three times: the
// intervals are 68 %).
TEST(Allan, AccelerationRandomWalkOfASimulatedRecord) {
  const double rate = 10.0;
  const double k = 0.02;
  std::mt19937_64 rng(6);
  std::normal_distribution<double> w(0.0, 0.01), step(0.0, k * std::sqrt(1.0 / rate));
  std::vector<double> y(1 << 18);
  double walk = 0.0;
  for (auto& v : y) {
    walk += step(rng);
    v = w(rng) + walk;
  }
  const auto a = allan_deviation(y, rate, AllanKind::oadev,
                                 allan_factors("octave", y.size(), AllanKind::oadev));
  const auto terms = noise_terms(a);
  const NoiseTerm* arw = nullptr;
  for (const auto& t : terms) {
    if (t.name == "acceleration_random_walk") arw = &t;
  }
  ASSERT_NE(arw, nullptr);
  EXPECT_NEAR(arw->value, k, 3 * arw->std_uncertainty);
  EXPECT_NEAR(arw->slope, 0.5, 0.1);
  // The curve is a V (white noise down, random walk up), not flat: no bias instability is read.
  for (const auto& t : terms) EXPECT_NE(t.name, "bias_instability");
}

// White noise plus flicker (bias instability B): Kasdin's flicker of sigma_w has the Allan floor
// sqrt(2 ln 2 / pi) sigma_w = 0.664 sigma_w (PowerLawNoise.LevelsMatchTheirSpectra), and IEEE
// Std 952 annex C reads B as that floor / 0.664, so sigma_w = B. The
// bias instability read at the flat minimum is B within three of its stated uncertainties (68 %
// intervals), and the velocity random walk of the white part as well, each after the other's
// share of the variance is taken out at its reading point.
TEST(Allan, BiasInstabilityOfASimulatedRecord) {
  const double rate = 10.0;
  const double b = 1e-5;         // bias instability, record unit
  const double sigma = 6.64e-5;  // white part: ADEV = sigma / sqrt(tau f), meets 0.664 B at 10 s
  auto y = power_law_noise(1 << 20, 1.0, b, 21);
  const auto w = white(y.size(), sigma, 22);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += w[i];
  const auto a = allan_deviation(y, rate, AllanKind::oadev,
                                 allan_factors("octave", y.size(), AllanKind::oadev));
  const auto terms = noise_terms(a);
  const NoiseTerm* bi = nullptr;
  const NoiseTerm* vrw = nullptr;
  for (const auto& t : terms) {
    if (t.name == "bias_instability") bi = &t;
    if (t.name == "velocity_random_walk") vrw = &t;
  }
  ASSERT_NE(bi, nullptr);
  EXPECT_NEAR(bi->value, b, 3 * bi->std_uncertainty);
  EXPECT_GT(bi->tau_s, 50.0);  // on the floor, past the white noise
  ASSERT_NE(vrw, nullptr);
  EXPECT_NEAR(vrw->value, sigma / std::sqrt(rate), 3 * vrw->std_uncertainty);
}

TEST(Allan, BadInput) {
  const auto y = white(100, 1.0, 5);
  const std::vector<std::size_t> too_long{60};
  EXPECT_THROW(allan_deviation(y, 1.0, AllanKind::oadev, too_long), Error);
  std::vector<double> gap = y;
  gap[7] = std::nan("");
  const std::vector<std::size_t> one{1};
  EXPECT_THROW(allan_deviation(gap, 1.0, AllanKind::oadev, one), Error);
  EXPECT_THROW(allan_deviation(y, 0.0, AllanKind::oadev, one), Error);
  EXPECT_THROW(allan_factors("weekly", 100, AllanKind::oadev), Error);
  EXPECT_THROW(allan_factors("octave", 0, AllanKind::oadev), Error);  // (n - 1) / 2 would wrap
  EXPECT_THROW(allan_factors("octave", 2, AllanKind::totdev), Error);
}

// The phase as its definition in src/stats/allan.cpp states it, made here one block after
// another in the plainest way: halves [0, n/2) and [n/2, n), blocks of 4096 from each half's
// start summed in double and added in long double; x_{i+1} = (base + local) tau0 with local the
// running sum of y - mean in its block. The program's, which makes four blocks' sums at once,
// gives the same bits: for a record of several groups of four blocks and a remainder in each
// half, on one thread and on two (from 400 000 samples).
TEST(Allan, PhaseIsTheBlockwiseRunningSum) {
  for (std::size_t n : {std::size_t{100001}, std::size_t{400003}}) {
    const auto y = white(n, 0.7, 9);
    const double tau0 = 1.0 / 40.0;
    const std::size_t h = n / 2;
    long double half[2] = {0.0L, 0.0L};
    for (int side = 0; side < 2; ++side) {
      const std::size_t a0 = side == 0 ? 0 : h, b0 = side == 0 ? h : n;
      for (std::size_t a = a0; a < b0; a += 4096) {
        double block = 0.0;
        for (std::size_t i = a; i < std::min(b0, a + 4096); ++i) block += y[i];
        half[side] += block;
      }
    }
    const double mean = static_cast<double>((half[0] + half[1]) / static_cast<long double>(n));
    std::vector<double> x(n + 1, 0.0);
    for (int side = 0; side < 2; ++side) {
      const std::size_t a0 = side == 0 ? 0 : h, b0 = side == 0 ? h : n;
      long double acc = side == 0 ? 0.0L : half[0] - static_cast<long double>(mean) * h;
      for (std::size_t a = a0; a < b0; a += 4096) {
        double local = 0.0;
        const double base = static_cast<double>(acc);
        for (std::size_t i = a; i < std::min(b0, a + 4096); ++i) {
          local += y[i] - mean;
          x[i + 1] = (base + local) * tau0;
        }
        acc += local;
      }
    }
    const Phase phase(y, 1.0 / tau0);
    for (std::size_t i = 0; i <= n; ++i) ASSERT_EQ(phase.values()[i], x[i]) << n << " " << i;
  }
}

// A phase made where the samples lie (a record read from its file) is the phase made from a copy,
// bit for bit, for every kind; on both sides of the two-thread split (400 000 samples) and of
// the phase's 4096-sample blocks.
TEST(Allan, PhaseInPlaceIsThePhaseOfACopy) {
  for (std::size_t n : {std::size_t{4099}, std::size_t{400001}}) {
    const auto y = white(n, 1.5, 6);
    HugeArray<double> buffer(n + 1);
    std::copy(y.begin(), y.end(), buffer.data() + 1);
    const Phase in_place = Phase::in_place(std::move(buffer), 50.0);
    const Phase copied(y, 50.0);
    ASSERT_EQ(in_place.samples(), n);
    for (std::size_t i = 0; i <= n; ++i) ASSERT_EQ(in_place.values()[i], copied.values()[i]) << i;
    for (AllanKind kind : {AllanKind::oadev, AllanKind::mdev, AllanKind::totdev}) {
      const auto factors = allan_factors("octave", n, kind);
      const auto a = allan_deviation(in_place, kind, factors);
      const auto b = allan_deviation(y, 50.0, kind, factors);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].deviation, b[k].deviation);
        EXPECT_EQ(a[k].noise_alpha, b[k].noise_alpha);
      }
    }
  }
  HugeArray<double> gap(11);
  for (std::size_t i = 0; i < gap.size(); ++i) gap.data()[i] = 1.0;
  gap.data()[4] = std::nan("");
  try {
    Phase::in_place(std::move(gap), 1.0);
    ADD_FAILURE() << "a record with a NaN has no phase";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sample 4 is not a finite number"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Phase::in_place(HugeArray<double>(3), 1.0), Error);  // two samples
}

// Octave factors are summed several at a time, in one sweep over the phase; a factor asked for
// alone is summed by itself. Both must give the same bits (the same lanes in the same order), in
// whole blocks of 65536 terms and in the last, partial ones.
TEST(Allan, OctaveFactorsSummedTogetherAsAlone) {
  const auto y = white(700001, 1.0, 7);
  const Phase phase(y, 10.0);
  const auto octave = allan_factors("octave", y.size(), AllanKind::oadev);
  ASSERT_GE(octave.size(), 18u);
  const auto together = allan_deviation(phase, AllanKind::oadev, octave);
  for (std::size_t k = 0; k < octave.size(); ++k) {
    const std::vector<std::size_t> one{octave[k]};
    EXPECT_EQ(allan_deviation(phase, AllanKind::oadev, one)[0].deviation, together[k].deviation)
        << "m = " << octave[k];
  }
}

// The phase values the noise identification reads are gathered during the sums' sweep (the
// strided reads were most of the identification's time): every one is the phase's own,
// x[j m] for j up to the count, for octave and listed factors, in the first and last blocks,
// on one thread (a short record) and two. The overlapping ADEV then identifies each tau's noise
// as identify_noise_alpha does on the phase, on a record whose noise reddens with tau (white
// rate plus a random walk).
TEST(Allan, NoiseIdentifiedFromGatheredPhaseAsFromThePhase) {
  std::vector<double> y = white(900001, 1.0, 12);
  double walk = 0.0;
  const auto steps = white(y.size(), 2e-3, 13);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += (walk += steps[i]);
  const Phase phase(y, 100.0);
  const std::vector<std::size_t> listed{3, 10, 77, 1000, 4096, 30000, 65537, 200000};
  for (const auto& factors : {allan_factors("octave", y.size(), AllanKind::oadev), listed}) {
    const auto points = allan_deviation(phase, AllanKind::oadev, factors);
    std::set<int> seen;
    for (const auto& p : points) {
      const auto id = identify_noise_alpha(phase.values(), p.m);
      if (p.noise_source == "identified") {
        ASSERT_TRUE(id.has_value()) << p.m;
        EXPECT_EQ(p.noise_alpha, *id) << "m = " << p.m;
        seen.insert(*id);
      } else if (p.noise_source == "bounded") {
        ASSERT_TRUE(id.has_value()) << p.m;
        EXPECT_GT(*id, p.noise_alpha) << "m = " << p.m;
      } else {
        EXPECT_FALSE(id.has_value()) << "m = " << p.m << " " << p.noise_source;
      }
    }
    EXPECT_GE(seen.size(), 2u);  // white at short tau, redder at long
  }
  for (const std::size_t n : {std::size_t{5000}, std::size_t{900001}}) {
    const Phase p(std::vector<double>(y.begin(), y.begin() + static_cast<long>(n)), 100.0);
    const std::span<const double> x = p.values();
    const auto factors = allan_factors("octave", n, AllanKind::oadev);
    std::vector<detail::SecondDifferenceSeries> series;
    std::vector<std::vector<double>> storage;
    std::vector<detail::PhaseSamples> samples;
    for (std::size_t m : factors) {
      series.push_back({x.data(), m, x.size() - 2 * m});
      storage.emplace_back(noise_averages(x.size(), m) + 1, -1.0);
    }
    for (std::size_t k = 0; k < factors.size(); ++k) samples.push_back({factors[k], storage[k]});
    detail::fused_second_difference_sums(series, samples, x.data(), x.size());
    for (const auto& s : samples) {
      for (std::size_t j = 0; j < s.at.size(); ++j) {
        ASSERT_EQ(s.at[j], x[j * s.m]) << "n " << n << " m " << s.m << " j " << j;
      }
    }
  }
}

}  // namespace
}  // namespace accelcal::stats
