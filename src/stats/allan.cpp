#include "accelcal/stats/allan.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <thread>

#include "accelcal/core/check.hpp"
#include "accelcal/core/huge_array.hpp"
#include "accelcal/stats/allan_edf.hpp"

namespace accelcal::stats {

namespace {

using PhaseBuffer = HugeArray<double>;

// Phase x_0 = 0, x_k = tau0 sum_{i<k} (y_i - mean): the SP 1065 §5.2 form of rate data, centred
// so that the sums keep their digits over long records (the deviations do not see a constant).
// Blocks of 4096 are summed in double, the running total carried in long double.
void phase(std::span<const double> y, double tau0, PhaseBuffer& x) {
  long double total = 0.0L;
  for (std::size_t a = 0; a < y.size(); a += 4096) {
    double block = 0.0;
    for (std::size_t i = a; i < std::min(y.size(), a + 4096); ++i) block += y[i];
    total += block;
  }
  const double mean = static_cast<double>(total / static_cast<long double>(y.size()));
  long double acc = 0.0L;
  x.data()[0] = 0.0;
  for (std::size_t a = 0; a < y.size(); a += 4096) {
    const std::size_t b = std::min(y.size(), a + 4096);
    double local = 0.0;
    const double base = static_cast<double>(acc);
    for (std::size_t i = a; i < b; ++i) {
      local += y[i] - mean;
      x.data()[i + 1] = (base + local) * tau0;
    }
    acc += local;
  }
}

// Sums f(i) for i in [0, n): blocks of 4096 terms summed in double across 8 lanes (a loop the
// compiler vectorises), the block sums in long double, the blocks split over two threads in a
// fixed way: the result does not depend on the machine's thread count.
template <class F>
long double split_sum(std::size_t n, F&& f) {
  constexpr std::size_t kBlockTerms = 4096;
  auto range = [&](std::size_t a, std::size_t b) {
    long double total = 0.0L;
    for (std::size_t start = a; start < b; start += kBlockTerms) {
      const std::size_t end = std::min(b, start + kBlockTerms);
      double lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      std::size_t i = start;
      for (; i + 8 <= end; i += 8) {
        for (std::size_t l = 0; l < 8; ++l) lane[l] += f(i + l);
      }
      double tail = 0.0;
      for (; i < end; ++i) tail += f(i);
      total += ((lane[0] + lane[1]) + (lane[2] + lane[3])) +
               ((lane[4] + lane[5]) + (lane[6] + lane[7])) + tail;
    }
    return total;
  };
  if (n < 400000) return range(0, n);
  const std::size_t half = (n / 2 / kBlockTerms) * kBlockTerms;
  long double second = 0.0L;
  std::thread t([&] { second = range(half, n); });
  const long double first = range(0, half);
  t.join();
  return first + second;
}

void confidence(AllanPoint& p) {
  if (!(p.edf > 0.0) || !(p.deviation > 0.0)) return;
  // 68.3 % two-sided: sigma^2 edf / chi2(0.8415) .. sigma^2 edf / chi2(0.1585).
  const boost::math::chi_squared_distribution<double> chi2(p.edf);
  const double var = p.deviation * p.deviation;
  p.ci_low = std::sqrt(var * p.edf / boost::math::quantile(chi2, 0.84135));
  p.ci_high = std::sqrt(var * p.edf / boost::math::quantile(chi2, 0.15865));
}

}  // namespace

std::vector<std::size_t> allan_factors(const std::string& spacing, std::size_t n, AllanKind kind) {
  // The largest factor each kind allows: oadev and totdev need N >= 2m + 1 (of rate samples),
  // mdev N >= 3m.
  const std::size_t max_m = kind == AllanKind::mdev ? n / 3 : (n - 1) / 2;
  std::vector<std::size_t> out;
  if (spacing == "octave") {
    for (std::size_t m = 1; m <= max_m; m *= 2) out.push_back(m);
  } else if (spacing == "decade") {
    for (std::size_t d = 1; d <= max_m; d *= 10) {
      for (std::size_t k : {1, 2, 5}) {
        if (k * d <= max_m) out.push_back(k * d);
      }
    }
  } else if (spacing == "all") {
    for (std::size_t m = 1; m <= max_m; ++m) out.push_back(m);
  } else {
    throw Error("tau spacing must be octave, decade, all or a list, got '" + spacing + "'");
  }
  return out;
}

void AllanOptions::validate() const {
  if (noise_alpha && (*noise_alpha < -2 || *noise_alpha > 2)) {
    throw Error(
        "noise alpha must be an integer in [-2, 2] (2 white phase ... -2 random-walk "
        "rate), got " +
        std::to_string(*noise_alpha));
  }
}

std::vector<AllanPoint> allan_deviation(std::span<const double> y, double rate_hz, AllanKind kind,
                                        std::span<const std::size_t> factors,
                                        const AllanOptions& options) {
  options.validate();
  check::positive(rate_hz, "rate_hz");
  if (y.size() < 3)
    throw Error("an Allan deviation needs at least 3 samples, got " + std::to_string(y.size()));
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) {
      throw Error("sample " + std::to_string(i + 1) +
                  " is not a finite number: the record has a gap or NaN");
    }
  }
  const double tau0 = 1.0 / rate_hz;
  PhaseBuffer x(y.size() + 1);
  phase(y, tau0, x);
  const std::size_t nx = x.size();
  std::unique_ptr<PhaseBuffer> second_diff;  // mdev: reused for every tau
  std::unique_ptr<PhaseBuffer> extended;     // totdev: the reflected phase, built once
  std::size_t ext_margin = 0;
  std::vector<AllanPoint> out;
  for (std::size_t m : factors) {
    const std::size_t max_m = kind == AllanKind::mdev ? y.size() / 3 : (y.size() - 1) / 2;
    if (m < 1 || m > max_m) {
      throw Error("tau = " + format_number(static_cast<double>(m) * tau0) +
                  " s is longer than the record allows for this deviation: at most " +
                  format_number(static_cast<double>(max_m) * tau0) + " s (" +
                  std::to_string(y.size()) + " samples at " + format_number(rate_hz) + " Hz)");
    }
    AllanPoint p;
    p.m = m;
    p.tau_s = static_cast<double>(m) * tau0;
    const double tau = p.tau_s;
    if (kind == AllanKind::oadev) {
      // SP 1065 eq. (11): sigma^2 = sum (x_{i+2m} - 2x_{i+m} + x_i)^2 / (2 tau^2 (N_x - 2m)).
      p.n = nx - 2 * m;
      const double* xp = x.data();
      const long double s = split_sum(p.n, [xp, m](std::size_t i) {
        const double d = xp[i + 2 * m] - 2.0 * xp[i + m] + xp[i];
        return d * d;
      });
      p.deviation =
          static_cast<double>(std::sqrt(s / (2.0L * tau * tau * static_cast<long double>(p.n))));
    } else if (kind == AllanKind::mdev) {
      // SP 1065 eq. (14): Mod sigma^2 = sum_j [sum_{i=j}^{j+m-1} (x_{i+2m} - 2x_{i+m} + x_i)]^2
      // / (2 m^2 tau^2 (N_x - 3m + 1)). The second differences go into one reused buffer; the
      // inner sums run as a sliding window, each of two halves started afresh.
      p.n = nx - 3 * m + 1;
      const std::size_t nd = nx - 2 * m;
      if (!second_diff) second_diff = std::make_unique<PhaseBuffer>(nx);
      double* d = second_diff->data();
      const double* xp = x.data();
      for (std::size_t i = 0; i < nd; ++i) d[i] = xp[i + 2 * m] - 2.0 * xp[i + m] + xp[i];
      auto windows = [d, m](std::size_t j0, std::size_t j1) {
        double window = 0.0;
        for (std::size_t i = j0; i < j0 + m; ++i) window += d[i];
        long double s = 0.0L;
        double block = window * window;
        for (std::size_t j = j0 + 1; j < j1; ++j) {
          window += d[j + m - 1] - d[j - 1];
          block += window * window;
          if (((j - j0) & 4095) == 0) {
            s += block;
            block = 0.0;
          }
        }
        return s + block;
      };
      long double s = 0.0L;
      if (p.n < 400000) {
        s = windows(0, p.n);
      } else {
        const std::size_t half = p.n / 2;
        long double second = 0.0L;
        std::thread t([&] { second = windows(half, p.n); });
        s = windows(0, half);
        t.join();
        s += second;
      }
      const long double mm = static_cast<long double>(m);
      p.deviation = static_cast<double>(
          std::sqrt(s / (2.0L * mm * mm * tau * tau * static_cast<long double>(p.n))));
    } else {
      // SP 1065 eq. (25): total variance over the phase extended by reflection at both ends,
      // x*_{1-j} = 2x_1 - x_{1+j}, x*_{N+j} = 2x_N - x_{N-j};
      // sigma^2 = sum_{i=2}^{N-1} (x*_{i-m} - 2x*_i + x*_{i+m})^2 / (2 tau^2 (N_x - 2)).
      // The extension by the largest m is built once; each tau is then the ADEV loop on it.
      if (!extended) {
        std::size_t largest = 0;
        for (std::size_t f : factors) largest = std::max(largest, f);
        ext_margin = largest;
        extended = std::make_unique<PhaseBuffer>(nx + 2 * largest);
        double* e = extended->data();
        const auto last = static_cast<std::ptrdiff_t>(nx) - 1;
        for (std::ptrdiff_t k = -static_cast<std::ptrdiff_t>(largest);
             k <= last + static_cast<std::ptrdiff_t>(largest); ++k) {
          double v;
          if (k < 0) {
            v = 2.0 * x[0] - x[static_cast<std::size_t>(-k)];
          } else if (k > last) {
            v = 2.0 * x[nx - 1] - x[static_cast<std::size_t>(2 * last - k)];
          } else {
            v = x[static_cast<std::size_t>(k)];
          }
          e[k + static_cast<std::ptrdiff_t>(largest)] = v;
        }
      }
      p.n = nx - 2;
      // x*_i for i = 1 .. N_x - 2 (0-based), at offset ext_margin in the extended buffer.
      const double* e = extended->data() + ext_margin + 1;
      const long double s = split_sum(p.n, [e, m](std::size_t j) {
        const double dd = e[j - m] - 2.0 * e[j] + e[j + m];
        return dd * dd;
      });
      p.deviation =
          static_cast<double>(std::sqrt(s / (2.0L * tau * tau * static_cast<long double>(p.n))));
    }
    // The noise type at this tau, then the EDF of the estimate for it.
    if (options.noise_alpha) {
      p.noise_alpha = *options.noise_alpha;
      p.noise_source = "given";
    } else if (const auto id = identify_noise_alpha({x.data(), nx}, m)) {
      // Noise reddens with tau (quantisation and white noise at short tau, random walks at
      // long): a type whiter than at the shorter tau is a misreading of few averages, and
      // would give too narrow an interval, so the shorter tau's type bounds it.
      p.noise_alpha = *id;
      p.noise_source = "identified";
      if (!out.empty() && *id > out.back().noise_alpha) {
        p.noise_alpha = out.back().noise_alpha;
        p.noise_source = "bounded";
      }
    } else if (!out.empty()) {
      p.noise_alpha = out.back().noise_alpha;
      p.noise_source = "neighbour";
    } else {
      p.noise_alpha = 0;
      p.noise_source = "assumed";
    }
    p.edf = kind == AllanKind::totdev
                ? totdev_edf(p.noise_alpha, m, y.size())
                : greenhall_edf(p.noise_alpha, m, nx, kind == AllanKind::mdev);
    confidence(p);
    out.push_back(p);
  }
  return out;
}

std::vector<NoiseTerm> noise_terms(const std::vector<AllanPoint>& all) {
  // Only points known to about +-20 % (EDF >= 10) are read: at the longest tau a single noisy
  // point would otherwise pass for a minimum or a slope.
  std::vector<AllanPoint> a;
  for (const auto& p : all) {
    if (p.edf >= 10.0) a.push_back(p);
  }
  if (a.size() < 3) return {};
  auto slope = [&](std::size_t i) {
    const std::size_t lo = i == 0 ? 0 : i - 1;
    const std::size_t hi = i + 1 < a.size() ? i + 1 : i;
    return std::log(a[hi].deviation / a[lo].deviation) / std::log(a[hi].tau_s / a[lo].tau_s);
  };
  auto u_of = [](const AllanPoint& p) {
    return p.ci_low && p.ci_high ? 0.5 * (*p.ci_high - *p.ci_low) : 0.0;
  };
  // Each term is read at one point of its own slope; the other terms' share of the variance
  // there is then taken out by the sum model sigma^2(tau) = N^2 / tau + (0.664 B)^2 + K^2 tau / 3
  // ([IEEE952] annex C: the noises add as variances), iterated to a fixed point. The stated
  // uncertainty is the reading point's interval carried through that expression (the
  // subtracted terms' own uncertainty, second order there, is left out).
  constexpr double kFloor = 0.664;
  struct Reading {
    std::optional<std::size_t> at;
    double value = 0.0;
  };
  Reading vrw, bi, arw;
  // Velocity random walk: sigma(tau) = N / sqrt(tau), at the first point of -1/2 slope from
  // m = 8 on: at the shortest tau a sampled flicker or random walk is not yet its continuous
  // self, and the sum model would take out too little of it.
  for (std::size_t i = 0; i < a.size() && !vrw.at; ++i) {
    if (a[i].m >= 8 && std::abs(slope(i) + 0.5) < 0.1) vrw.at = i;
  }
  // Bias instability: the minimum where the curve is flat on both sides (one-sided slopes),
  // not merely the bottom of a V.
  std::size_t best = 0;
  for (std::size_t i = 1; i < a.size(); ++i) {
    if (a[i].deviation < a[best].deviation) best = i;
  }
  auto one_sided = [&](std::size_t i, std::size_t j) {
    return std::log(a[j].deviation / a[i].deviation) / std::log(a[j].tau_s / a[i].tau_s);
  };
  if (best > 0 && best + 1 < a.size() && std::abs(one_sided(best - 1, best)) < 0.25 &&
      std::abs(one_sided(best, best + 1)) < 0.25) {
    bi.at = best;
  }
  // Acceleration random walk: sigma(tau) = K sqrt(tau / 3), at the last point of +1/2 slope.
  for (std::size_t i = a.size(); i-- > 0 && !arw.at;) {
    if (std::abs(slope(i) - 0.5) < 0.1) arw.at = i;
  }
  auto var = [&](const Reading& r) { return a[*r.at].deviation * a[*r.at].deviation; };
  auto tau = [&](const Reading& r) { return a[*r.at].tau_s; };
  const double c2 = kFloor * kFloor;
  double n2 = vrw.at ? var(vrw) * tau(vrw) : 0.0;
  double b2 = bi.at ? var(bi) / c2 : 0.0;
  double k2 = arw.at ? 3.0 * var(arw) / tau(arw) : 0.0;
  for (int iteration = 0; iteration < 50; ++iteration) {
    if (vrw.at) n2 = std::max(0.0, tau(vrw) * (var(vrw) - c2 * b2 - k2 * tau(vrw) / 3.0));
    if (bi.at) b2 = std::max(0.0, (var(bi) - n2 / tau(bi) - k2 * tau(bi) / 3.0) / c2);
    if (arw.at) k2 = std::max(0.0, 3.0 * (var(arw) - n2 / tau(arw) - c2 * b2) / tau(arw));
  }
  std::vector<NoiseTerm> terms;
  auto add = [&](const Reading& r, const char* name, double value2, double dvalue2_dvar,
                 const char* unit) {
    if (!r.at || !(value2 > 0.0)) return;  // nothing left once the other terms are taken out
    const AllanPoint& p = a[*r.at];
    const double value = std::sqrt(value2);
    // d value / d sigma = (d value^2 / d var) sigma / value.
    const double u = u_of(p) * dvalue2_dvar * p.deviation / value;
    terms.push_back({name, value, u, unit, p.tau_s, slope(*r.at)});
  };
  if (vrw.at) add(vrw, "velocity_random_walk", n2, tau(vrw), "(record unit) / sqrt(Hz)");
  if (bi.at) add(bi, "bias_instability", b2, 1.0 / c2, "(record unit)");
  if (arw.at) add(arw, "acceleration_random_walk", k2, 3.0 / tau(arw), "(record unit) sqrt(Hz)");
  return terms;
}

}  // namespace accelcal::stats
