#include "accelcal/stats/allan_edf.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "accelcal/core/error.hpp"

namespace accelcal::stats {

namespace {

constexpr int kD = 2;  // difference order of the Allan and modified Allan variances
constexpr double kJmax = 100.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

// [GreenhallRiley2003] eq. (8): sw(t) for each alpha (the signs cancel in the EDF: every term is
// a square of a combination of sw divided by another).
double sw(double t, int alpha) {
  const double a = std::abs(t);
  const double lg = a > 0.0 ? std::log(a) : 0.0;
  switch (alpha) {
    case 2:
      return -a;
    case 1:
      return t * t * lg;
    case 0:
      return a * a * a;
    case -1:
      return -(t * t) * (t * t) * lg;
    case -2:
      return -(a * a) * (a * a) * a;
    case -3:
      return (t * t) * (t * t) * (t * t) * lg;
    case -4:
      return (a * a) * (a * a) * (a * a) * a;
  }
  assert(false && "alpha out of range");
  return 0.0;
}

// [GreenhallRiley2003] eq. (9): the filter factor F (1: modified; m: unmodified; infinity: the
// limit of large m).
double sx(double t, double f, int alpha) {
  if (std::isinf(f)) return sw(t, alpha + 2);
  return f * f * (2.0 * sw(t, alpha) - sw(t - 1.0 / f, alpha) - sw(t + 1.0 / f, alpha));
}

// [GreenhallRiley2003] eq. (10) for d = 2: the binomial second difference of sx.
double sz(double t, double f, int alpha) {
  return 6.0 * sx(t, f, alpha) - 4.0 * (sx(t - 1.0, f, alpha) + sx(t + 1.0, f, alpha)) +
         sx(t - 2.0, f, alpha) + sx(t + 2.0, f, alpha);
}

// [GreenhallRiley2003] eq. (12): the basic sum.
double basic_sum(double j_terms, double m_terms, double s, double f, int alpha) {
  const double z0 = sz(0.0, f, alpha);
  const double zj = sz(j_terms / s, f, alpha);
  double sum = z0 * z0 + (1.0 - j_terms / m_terms) * zj * zj;
  for (double j = 1.0; j < j_terms; j += 1.0) {
    const double z = sz(j / s, f, alpha);
    sum += 2.0 * (1.0 - j / m_terms) * z * z;
  }
  return sum;
}

struct Coefficients {
  double a0, a1;
};

// [GreenhallRiley2003] Table 1 (modified variances) and Table 2 (unmodified, alpha <= 0 and
// alpha = 1), the d = 2 column, rows alpha = 2, 1, 0, -1, -2; and Table 3 (b0, b1) for d = 2.
// Asymptotic forms of the basic sum for large J; tests/unit/allan_edf_test.cpp checks each
// against the sum itself.
constexpr std::array<Coefficients, 5> kTable1{
    {{7.0 / 9.0, 0.5}, {0.997, 0.616}, {1.033, 0.607}, {1.048, 0.534}, {1.302, 0.535}}};
constexpr std::array<Coefficients, 5> kTable2{
    {{35.0 / 18.0, 1.0}, {790.0, 410.0}, {2.0 / 3.0, 1.0 / 3.0}, {0.852, 0.375}, {1.079, 0.368}}};
constexpr Coefficients kTable3{15.23, 12.0};

std::size_t row(int alpha) {
  return static_cast<std::size_t>(2 - alpha);
}

// The modified variance from the sampled phase, computed exactly in discrete time: z_j sums m
// second differences d_i = x_{i+2m} - 2x_{i+m} + x_i, the phase's generalised autocovariance
// at lag k being sw(k, alpha + 2) (white phase: a unit impulse). EDF = M / (sum_{|k|<J}
// (1 - |k|/M) rho(k)^2 + (1 - J/M) rho(J)^2), J = 3m, the basic sum of [GreenhallRiley2003] eq.
// (12) at integer lags. O(m^2): used for m <= kDiscreteMax, where the paper's continuous model
// (phase averaged over tau, F = 1) departs from the sampled estimator (at m = 1 by 17 %).
constexpr std::size_t kDiscreteMax = 64;

double modified_edf_sampled(int alpha, std::size_t m, double big_m) {
  const auto cov_x = [alpha](double k) {
    if (alpha == 2) return k == 0.0 ? 1.0 : 0.0;
    return sw(k, alpha + 2);
  };
  const auto md = static_cast<double>(m);
  const auto cov_d = [&](double k) {
    constexpr double c[3] = {1.0, -2.0, 1.0};
    double v = 0.0;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) v += c[a] * c[b] * cov_x(k + (b - a) * md);
    }
    return v;
  };
  const auto cov_z = [&](double k) {
    double v = 0.0;
    for (double u = -(md - 1.0); u <= md - 1.0; u += 1.0) v += (md - std::abs(u)) * cov_d(k + u);
    return v;
  };
  const double c0 = cov_z(0.0);
  double sum = 1.0;
  const double j_terms = std::min(big_m, 3.0 * md);
  for (double k = 1.0; k < j_terms; k += 1.0) {
    const double rho = cov_z(k) / c0;
    sum += 2.0 * (1.0 - k / big_m) * rho * rho;
  }
  const double rho_j = cov_z(j_terms) / c0;  // the paper's end term (non-zero for log kernels)
  return big_m / (sum + (1.0 - j_terms / big_m) * rho_j * rho_j);
}

}  // namespace

double greenhall_edf(int alpha, std::size_t m_factor, std::size_t n_phase, bool modified) {
  if (alpha < -2 || alpha > 2) {
    throw Error("noise exponent alpha must lie in [-2, 2], got " + std::to_string(alpha));
  }
  const auto m = static_cast<double>(m_factor);
  const auto n = static_cast<double>(n_phase);
  const double f = modified ? 1.0 : m;
  const double s = m;  // overlapping estimators: every phase sample starts a term
  const double l = m / f + m * kD;
  if (m_factor < 1 || n < l) {
    throw Error("greenhall_edf: " + std::to_string(n_phase) +
                " phase points are too few for m = " + std::to_string(m_factor));
  }
  const double big_m = 1.0 + std::floor(s * (n - l) / m);
  const double j = std::min(big_m, (kD + 1) * s);
  const double r = big_m / s;
  double inv_edf = 0.0;
  if (modified && alpha != 1 && m_factor <= kDiscreteMax) {
    return modified_edf_sampled(alpha, m_factor, big_m);
  }
  if (modified) {
    // Case 1: modified variances, every alpha.
    if (j <= kJmax) {
      const double z0 = sz(0.0, 1.0, alpha);
      inv_edf = basic_sum(j, big_m, s, 1.0, alpha) / (z0 * z0 * big_m);
    } else if (r >= kD + 1) {
      const Coefficients c = kTable1[row(alpha)];
      inv_edf = (c.a0 - c.a1 / r) / r;
    } else {
      const double z0 = sz(0.0, 1.0, alpha);
      inv_edf = basic_sum(kJmax, kJmax, kJmax / r, 1.0, alpha) / (z0 * z0 * kJmax);
    }
  } else if (alpha <= 0) {
    // Case 2: unmodified variances, alpha <= 0, with the paper's F = infinity throughout (its
    // variant b): that is the phase sampled rather than averaged over tau0, which is what the
    // phase of sampled rate data is (x_k sums the samples), and for white rate noise it gives
    // the discrete estimator's EDF exactly (at m = 1: 2M/3). The paper's variant a (F = m,
    // used for m (d + 1) <= 100) models a counter averaging the phase over tau0 and differs by
    // up to 15 % at small m (tests/unit/allan_edf_test.cpp).
    if (j <= kJmax) {
      const double z0 = sz(0.0, kInf, alpha);
      inv_edf = basic_sum(j, big_m, s, kInf, alpha) / (z0 * z0 * big_m);
    } else if (r >= kD + 1) {
      const Coefficients c = kTable2[row(alpha)];
      inv_edf = (c.a0 - c.a1 / r) / r;
    } else {
      const double z0 = sz(0.0, kInf, alpha);
      inv_edf = basic_sum(kJmax, kJmax, kJmax / r, kInf, alpha) / (z0 * z0 * kJmax);
    }
  } else if (alpha == 1) {
    // Case 3: unmodified, flicker phase.
    if (j <= kJmax) {
      const double z0 = sz(0.0, m, 1);
      inv_edf = basic_sum(j, big_m, s, m, 1) / (z0 * z0 * big_m);
    } else if (r >= kD + 1) {
      const Coefficients a = kTable2[row(1)];
      const double b = kTable3.a0 + kTable3.a1 * std::log(m);
      inv_edf = (a.a0 - a.a1 / r) / (b * b * r);
    } else {
      const double b = kTable3.a0 + kTable3.a1 * std::log(m);
      const double mp = kJmax / r;
      inv_edf = basic_sum(kJmax, kJmax, mp, mp, 1) / (b * b * kJmax);
    }
  } else {
    // Case 4: unmodified, white phase: a0 = C(4d, 2d) / C(2d, d)^2 = 70 / 36, a1 = d / 2.
    // The paper leaves K = ceil(r) <= d open; there the unmodified estimate has at most a few
    // independent terms, and the basic sum of case 2's form is used instead.
    if (std::ceil(r) <= kD) {
      const double z0 = sz(0.0, m, 2);
      inv_edf = basic_sum(j, big_m, s, m, 2) / (z0 * z0 * big_m);
    } else {
      inv_edf = (70.0 / 36.0 - kD / 2.0 / r) / big_m;
    }
  }
  return 1.0 / inv_edf;
}

double detail::greenhall_edf_full_sum(int alpha, std::size_t m_factor, std::size_t n_phase,
                                      bool modified) {
  const auto m = static_cast<double>(m_factor);
  const double f = modified ? 1.0 : (alpha <= 0 ? kInf : m);
  const double l = (modified ? m : 1.0) + m * kD;
  const double big_m = 1.0 + std::floor((static_cast<double>(n_phase) - l));
  const double j = std::min(big_m, (kD + 1) * m);
  const double z0 = sz(0.0, f, alpha);
  return 1.0 / (basic_sum(j, big_m, m, f, alpha) / (z0 * z0 * big_m));
}

// [Riley2008] Table 11: EDF = b (T / tau) - c, fitted at long averaging times.
double totdev_table11_edf(int alpha, std::size_t m, std::size_t n_rate) {
  const double ratio = static_cast<double>(n_rate) / static_cast<double>(m);  // T / tau
  switch (alpha) {
    case 0:
      return 1.50 * ratio;
    case -1:
      return 1.17 * ratio - 0.22;
    default:  // -2
      return 0.93 * ratio - 0.36;
  }
}

double totdev_edf(int alpha, std::size_t m, std::size_t n_rate) {
  // The overlapping Allan variance's EDF for the same record: at m = 1 the total variance is
  // that estimator (tests/unit/allan_test.cpp checks the two agree there), and at short
  // tau it differs from it only by the few terms the extension adds at the ends.
  const double adev = greenhall_edf(alpha, m, n_rate + 1, false);
  if (alpha > 0 || m < kTotdevTable11FromM) return adev;
  // Where Table 11 holds the total variance is at least as well known as the Allan variance.
  return std::max(adev, totdev_table11_edf(alpha, m, n_rate));
}

namespace {

// The sum of term(i) for i < n in 8 lanes (i mod 8), added pairwise at the end: no chain of
// dependent adds as long as n (the identification's sums were bound by their latency), and the
// same operations in the same order on every machine.
template <class Term>
double lane_sum(std::size_t n, Term term) {
  double lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    for (std::size_t l = 0; l < 8; ++l) lane[l] += term(i + l);
  }
  for (std::size_t l = 0; i < n; ++i, ++l) lane[l] += term(i);
  return ((lane[0] + lane[1]) + (lane[2] + lane[3])) + ((lane[4] + lane[5]) + (lane[6] + lane[7]));
}

// delta = r1 / (1 + r1) of the series term(0 .. n - 1), r1 its lag-1 autocorrelation; empty for
// a constant series.
template <class Term>
std::optional<double> lag1_delta(std::size_t n, Term term) {
  const double mean = lane_sum(n, term) / static_cast<double>(n);
  const double den =
      lane_sum(n, [&](std::size_t i) { return (term(i) - mean) * (term(i) - mean); });
  const double num =
      lane_sum(n - 1, [&](std::size_t i) { return (term(i) - mean) * (term(i + 1) - mean); });
  if (!(den > 0.0)) return std::nullopt;
  const double r1 = num / den;
  return r1 / (1.0 + r1);
}

}  // namespace

std::size_t noise_averages(std::size_t nx, std::size_t m) {
  if (m < 1 || nx < 2) return 0;
  return std::min<std::size_t>((nx - 1) / m, std::size_t{1} << 16);
}

std::optional<int> identify_noise_alpha(std::span<const double> x, std::size_t m) {
  const std::size_t count = noise_averages(x.size(), m);
  if (count < 30) return std::nullopt;
  std::vector<double> at(count + 1);
  for (std::size_t j = 0; j <= count; ++j) at[j] = x[j * m];
  return identify_noise_alpha_at(at);
}

std::optional<int> identify_noise_alpha_at(std::span<const double> at) {
  if (at.size() < 31) return std::nullopt;
  const std::size_t count = at.size() - 1;
  // [RileyGreenhall2004]: difference until the lag-1 autocorrelation r1 gives
  // delta = r1 / (1 + r1) < 0.25 (stationary), at most d_max = 2 times for the Allan variances;
  // then p = -2 (delta + d) and, for rate data, alpha = round(p). The averages are the phase
  // values' differences, taken as they are read; only a further difference is stored.
  constexpr int kDmax = 2;
  std::optional<double> delta = lag1_delta(count, [&](std::size_t i) { return at[i + 1] - at[i]; });
  std::vector<double> z;
  for (int d = 0;; ++d) {
    if (!delta) return std::nullopt;
    if (*delta < 0.25 || d >= kDmax) {
      const double p = -2.0 * (*delta + d);
      return std::clamp(static_cast<int>(std::lround(p)), -2, 2);
    }
    if (d == 0) {
      z.resize(count);
      for (std::size_t j = 0; j < count; ++j) z[j] = at[j + 1] - at[j];
    }
    for (std::size_t i = 0; i + 1 < z.size(); ++i) z[i] = z[i + 1] - z[i];
    z.pop_back();
    delta = lag1_delta(z.size(), [&](std::size_t i) { return z[i]; });
  }
}

}  // namespace accelcal::stats
