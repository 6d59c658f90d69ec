// A unit's history (issue 19): the step's E_n, the weighted drift line and its test, the
// stability figures, the individuals chart and the recalibration interval, on histories whose
// answers are known.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "accelcal/core/utc.hpp"
#include "accelcal/history/history.hpp"

namespace accelcal::history {
namespace {

using ::testing::HasSubstr;

// Points at `years` with values `y`, each with standard uncertainty `u` (k = 2).
std::vector<Point> points(const std::vector<double>& years, const std::vector<double>& y,
                          double u) {
  std::vector<Point> out;
  for (std::size_t i = 0; i < y.size(); ++i) {
    Point p;
    p.run_id = static_cast<long>(i + 1);
    p.years = years[i];
    p.value = y[i];
    p.coverage_factor = 2.0;
    p.expanded_uncertainty = 2.0 * u;
    out.push_back(p);
  }
  return out;
}

TEST(History, NormalisedErrorOfEachStep) {
  // ISO 13528 §9.7: E_n = (x − X) / sqrt(U_x² + U_X²): 0.3 / sqrt(0.2² + 0.2²) = 1.06066.
  const auto s = steps_of(points({0, 1, 2}, {10.0, 10.3, 10.4}, 0.1));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].change, 0.3, 1e-12);
  EXPECT_NEAR(s[0].expanded_uncertainty, 0.2828427, 1e-7);
  EXPECT_NEAR(s[0].normalised_error, 1.0606602, 1e-7);
  EXPECT_FALSE(s[0].consistent);
  EXPECT_NEAR(s[1].normalised_error, 0.3535534, 1e-7);
  EXPECT_TRUE(s[1].consistent);
}

// Equal weights: the weighted line is the ordinary one, by hand from the closed form
// (JCGM 100:2008 H.3): y = 2 + 0.5 t + e, e = (0.1, −0.1, 0, 0.1, −0.1) at t = 0..4 gives
// b = 0.5 + Σ(t − 2) e / Σ(t − 2)² = 0.5 − 0.2/10 = 0.48, a = ȳ − b t̄ = 2.0 + 1.0 − 0.96 = 2.04;
// with u = 0.1 the stated u(b) = u / sqrt(10) and u(a) = u sqrt(Σt² / (n Σ(t − t̄)²)) =
// 0.1 sqrt(30/50).
TEST(History, DriftLineByWeightedLeastSquares) {
  const std::vector<double> t{0, 1, 2, 3, 4};
  std::vector<double> y;
  const std::vector<double> e{0.1, -0.1, 0.0, 0.1, -0.1};
  for (std::size_t i = 0; i < t.size(); ++i) y.push_back(2.0 + 0.5 * t[i] + e[i]);
  std::string reason;
  const auto d = drift_of(points(t, y, 0.1), &reason);
  ASSERT_TRUE(d) << reason;
  EXPECT_NEAR(d->rate_per_year, 0.48, 1e-12);
  EXPECT_NEAR(d->intercept, 2.04, 1e-12);
  EXPECT_EQ(d->dof, 3u);
  // residuals 0.06, −0.12, 0, 0.12, −0.06 over u = 0.1: chi² = (0.36+1.44+0+1.44+0.36) = 3.6
  EXPECT_NEAR(d->chi_squared, 3.6, 1e-9);
  EXPECT_NEAR(d->birge_ratio, std::sqrt(1.2), 1e-9);
  // The scatter exceeds the stated u: the uncertainties are scaled and the test is Student t
  // at 3 dof (t_0.975(3) = 3.182446, JCGM 100:2008 Table G.2).
  EXPECT_NEAR(d->u_rate, std::sqrt(1.2) * 0.1 / std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(d->u_intercept, std::sqrt(1.2) * 0.1 * std::sqrt(30.0 / 50.0), 1e-12);
  EXPECT_NEAR(d->critical, 3.182446, 1e-6);
  EXPECT_TRUE(d->significant);
  // Within their uncertainties: stated as they are, the normal 1.959964 the critical value.
  const auto stated = drift_of(points(t, y, 0.2), &reason);
  ASSERT_TRUE(stated);
  EXPECT_EQ(stated->scale, 1.0);
  EXPECT_NEAR(stated->u_rate, 0.2 / std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(stated->critical, 1.959964, 1e-6);
  // A point with twice the uncertainty counts a quarter as much: moving it moves the line less.
  auto weighted = points(t, y, 0.1);
  weighted[4].expanded_uncertainty *= 2.0;
  weighted[4].value += 1.0;
  auto unweighted = points(t, y, 0.1);
  unweighted[4].value += 1.0;
  EXPECT_LT(drift_of(weighted, &reason)->rate_per_year,
            drift_of(unweighted, &reason)->rate_per_year);
}

TEST(History, TooShortForADriftOrAnInterval) {
  std::string reason;
  const auto two = points({0, 1}, {1.0, 1.1}, 0.1);
  EXPECT_FALSE(drift_of(two, &reason));
  EXPECT_THAT(reason, HasSubstr("three or more calibrations"));
  const auto i = interval_of(two, std::nullopt, calibration::ToleranceLimits{0.0, 2.0},
                             "2022-03-01", HistoryOptions{});
  EXPECT_FALSE(i.available);
  EXPECT_THAT(i.reason, HasSubstr("three or more calibration dates, this history has 2"));
  const auto no_tolerance = interval_of(points({0, 1, 2}, {1, 1, 1}, 0.1), std::nullopt,
                                        std::nullopt, "2022-03-01", HistoryOptions{});
  EXPECT_THAT(no_tolerance.reason, HasSubstr("no tolerance"));
}

// Without drift, points scattered exactly as their stated u say: the test's size. Where
// chi²/3 <= 1 (60.8 % of histories, P(chi²_3 <= 3)) it is the normal test at 5 %; where the
// Birge ratio scales u(b) the Student t at 3 dof rarely rejects, so the size is 3.05 %
// (400 000 histories simulated by a separate script; 2000 here, binomial sd 0.38 %, bounds
// about ±2.6 sd). Seed 19 of std::mt19937_64.
TEST(History, DriftTestHasItsStatedSize) {
  std::mt19937_64 rng(19);
  std::normal_distribution<double> n(0.0, 1.0);
  int significant = 0;
  const int histories = 2000;
  for (int h = 0; h < histories; ++h) {
    std::vector<double> y;
    for (int i = 0; i < 5; ++i) y.push_back(0.2 + 1e-5 * n(rng));
    std::string reason;
    const auto d = drift_of(points({0, 1, 2, 3, 4}, y, 1e-5), &reason);
    ASSERT_TRUE(d);
    significant += d->significant ? 1 : 0;
  }
  const double rate = static_cast<double>(significant) / histories;
  EXPECT_GT(rate, 0.0205);
  EXPECT_LT(rate, 0.0405);
}

// Done-when of issue 19: with the drift set to zero, no significant drift in at least 95 % of
// 200 histories. As on the station: each calibration's U holds its instruments' systematic
// components (which move from one yearly recalibration of the instruments to the next) and
// the random ones; the values scatter by both. Five calibrations over four years, K1 0.2 mA/g
// with u = 16 ppm, std::mt19937_64 seed 2019.
TEST(History, NoDriftFoundWhereThereIsNone) {
  std::mt19937_64 rng(2019);
  std::normal_distribution<double> n(0.0, 1.0);
  int quiet = 0;
  for (int h = 0; h < 200; ++h) {
    std::vector<double> y;
    for (int i = 0; i < 5; ++i) y.push_back(0.2 * (1.0 + 16e-6 * n(rng)));
    std::string reason;
    const auto d = drift_of(points({0, 1, 2, 3, 4}, y, 0.2 * 16e-6), &reason);
    ASSERT_TRUE(d) << reason;
    quiet += d->significant ? 0 : 1;
  }
  EXPECT_GE(quiet, 190) << quiet << " of 200 without a significant drift";
}

TEST(History, StabilityAndControlChart) {
  const auto p = points({0, 1, 2, 3, 4, 5}, {1.0, 1.2, 0.9, 1.1, 1.0, 3.0}, 0.1);
  const auto s = stability_of(p, nullptr, true);
  ASSERT_TRUE(s);
  // mean 8.2/6 = 1.366667, squared deviations 3.253333: s = sqrt(3.253333/5) = 0.806639
  EXPECT_NEAR(s->s_about_mean, 0.806639, 1e-6);
  EXPECT_NEAR(*s->relative_ppm, 0.806639 / 1.366667 * 1e6, 1.0);
  const auto c = control_chart_of(p);
  ASSERT_TRUE(c);
  // moving ranges 0.2, 0.3, 0.2, 0.1, 2.0: mean 0.56, sigma = 0.56/1.128 = 0.496454
  EXPECT_NEAR(c->sigma, 0.496454, 1e-6);
  EXPECT_NEAR(c->upper, 1.366667 + 3 * 0.496454, 1e-5);
  EXPECT_EQ(c->outside, (std::vector<long>{6}));  // 3.0 > 2.856
  EXPECT_FALSE(c->trend);
  const auto rising = control_chart_of(points({0, 1, 2, 3, 4, 5}, {1, 2, 3, 4, 5, 6}, 0.1));
  EXPECT_TRUE(rising->trend);  // six in a row rising
}

// A line of known drift, nearly no uncertainty: the tolerance is reached where the line meets
// it, t* = (upper − a) / b: a = 0, b = 1 per year, upper 6.5: 2.5 years after the last point
// at t = 4, i.e. on 2022-03-01 + 6.5 years.
TEST(History, IntervalWhereTheLineMeetsTheTolerance) {
  const auto p = points({0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}, 1e-9);
  std::string reason;
  const auto d = drift_of(p, &reason);
  ASSERT_TRUE(d);
  const auto i = interval_of(p, d, calibration::ToleranceLimits{std::nullopt, 6.5}, "2022-03-01",
                             HistoryOptions{});
  ASSERT_TRUE(i.available) << i.reason;
  EXPECT_EQ(i.limit, "upper");
  EXPECT_NEAR(i.years_after_last, 2.5, 2.0 / 365.25);
  EXPECT_EQ(i.next_date_utc,
            utc::date(utc::add_years(*utc::parse("2022-03-01"), 4.0 + i.years_after_last)));
  EXPECT_EQ(i.next_date_utc.substr(0, 7), "2028-08");
  // A wide prediction band brings it forward; a far tolerance is capped at the longest interval.
  const auto wide = points({0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}, 0.5);
  const auto i2 =
      interval_of(wide, drift_of(wide, &reason), calibration::ToleranceLimits{std::nullopt, 6.5},
                  "2022-03-01", HistoryOptions{});
  EXPECT_LT(i2.years_after_last, 2.5);
  const auto far = interval_of(p, d, calibration::ToleranceLimits{-100.0, 100.0}, "2022-03-01",
                               HistoryOptions{});
  EXPECT_TRUE(far.capped);
  EXPECT_NEAR(far.years_after_last, 5.0, 1e-9);
}

// A change whose whole uncertainty the two calibrations share is exact: E_n is infinite when the
// values differ (stats::normalised_error), not 0 as if they agreed.
TEST(History, AChangeWithNothingOwnIsNotCalledConsistent) {
  auto p = points({0, 1}, {10.0, 10.3}, 0.1);
  for (auto& q : p) q.shared.push_back({"all of it", 0.1});
  const auto s = steps_of(p);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].expanded_uncertainty, 0.0);
  EXPECT_TRUE(std::isinf(s[0].normalised_error));
  EXPECT_FALSE(s[0].consistent);
}

// Points as `points` makes them, each with a part `shared_u` of its u from one source common
// to all (the same resistor calibration, say): u² = own² + shared².
std::vector<Point> sharing(const std::vector<double>& years, const std::vector<double>& y,
                           double own_u, double shared_u) {
  auto out = points(years, y, std::hypot(own_u, shared_u));
  for (auto& p : out) p.shared.push_back({"R/resistor · certificate EX-1", shared_u});
  return out;
}

// Issue 45: what calibrations share cancels in their change. One source common to every
// calibration: V = D + c² 1 1', and since 1 is the line's first column the shared error is
// absorbed by the intercept. So, by hand (the weighted line on the own parts alone, equal
// weights, t = 0..4): b and u(b) = own / sqrt(Σ(t − t̄)²) = own / sqrt(10); u²(a) = own² Σt² /
// (n Σ(t − t̄)²) + c² = own² 30/50 + c²; the next calibration's band at t: the line's own part,
// own² (1/n + (t − t̄)² / 10), plus its own own², the shared c² cancelling.
TEST(History, SharedComponentsCancelInTheDrift) {
  const std::vector<double> t{0, 1, 2, 3, 4};
  const double own = 5.0, c = 50.0;
  // A K0 drifting by 28 ug/year, the values on the line but for -1, +1, 0, -1, +1 ug.
  const std::vector<double> e{-1.0, 1.0, 0.0, -1.0, 1.0};
  std::vector<double> y;
  for (std::size_t i = 0; i < t.size(); ++i) y.push_back(-260.0 + 28.0 * t[i] + e[i]);
  std::string reason;
  const auto d = drift_of(sharing(t, y, own, c), &reason);
  ASSERT_TRUE(d) << reason;
  // b = 28 + Σ(t − 2) e / Σ(t − 2)², Σ(t − 2) e = (−2)(−1) + (−1)(1) + 0 + (1)(−1) + (2)(1)
  // = 2: b = 28.2.
  EXPECT_NEAR(d->rate_per_year, 28.2, 1e-9);
  EXPECT_NEAR(d->u_rate, own / std::sqrt(10.0), 1e-9);
  EXPECT_NEAR(d->u_intercept, std::sqrt(own * own * 30.0 / 50.0 + c * c), 1e-9);
  EXPECT_EQ(d->shared_sources, 1u);
  EXPECT_TRUE(d->significant);  // t = 28.2 / 1.58 = 17.8
  // Its chi² is the own parts' alone: Σ r² / own² with the residuals of the fitted line.
  double chi2 = 0.0;
  const double a = d->intercept;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double r = y[i] - a - 28.2 * t[i];
    chi2 += r * r / (own * own);
  }
  EXPECT_NEAR(d->chi_squared, chi2, 1e-9);
  EXPECT_NEAR(d->scale, 1.0, 0.0);
  for (const double at : {4.0, 5.0, 6.5}) {
    const double line_own = own * own * (1.0 / 5.0 + (at - 2.0) * (at - 2.0) / 10.0);
    EXPECT_NEAR(d->next_calibration_u(at), std::sqrt(line_own + own * own), 1e-9) << at;
    EXPECT_NEAR(d->prediction_u(at), std::sqrt(line_own + c * c), 1e-9) << at;
  }
  // Counted as independent, the same calibrations scatter a hundred times less than their u
  // says (Birge ratio 0.02) and the drift is not significant: what the history did before.
  const auto independent = drift_of(points(t, y, std::hypot(own, c)), &reason);
  ASSERT_TRUE(independent);
  EXPECT_LT(independent->birge_ratio, 0.05);
  EXPECT_FALSE(independent->significant);
  // A step's change: U(Δ)² = U_a² + U_b² − 2 k_a k_b c² = 2 (2 own)².
  const auto s = steps_of(sharing(t, y, own, c));
  EXPECT_NEAR(s[0].expanded_uncertainty, std::sqrt(2.0) * 2.0 * own, 1e-9);
  EXPECT_NEAR(s[0].normalised_error, (y[1] - y[0]) / (std::sqrt(2.0) * 2.0 * own), 1e-9);
}

// Sources shared by some calibrations only (a DMM recalibrated after the third): the GLS line
// against the normal equations written out here with the covariance matrix by hand.
TEST(History, GeneralisedLineMatchesItsNormalEquations) {
  const std::vector<double> t{0, 1, 2, 3, 4, 5};
  const std::vector<double> y{1.0, 1.9, 3.2, 3.9, 5.1, 6.0};
  auto p = points(t, y, 0.5);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p[i].shared.push_back({i < 3 ? "dmm · certificate A" : "dmm · certificate B", 0.3});
    p[i].shared.push_back({"g · survey", 0.2});
  }
  std::string reason;
  const auto d = drift_of(p, &reason);
  ASSERT_TRUE(d) << reason;
  // V: 0.25 on the diagonal; 0.09 + 0.04 within a certificate, 0.04 across.
  const std::size_t n = t.size();
  std::vector<std::vector<double>> v(n, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      v[i][j] = i == j ? 0.25 : ((i < 3) == (j < 3) ? 0.13 : 0.04);
    }
  }
  // W = V⁻¹ by Gauss-Jordan, then the 2 × 2 normal equations X'WX β = X'Wy.
  std::vector<std::vector<double>> w(n, std::vector<double>(n, 0.0));
  for (std::size_t i = 0; i < n; ++i) w[i][i] = 1.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double pivot = v[k][k];
    for (std::size_t j = 0; j < n; ++j) {
      v[k][j] /= pivot;
      w[k][j] /= pivot;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (i == k) continue;
      const double f = v[i][k];
      for (std::size_t j = 0; j < n; ++j) {
        v[i][j] -= f * v[k][j];
        w[i][j] -= f * w[k][j];
      }
    }
  }
  double s00 = 0, s01 = 0, s11 = 0, b0 = 0, b1 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      s00 += w[i][j];
      s01 += w[i][j] * t[j];
      s11 += t[i] * w[i][j] * t[j];
      b0 += w[i][j] * y[j];
      b1 += t[i] * w[i][j] * y[j];
    }
  }
  const double det = s00 * s11 - s01 * s01;
  EXPECT_NEAR(d->rate_per_year, (s00 * b1 - s01 * b0) / det, 1e-12);
  EXPECT_NEAR(d->intercept, (s11 * b0 - s01 * b1) / det, 1e-12);
  EXPECT_NEAR(d->u_rate, d->scale * std::sqrt(s00 / det), 1e-12);
  EXPECT_NEAR(d->u_intercept, d->scale * std::sqrt(s11 / det), 1e-12);
  EXPECT_EQ(d->shared_sources, 3u);
}

// The prediction band of a next calibration covers it as often as it says: synthetic
// histories of five yearly calibrations with an own error (u 2) and one shared with the next
// (u 10), a true drift of 3 per year; the sixth calibration against the band of the first five.
TEST(History, PredictionBandCoversTheNextCalibration) {
  std::mt19937_64 rng(20261224);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double own = 2.0, shared = 10.0;
  const std::vector<double> t{0, 1, 2, 3, 4};
  int stated = 0, used = 0, line = 0;
  constexpr int kTrials = 4000;
  for (int trial = 0; trial < kTrials; ++trial) {
    const double common = shared * n01(rng);
    std::vector<double> y;
    for (double ti : t) y.push_back(100.0 + 3.0 * ti + common + own * n01(rng));
    const double next = 100.0 + 3.0 * 5.0 + common + own * n01(rng);
    std::string reason;
    const auto d = drift_of(sharing(t, y, own, shared), &reason);
    ASSERT_TRUE(d) << reason;
    const double miss = std::abs(next - (d->intercept + d->rate_per_year * 5.0));
    // The band from the stated uncertainties, k = 1.96.
    if (miss <= 1.959964 * d->next_calibration_u(5.0) / d->scale) ++stated;
    // As the history uses it: scaled by the Birge ratio where that exceeds 1, with Student t.
    if (miss <= d->critical * d->next_calibration_u(5.0)) ++used;
    if (miss <= d->critical * d->prediction_u(5.0)) ++line;
  }
  // 4000 trials: a standard error of 0.34 % about 95 %. The stated band covers as it says
  // (95.05 % when this was written).
  EXPECT_NEAR(static_cast<double>(stated) / kTrials, 0.95, 0.011);
  // Scaling where the scatter happens to exceed the stated u (dof 3) only widens it: 97.1 %,
  // as the drift test's size is below 5 % (DriftTestHasItsStatedSize).
  EXPECT_GE(static_cast<double>(used) / kTrials, 0.95);
  EXPECT_LT(static_cast<double>(used) / kTrials, 0.98);
  // The line's band alone (with the shared part in the intercept) covers far more: not the
  // band of a next calibration, whose shared error is the line's too.
  EXPECT_GT(static_cast<double>(line) / kTrials, 0.995);
}

TEST(Utc, ParsesAndFormatsInstants) {
  const auto t = utc::parse("2024-02-29T23:59:59.5Z");
  ASSERT_TRUE(t);
  EXPECT_EQ(utc::format(*t), "2024-02-29T23:59:59.500Z");
  EXPECT_EQ(utc::format(*utc::parse("2024-03-01T01:00:00+02:00")), "2024-02-29T23:00:00.000Z");
  EXPECT_EQ(utc::date(*utc::parse("2026-12-18")), "2026-12-18");
  EXPECT_FALSE(utc::parse("2023-02-29"));  // not a day
  EXPECT_FALSE(utc::parse("18.12.2026"));
  EXPECT_FALSE(utc::parse("2026-12-18T10:00:00 local"));
  EXPECT_NEAR(utc::years_between(*utc::parse("2022-03-01"), *utc::parse("2026-03-01")),
              1461.0 / 365.25, 1e-12);
}

}  // namespace
}  // namespace accelcal::history
