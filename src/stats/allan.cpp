#include "accelcal/stats/allan.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <thread>

#include "accelcal/core/check.hpp"
#include "accelcal/core/huge_array.hpp"
#include "accelcal/stats/allan_edf.hpp"
#include "allan_sums.hpp"

namespace accelcal::stats {

namespace {

using detail::fused_second_difference_sums;
using detail::PhaseSamples;
using detail::SecondDifferenceSeries;

using PhaseBuffer = HugeArray<double>;

// Runs f(0, h) and f(h, n) for h = n / 2, the second on another thread for long records. The
// split point does not depend on the machine, so neither do the results.
template <class F>
void in_two_halves(std::size_t n, F&& f) {
  const std::size_t h = n / 2;
  if (n < 400000) {
    f(std::size_t{0}, h);
    f(h, n);
    return;
  }
  std::thread worker([&] { f(h, n); });
  f(std::size_t{0}, h);
  worker.join();
}

// Sum of y[a, b): blocks of 4096 in double, the blocks in long double.
long double block_sum(std::span<const double> y, std::size_t a, std::size_t b, double shift) {
  long double total = 0.0L;
  for (std::size_t start = a; start < b; start += 4096) {
    double block = 0.0;
    for (std::size_t i = start; i < std::min(b, start + 4096); ++i) block += y[i] - shift;
    total += block;
  }
  return total;
}

// x_{i+1} = out[i] for i in [a0, b0): (base + local) tau0, local the running sum of y - mean
// within each block of 4096 from a0 and base the total before the block (from acc, the total
// before a0). The running sum of one block is a chain of dependent adds, bound by their
// latency: four blocks' chains are made together, their values kept in `out`, and each then
// offset by its base in a vectorised sweep while the four are in cache. The same operations in
// the same order as one block after another, so the same bits. y[i] and out[i] may be one place
// (in_place): each is read before it is written.
void running_phase(std::span<const double> y, double mean, double tau0, long double acc,
                   std::size_t a0, std::size_t b0, double* out) {
  constexpr std::size_t kBlock = 4096;
  constexpr std::size_t kChains = 4;
  std::size_t a = a0;
  for (; a + kChains * kBlock <= b0; a += kChains * kBlock) {
    double local[kChains] = {};
    for (std::size_t i = a; i < a + kBlock; ++i) {
      for (std::size_t c = 0; c < kChains; ++c) {
        local[c] += y[i + c * kBlock] - mean;
        out[i + c * kBlock] = local[c];
      }
    }
    for (std::size_t c = 0; c < kChains; ++c) {
      const double base = static_cast<double>(acc);
      double* o = out + a + c * kBlock;
      for (std::size_t i = 0; i < kBlock; ++i) o[i] = (base + o[i]) * tau0;
      acc += local[c];
    }
  }
  for (; a < b0; a += kBlock) {
    const std::size_t b = std::min(b0, a + kBlock);
    double local = 0.0;
    const double base = static_cast<double>(acc);
    for (std::size_t i = a; i < b; ++i) {
      local += y[i] - mean;
      out[i] = (base + local) * tau0;
    }
    acc += local;
  }
}

// Phase x_0 = 0, x_k = tau0 sum_{i<k} (y_i - mean): the SP 1065 §5.2 form of rate data, centred
// so that the sums keep their digits over long records (the deviations do not see a constant).
// Blocks of 4096 are summed in double, the running total carried in long double; the two halves
// of the record are done at once, the second starting from the first's exact sum. Throws for a
// sample that is not finite (a non-finite total is how one shows).
void phase(std::span<const double> y, double tau0, PhaseBuffer& x) {
  long double half_sum[2] = {0.0L, 0.0L};
  in_two_halves(y.size(), [&](std::size_t a, std::size_t b) {
    half_sum[a == 0 ? 0 : 1] = block_sum(y, a, b, 0.0);
  });
  if (!std::isfinite(static_cast<double>(half_sum[0] + half_sum[1]))) {
    for (std::size_t i = 0; i < y.size(); ++i) {
      if (!std::isfinite(y[i])) {
        throw Error("sample " + std::to_string(i + 1) +
                    " is not a finite number: the record has a gap or NaN");
      }
    }
    throw Error("the samples are too large: their sum overflows double precision");
  }
  const double mean =
      static_cast<double>((half_sum[0] + half_sum[1]) / static_cast<long double>(y.size()));
  const std::size_t h = y.size() / 2;
  const long double second_base = half_sum[0] - static_cast<long double>(mean) * h;
  x.data()[0] = 0.0;
  in_two_halves(y.size(), [&](std::size_t a0, std::size_t b0) {
    running_phase(y, mean, tau0, a0 == 0 ? 0.0L : second_base, a0, b0, x.data() + 1);
  });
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
  if (n < 3) {
    throw Error("an Allan deviation needs at least 3 samples, got " + std::to_string(n));
  }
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

namespace {

void check_samples(std::size_t n, double rate_hz) {
  check::positive(rate_hz, "rate_hz");
  if (n < 3) throw Error("an Allan deviation needs at least 3 samples, got " + std::to_string(n));
}

// Throws for a factor the record of n samples cannot give `kind` at; returns the largest.
std::size_t check_factors(std::size_t n, double rate_hz, AllanKind kind,
                          std::span<const std::size_t> factors) {
  const double tau0 = 1.0 / rate_hz;
  const std::size_t max_m = kind == AllanKind::mdev ? n / 3 : (n - 1) / 2;
  std::size_t largest = 0;
  for (std::size_t m : factors) {
    if (m < 1 || m > max_m) {
      throw Error("tau = " + format_number(static_cast<double>(m) * tau0) +
                  " s is longer than the record allows for this deviation: at most " +
                  format_number(static_cast<double>(max_m) * tau0) + " s (" + std::to_string(n) +
                  " samples at " + format_number(rate_hz) + " Hz)");
    }
    largest = std::max(largest, m);
  }
  return largest;
}

}  // namespace

Phase::Phase(HugeArray<double> x, double rate_hz) : x_(std::move(x)), rate_hz_(rate_hz) {}

Phase::Phase(std::span<const double> samples, double rate_hz)
    : x_(samples.size() + 1), rate_hz_(rate_hz) {
  check_samples(samples.size(), rate_hz);
  phase(samples, 1.0 / rate_hz, x_);
}

Phase Phase::in_place(HugeArray<double> buffer, double rate_hz) {
  const std::size_t n = buffer.size() == 0 ? 0 : buffer.size() - 1;
  check_samples(n, rate_hz);
  // Sample i is read before phase value i + 1 is written over it (src/stats/allan.cpp, phase).
  phase(std::span<const double>(buffer.data() + 1, n), 1.0 / rate_hz, buffer);
  return Phase(std::move(buffer), rate_hz);
}

std::vector<AllanPoint> allan_deviation(std::span<const double> y, double rate_hz, AllanKind kind,
                                        std::span<const std::size_t> factors,
                                        const AllanOptions& options) {
  return allan_deviation(Phase(y, rate_hz), kind, factors, options);
}

std::vector<AllanPoint> allan_deviation(const Phase& ph, AllanKind kind,
                                        std::span<const std::size_t> factors,
                                        const AllanOptions& options) {
  options.validate();
  const std::size_t largest = check_factors(ph.samples(), ph.rate_hz(), kind, factors);
  const double tau0 = 1.0 / ph.rate_hz();
  const std::span<const double> x = ph.values();
  const std::size_t nx = x.size();

  // The sums of each deviation, one per factor.
  std::vector<long double> sums;
  std::vector<std::size_t> terms;
  std::vector<PhaseSamples> samples;  // for the noise identification, when gathered
  std::optional<HugeArray<double>> sample_storage;
  if (kind == AllanKind::oadev) {
    // SP 1065 eq. (11): sigma^2 = sum (x_{i+2m} - 2x_{i+m} + x_i)^2 / (2 tau^2 (N_x - 2m)).
    std::vector<SecondDifferenceSeries> series;
    for (std::size_t m : factors) series.push_back({x.data(), m, nx - 2 * m});
    if (!options.noise_alpha) {
      // One allocation in huge pages for all of them (some 12 MB for octave tau): a vector
      // each cost a thousand page faults more than the gathering saved.
      std::size_t total = 0;
      for (std::size_t m : factors) {
        const std::size_t count = noise_averages(nx, m);
        total += count >= 30 ? count + 1 : 0;
      }
      sample_storage.emplace(total);
      double* at = sample_storage->data();
      for (std::size_t m : factors) {
        const std::size_t count = noise_averages(nx, m);
        const std::size_t size = count >= 30 ? count + 1 : 0;
        samples.push_back({m, std::span<double>(at, size)});
        at += size;
      }
    }
    sums = fused_second_difference_sums(series, samples, x.data(), nx);
    for (const auto& t : series) terms.push_back(t.terms);
  } else if (kind == AllanKind::totdev) {
    // SP 1065 eq. (25): total variance over the phase extended by reflection at both ends,
    // x*_{1-j} = 2x_1 - x_{1+j}, x*_{N+j} = 2x_N - x_{N-j};
    // sigma^2 = sum_{i=2}^{N-1} (x*_{i-m} - 2x*_i + x*_{i+m})^2 / (2 tau^2 (N_x - 2)).
    // The extension by the largest m is built once; every tau is then the ADEV sum on it.
    PhaseBuffer extended(nx + 2 * largest);
    double* e = extended.data();
    const auto last = static_cast<std::ptrdiff_t>(nx) - 1;
    const auto margin = static_cast<std::ptrdiff_t>(largest);
    for (std::ptrdiff_t k = -margin; k <= last + margin; ++k) {
      double v;
      if (k < 0) {
        v = 2.0 * x[0] - x[static_cast<std::size_t>(-k)];
      } else if (k > last) {
        v = 2.0 * x[nx - 1] - x[static_cast<std::size_t>(2 * last - k)];
      } else {
        v = x[static_cast<std::size_t>(k)];
      }
      e[k + margin] = v;
    }
    // x*_i for i = 1 .. N_x - 2 (0-based) starts at offset margin + 1; term j reads
    // x*_{j+1-m}, x*_{j+1}, x*_{j+1+m}.
    const double* centre = e + margin + 1;
    std::vector<SecondDifferenceSeries> series;
    for (std::size_t m : factors) series.push_back({centre - m, m, nx - 2});
    sums = fused_second_difference_sums(series);
    for (const auto& t : series) terms.push_back(t.terms);
  } else {
    // SP 1065 eq. (14): Mod sigma^2 = sum_j [sum_{i=j}^{j+m-1} (x_{i+2m} - 2x_{i+m} + x_i)]^2
    // / (2 m^2 tau^2 (N_x - 3m + 1)). The second differences go into one reused buffer; the
    // inner sums run as sliding windows, each half of the range on its own thread.
    std::unique_ptr<PhaseBuffer> second_diff;  // reused for every tau
    for (std::size_t m : factors) {
      long double sum = 0.0L;
      const std::size_t nd = nx - 2 * m;
      if (!second_diff) second_diff = std::make_unique<PhaseBuffer>(nx);
      double* d = second_diff->data();
      const double* xp = x.data();
      in_two_halves(nd, [&](std::size_t a, std::size_t b) {
        for (std::size_t i = a; i < b; ++i) d[i] = xp[i + 2 * m] - 2.0 * xp[i + m] + xp[i];
      });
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
      const std::size_t n_terms = nx - 3 * m + 1;
      if (n_terms < 400000) {
        sum = windows(0, n_terms);
      } else {
        const std::size_t half = n_terms / 2;
        long double second = 0.0L;
        std::thread t([&] { second = windows(half, n_terms); });
        sum = windows(0, half);
        t.join();
        sum += second;
      }
      sums.push_back(sum);
      terms.push_back(nx - 3 * m + 1);
    }
  }

  // The noise type at each tau from the data, the taus shared between two threads (each is
  // its own strided pass over the phase).
  std::vector<std::optional<int>> identified(factors.size());
  if (!options.noise_alpha) {
    auto identify = [&](std::size_t first) {
      for (std::size_t k = first; k < factors.size(); k += 2) {
        identified[k] = samples.empty() ? identify_noise_alpha(x, factors[k])
                                        : identify_noise_alpha_at(samples[k].at);
      }
    };
    std::thread other(identify, 1);
    identify(0);
    other.join();
  }
  std::vector<AllanPoint> out;
  for (std::size_t k = 0; k < factors.size(); ++k) {
    AllanPoint p;
    p.m = factors[k];
    p.tau_s = static_cast<double>(p.m) * tau0;
    p.n = terms[k];
    const long double tau = p.tau_s;
    const long double scale = kind == AllanKind::mdev ? static_cast<long double>(p.m) : 1.0L;
    // SP 1065 eqs. (11), (14), (25): the divisor 2 (m^2 for mdev) tau^2 times the terms.
    p.deviation = static_cast<double>(
        std::sqrt(sums[k] / (2.0L * scale * scale * tau * tau * static_cast<long double>(p.n))));
    const std::size_t m = p.m;
    // The noise type at this tau, then the EDF of the estimate for it.
    if (options.noise_alpha) {
      p.noise_alpha = *options.noise_alpha;
      p.noise_source = "given";
    } else if (const auto id = identified[k]) {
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
                ? totdev_edf(p.noise_alpha, m, ph.samples())
                : greenhall_edf(p.noise_alpha, m, nx, kind == AllanKind::mdev);
    confidence(p);
    out.push_back(p);
  }
  return out;
}

std::vector<NoiseTerm> noise_terms(const std::vector<AllanPoint>& all,
                                   const std::string& record_unit) {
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
  const std::string u_rec = record_unit.empty() ? "(record unit)" : record_unit;
  auto add = [&](const Reading& r, const char* name, double value2, double dvalue2_dvar,
                 const std::string& unit) {
    if (!r.at || !(value2 > 0.0)) return;  // nothing left once the other terms are taken out
    const AllanPoint& p = a[*r.at];
    const double value = std::sqrt(value2);
    // d value / d sigma = (d value^2 / d var) sigma / value.
    const double u = u_of(p) * dvalue2_dvar * p.deviation / value;
    terms.push_back({name, value, u, unit, p.tau_s, slope(*r.at)});
  };
  if (vrw.at) add(vrw, "velocity_random_walk", n2, tau(vrw), u_rec + " / sqrt(Hz)");
  if (bi.at) add(bi, "bias_instability", b2, 1.0 / c2, u_rec);
  if (arw.at) add(arw, "acceleration_random_walk", k2, 3.0 / tau(arw), u_rec + " sqrt(Hz)");
  return terms;
}

}  // namespace accelcal::stats
