#include "accelcal/uncertainty/monte_carlo.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <thread>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "accelcal/core/check.hpp"
#include "accelcal/uncertainty/coverage.hpp"
#include "batch_eval.hpp"
#include "mc_internal.hpp"
#include "sampler.hpp"

namespace accelcal::uncertainty {

namespace {

using detail::HugeArray;
using detail::intervals_of;
using detail::kBlock;
using detail::parallel_for;

constexpr std::size_t kPlotBins = 64;
constexpr std::size_t kFinePerPlot = detail::kFineBins / kPlotBins;
static_assert(kFinePerPlot * kPlotBins == detail::kFineBins && std::has_single_bit(kFinePerPlot));

unsigned thread_count(unsigned requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : hw;
}

// One thread's tools: evaluators and input arrays.
struct Worker {
  Worker(const std::vector<Expression>* expressions, const ModelFunction* f, std::size_t n_inputs)
      : function(f), x_storage(n_inputs * InputSampler::kChunk), xt(n_inputs) {
    if (expressions != nullptr) {
      for (const auto& e : *expressions) evaluators.emplace_back(e);
    }
    for (std::size_t i = 0; i < n_inputs; ++i) {
      x.push_back(x_storage.data() + i * InputSampler::kChunk);
    }
  }
  std::vector<BatchEvaluator> evaluators;
  const ModelFunction* function;  ///< instead of evaluators: a C++ model, one trial at a time
  std::vector<double> x_storage;
  std::vector<double*> x;
  std::vector<double> xt;
  std::vector<double> scratch;
};

// Generates trials [first, first + count) of stream `stream` into out[k] + offset.
void generate_block(const InputSampler& sampler, Worker& w, std::uint64_t seed,
                    std::uint64_t stream, std::uint64_t count, const std::vector<double*>& out,
                    std::uint64_t offset) {
  TrialStreams streams(seed, stream);
  for (std::uint64_t t = 0; t < count; t += InputSampler::kChunk) {
    const std::size_t n =
        static_cast<std::size_t>(std::min<std::uint64_t>(InputSampler::kChunk, count - t));
    sampler.sample(streams, w.x, n, w.scratch);
    if (w.function != nullptr) {
      for (std::size_t j = 0; j < n; ++j) {
        for (std::size_t i = 0; i < w.x.size(); ++i) w.xt[i] = w.x[i][j];
        const std::vector<double> y = (*w.function)(std::span<const double>(w.xt));
        for (std::size_t k = 0; k < out.size(); ++k) out[k][offset + t + j] = y[k];
      }
      continue;
    }
    const std::span<const double* const> inputs(w.x.data(), w.x.size());
    for (std::size_t k = 0; k < out.size(); ++k) {
      w.evaluators[k].evaluate(inputs, out[k] + offset + t, n);
    }
  }
}

// The first pass over one segment of kBlock values: their sum, smallest, largest, and how many
// are not finite. Made while a block is generated (its values still in cache) or by a pass.
struct SegmentSums {
  double sum = 0.0;
  double lo = 0.0;
  double hi = 0.0;
  std::uint64_t non_finite = 0;
};

SegmentSums segment_sums(const double* y, std::size_t n) {
  SegmentSums s{0.0, y[0], y[0], 0};
  for (std::size_t i = 0; i < n; ++i) {
    s.sum += y[i];
    s.lo = std::min(s.lo, y[i]);
    s.hi = std::max(s.hi, y[i]);
    s.non_finite += std::isfinite(y[i]) ? 0 : 1;
  }
  return s;
}

std::uint64_t segments_of(std::size_t m) {
  return (m + kBlock - 1) / kBlock;
}

std::vector<SegmentSums> segment_sums_of(std::span<const double> y, unsigned threads) {
  std::vector<SegmentSums> out(segments_of(y.size()));
  parallel_for(out.size(), threads, [&](std::uint64_t s, unsigned) {
    const std::size_t a = s * kBlock;
    out[s] = segment_sums(y.data() + a, std::min<std::size_t>(y.size(), a + kBlock) - a);
  });
  return out;
}

struct Moments {
  double mean = 0.0;
  double sd = 0.0;
  double lo = 0.0;
  double hi = 0.0;
  std::uint64_t non_finite = 0;
};

// Everything one output's values give besides the intervals: the moments, the plot's histogram
// and the fine histogram the intervals' tails are found with (when `histograms`).
struct Summary {
  Moments moments;
  Histogram plot;
  std::vector<std::uint32_t> fine;  ///< empty: too few values for it, or all values equal
};

// Mean and standard deviation from the segments' sums and one more pass over fixed segments for
// the squared deviations and both histograms, summed in segment order, so that nothing depends
// on the number of threads.
Summary summarise(std::span<const double> y, std::span<const SegmentSums> seg, unsigned threads,
                  bool histograms) {
  Summary out;
  Moments& m = out.moments;
  for (const SegmentSums& s : seg) {
    m.mean += s.sum;
    m.non_finite += s.non_finite;
  }
  if (m.non_finite > 0) return out;
  m.mean /= static_cast<double>(y.size());
  m.lo = seg[0].lo;
  m.hi = seg[0].hi;
  for (const SegmentSums& s : seg) {
    m.lo = std::min(m.lo, s.lo);
    m.hi = std::max(m.hi, s.hi);
  }
  const bool spread = m.hi > m.lo;
  const bool fine = histograms && spread && y.size() >= detail::kMinFineValues;
  const double plot_scale = spread ? static_cast<double>(kPlotBins) / (m.hi - m.lo) : 0.0;
  const double fine_scale = spread ? static_cast<double>(detail::kFineBins) / (m.hi - m.lo) : 0.0;
  // The plot's bins are the fine histogram's, kFinePerPlot at a time: the two scales differ by
  // that power of two exactly, so (y - lo) times the fine scale is exactly kFinePerPlot times
  // (y - lo) times the plot's, and a value's plot bin is its fine bin over kFinePerPlot (the last
  // bins' clamps agree too). Counted once, not twice. Not where a scale overflowed.
  const bool plot_from_fine = fine && fine_scale == plot_scale * kFinePerPlot;
  std::vector<double> sq(seg.size());
  std::vector<std::vector<std::uint64_t>> plot(histograms ? threads : 0,
                                               std::vector<std::uint64_t>(kPlotBins, 0));
  std::vector<std::vector<std::uint32_t>> fine_of(fine ? threads : 0,
                                                  std::vector<std::uint32_t>(detail::kFineBins, 0));
  parallel_for(seg.size(), threads, [&](std::uint64_t s, unsigned id) {
    const std::size_t a = s * kBlock;
    const std::size_t b = std::min<std::size_t>(y.size(), a + kBlock);
    double acc = 0.0;
    for (std::size_t i = a; i < b; ++i) acc += (y[i] - m.mean) * (y[i] - m.mean);
    sq[s] = acc;
    if (histograms && spread && !plot_from_fine) {
      std::uint64_t* counts = plot[id].data();
      for (std::size_t i = a; i < b; ++i) {
        const double bin = (y[i] - m.lo) * plot_scale;
        counts[bin >= kPlotBins - 1 ? kPlotBins - 1 : static_cast<std::size_t>(bin)]++;
      }
    }
    if (fine) {
      std::uint32_t* counts = fine_of[id].data();
      for (std::size_t i = a; i < b; ++i) counts[detail::fine_bin(y[i], m.lo, fine_scale)]++;
    }
  });
  double ss = 0.0;
  for (double v : sq) ss += v;
  // [JCGM101] eq. (13): u^2(y) = sum (y_r - y)^2 / (M - 1).
  m.sd = y.size() > 1 ? std::sqrt(ss / static_cast<double>(y.size() - 1)) : 0.0;
  if (histograms) {
    // kPlotBins equal bins from the smallest to the largest value.
    out.plot.low = m.lo;
    out.plot.high = m.hi;
    out.plot.counts.assign(kPlotBins, 0);
    if (!spread) out.plot.counts[0] = y.size();
    for (const auto& c : plot) {
      for (std::size_t b = 0; b < kPlotBins && spread; ++b) out.plot.counts[b] += c[b];
    }
  }
  if (fine) {  // at most 2e9 trials: a bin's count fits
    for (std::size_t t = 1; t < fine_of.size(); ++t) {
      for (std::size_t b = 0; b < detail::kFineBins; ++b) fine_of[0][b] += fine_of[t][b];
    }
    if (plot_from_fine) {
      for (std::size_t b = 0; b < detail::kFineBins; ++b) {
        out.plot.counts[b / kFinePerPlot] += fine_of[0][b];
      }
    }
    out.fine = std::move(fine_of[0]);
  }
  return out;
}

Moments moments(std::span<const double> y, unsigned threads) {
  return summarise(y, segment_sums_of(y, threads), threads, false).moments;
}

// Correlation coefficients of the outputs' values, the cross sums over fixed segments.
Eigen::MatrixXd output_correlation(const std::vector<double*>& values, std::uint64_t m,
                                   const std::vector<MonteCarloOutput>& outputs, unsigned threads) {
  const auto n_out = static_cast<Eigen::Index>(values.size());
  Eigen::MatrixXd r = Eigen::MatrixXd::Identity(n_out, n_out);
  std::vector<double> part(segments_of(m));
  for (Eigen::Index a = 0; a < n_out; ++a) {
    for (Eigen::Index b = a + 1; b < n_out; ++b) {
      const double* ya = values[static_cast<std::size_t>(a)];
      const double* yb = values[static_cast<std::size_t>(b)];
      const double ma = outputs[static_cast<std::size_t>(a)].mean;
      const double mb = outputs[static_cast<std::size_t>(b)].mean;
      parallel_for(part.size(), threads, [&](std::uint64_t s, unsigned) {
        const std::uint64_t t0 = s * kBlock;
        const std::uint64_t t1 = std::min<std::uint64_t>(m, t0 + kBlock);
        double acc = 0.0;
        for (std::uint64_t t = t0; t < t1; ++t) acc += (ya[t] - ma) * (yb[t] - mb);
        part[s] = acc;
      });
      double sum = 0.0;
      for (double v : part) sum += v;
      const double den = outputs[static_cast<std::size_t>(a)].std_uncertainty *
                         outputs[static_cast<std::size_t>(b)].std_uncertainty *
                         static_cast<double>(m - 1);
      r(a, b) = r(b, a) = den > 0.0 ? sum / den : 0.0;
    }
  }
  return r;
}

}  // namespace

void MonteCarloOptions::validate() const {
  if (!(coverage_probability > 0.0 && coverage_probability < 1.0)) {
    throw Error("Monte Carlo coverage probability must lie strictly between 0 and 1, got " +
                format_number(coverage_probability));
  }
  if (!adaptive && trials < 2) throw Error("Monte Carlo needs at least 2 trials");
  if (adaptive && (digits < 1 || digits > 6)) {
    throw Error("--digits must be 1 to 6, got " + std::to_string(digits));
  }
  if (trials > 2'000'000'000ULL || max_trials > 2'000'000'000ULL) {
    throw Error("at most 2e9 Monte Carlo trials");
  }
}

// [JCGM101] 7.9.2: u(y) = c x 10^l with c an n_dig-digit integer; delta = 10^l / 2.
double numerical_tolerance(double u, int digits) {
  if (!(u > 0.0)) return 0.0;
  const int l = static_cast<int>(std::floor(std::log10(u))) - (digits - 1);
  return 0.5 * std::pow(10.0, l);
}

namespace {

MonteCarloResult run_impl(const std::vector<Input>& inputs,
                          const std::vector<Correlation>& correlations,
                          const std::vector<Expression>* expressions, const ModelFunction* function,
                          const std::vector<std::string>& names,
                          const std::vector<std::string>& units, const MonteCarloOptions& options,
                          const PropagationResult* guf) {
  options.validate();
  const InputSampler sampler(inputs, correlation_matrix(inputs, correlations));
  const std::size_t n_out = expressions != nullptr ? expressions->size() : function->outputs();
  if (names.size() != n_out || units.size() != n_out) {
    throw Error("run_monte_carlo: names and units must be given for every output");
  }
  const unsigned threads = thread_count(options.threads);
  MonteCarloResult result;
  result.seed = options.seed;
  result.threads = threads;
  result.coverage_probability = options.coverage_probability;
  result.adaptive = options.adaptive;

  std::vector<std::unique_ptr<Worker>> workers;
  for (unsigned t = 0; t < threads; ++t) {
    workers.push_back(std::make_unique<Worker>(expressions, function, sampler.inputs()));
  }
  const double p = options.coverage_probability;

  // [JCGM101] 7.9.4: adaptive batches of M = max(ceil(100 / (1 - p)), 10^4) trials, each its
  // own stream, at most max_trials of them in all.
  const std::uint64_t batch =
      std::max<std::uint64_t>(10000, static_cast<std::uint64_t>(std::ceil(100.0 / (1.0 - p))));
  const std::uint64_t max_batches = std::max<std::uint64_t>(2, options.max_trials / batch);
  std::vector<detail::HugeArray<double>> values;
  for (std::size_t k = 0; k < n_out; ++k) {
    values.emplace_back(options.adaptive ? max_batches * batch : options.trials);
  }
  std::vector<double*> out;  // values[k].data()
  for (auto& v : values) out.push_back(v.data());
  std::vector<std::vector<SegmentSums>> sums(n_out);  // fixed M: made as the blocks are
  if (!options.adaptive) {
    const std::uint64_t m = options.trials;
    const std::uint64_t blocks = segments_of(m);
    for (auto& s : sums) s.resize(blocks);
    std::atomic<std::uint64_t> done{0};
    parallel_for(blocks, threads, [&](std::uint64_t b, unsigned id) {
      const std::uint64_t count = std::min(kBlock, m - b * kBlock);
      generate_block(sampler, *workers[id], options.seed, b, count, out, b * kBlock);
      for (std::size_t k = 0; k < n_out; ++k) sums[k][b] = segment_sums(out[k] + b * kBlock, count);
      const std::uint64_t d = ++done;
      if (options.progress && id == 0)
        options.progress(static_cast<double>(d) / static_cast<double>(blocks));
    });
    result.trials = m;
    result.batches = 1;
    result.batch_trials = m;
  } else {
    // [JCGM101] 7.9.4: after every batch h >= 2, stop when twice the standard deviations of the
    // batch results (y, u(y), y_low, y_high) are all within delta. Batches are made `threads` at
    // a time; the stopping test runs batch by batch, so the result does not depend on the
    // thread count.
    result.batch_trials = batch;
    struct BatchStats {
      double y, u, low, high;
    };
    std::vector<std::vector<BatchStats>> stats(n_out);
    std::uint64_t made = 0;
    std::uint64_t h = 0;
    bool stop = false;
    while (!stop) {
      const std::uint64_t group = std::min<std::uint64_t>(threads, max_batches - made);
      parallel_for(group, threads, [&](std::uint64_t g, unsigned id) {
        generate_block(sampler, *workers[id], options.seed, made + g, batch, out,
                       (made + g) * batch);
      });
      made += group;
      while (h < made && !stop) {
        ++h;
        bool all_ok = h >= 2;
        for (std::size_t k = 0; k < n_out; ++k) {
          std::span<const double> yb(out[k] + (h - 1) * batch, batch);
          const Moments mb = moments(yb, 1);
          if (mb.non_finite > 0) {
            all_ok = true;  // stop: reported below
            continue;
          }
          const auto iv = intervals_of(yb, p, mb.lo, mb.hi, 1);
          stats[k].push_back({mb.mean, mb.sd, iv.symmetric.low, iv.symmetric.high});
          if (h < 2) continue;
          // 7.9.4 d): standard deviations of the averages of the h batch results.
          auto sd_of_average = [&](auto field) {
            double mean = 0.0;
            for (const auto& s : stats[k]) mean += field(s);
            mean /= static_cast<double>(h);
            double ss = 0.0;
            for (const auto& s : stats[k]) ss += (field(s) - mean) * (field(s) - mean);
            return std::sqrt(ss / (static_cast<double>(h) * static_cast<double>(h - 1)));
          };
          // 7.9.4 f): delta from u(y) of all h M values, pooled from the batches' means and
          // standard deviations (equal batch sizes).
          double grand = 0.0;
          for (const auto& s : stats[k]) grand += s.y;
          grand /= static_cast<double>(h);
          double m2 = 0.0;
          for (const auto& s : stats[k]) {
            m2 += static_cast<double>(batch - 1) * s.u * s.u +
                  static_cast<double>(batch) * (s.y - grand) * (s.y - grand);
          }
          const double u_all = std::sqrt(m2 / static_cast<double>(h * batch - 1));
          const double delta = numerical_tolerance(u_all, options.digits);
          const bool ok = 2 * sd_of_average([](const BatchStats& s) { return s.y; }) <= delta &&
                          2 * sd_of_average([](const BatchStats& s) { return s.u; }) <= delta &&
                          2 * sd_of_average([](const BatchStats& s) { return s.low; }) <= delta &&
                          2 * sd_of_average([](const BatchStats& s) { return s.high; }) <= delta;
          all_ok = all_ok && ok;
        }
        if (all_ok) stop = true;
        if (h == max_batches) {
          if (!all_ok) result.converged = false;
          stop = true;
        }
        if (options.progress)
          options.progress(static_cast<double>(h) / static_cast<double>(max_batches));
      }
    }
    result.trials = h * batch;
    result.batches = h;
    if (!result.converged) {
      result.warnings.push_back(fmt::format(
          "adaptive Monte Carlo stopped at the cap of {} trials before {} significant digits "
          "were stable; raise --mc-max or ask for fewer --digits",
          result.trials, options.digits));
    }
  }

  // Results per output over all trials.
  const std::uint64_t m = result.trials;
  std::vector<std::vector<std::uint32_t>> fine(n_out);
  for (std::size_t k = 0; k < n_out; ++k) {
    std::span<double> y(values[k].data(), m);
    if (sums[k].empty()) sums[k] = segment_sums_of(y, threads);
    Summary summary = summarise(y, sums[k], threads, true);
    const Moments& mo = summary.moments;
    if (mo.non_finite > 0) {
      result.usable = false;
      result.reason = fmt::format(
          "{} of {} trials gave a value of {} that is not a finite number: the model is not "
          "defined over the whole of its inputs' distributions (e.g. a square root or logarithm "
          "of a negative draw)",
          mo.non_finite, m, names[k]);
      return result;
    }
    MonteCarloOutput o;
    o.name = names[k];
    o.unit = units[k];
    o.mean = mo.mean;
    o.std_uncertainty = mo.sd;
    o.histogram = std::move(summary.plot);
    fine[k] = std::move(summary.fine);
    result.outputs.push_back(std::move(o));
  }
  result.correlation = output_correlation(out, m, result.outputs, threads);
  for (std::size_t k = 0; k < n_out; ++k) {
    auto& o = result.outputs[k];
    std::span<double> y(values[k].data(), m);
    o.intervals =
        intervals_of(y, p, o.histogram.low, o.histogram.high, threads, std::move(fine[k]));
    if (guf != nullptr && k < guf->outputs.size()) {
      // [JCGM101] 8.2: d_low = |y - U_p - y_low|, d_high = |y + U_p - y_high|, against delta of
      // n_dig digits of the GUM u(y).
      const OutputResult& g = guf->outputs[k];
      const double k_p = (g.coverage_probability && *g.coverage_probability == p)
                             ? g.coverage_factor
                             : coverage_factor(p, g.dof_eff, true);
      Validation v;
      v.digits = options.digits;
      v.delta = numerical_tolerance(g.std_uncertainty, options.digits);
      v.guf_low = g.value - k_p * g.std_uncertainty;
      v.guf_high = g.value + k_p * g.std_uncertainty;
      v.d_low = std::abs(v.guf_low - o.intervals.symmetric.low);
      v.d_high = std::abs(v.guf_high - o.intervals.symmetric.high);
      v.passed = v.d_low <= v.delta && v.d_high <= v.delta;
      v.verdict = v.passed ? fmt::format(
                                 "the GUM uncertainty framework is validated for {} to {} "
                                 "significant digits",
                                 o.name, v.digits)
                           : fmt::format(
                                 "the GUM uncertainty framework is not validated for {}: its "
                                 "interval ends differ from Monte Carlo's by more than {:.2g} {}; "
                                 "use the Monte Carlo interval",
                                 o.name, v.delta, o.unit);
      o.validation = v;
    }
  }
  if (!options.adaptive && m < static_cast<std::uint64_t>(std::ceil(1e4 / (1.0 - p)))) {
    result.warnings.push_back(fmt::format(
        "{} trials are fewer than the 1e4 / (1 - p) = {:.0f} JCGM 101 7.2.1 suggests for a "
        "coverage probability of {}",
        m, std::ceil(1e4 / (1.0 - p)), p));
  }
  return result;
}

}  // namespace

MonteCarloResult run_monte_carlo(const std::vector<Input>& inputs,
                                 const std::vector<Correlation>& correlations,
                                 const std::vector<Expression>& expressions,
                                 const std::vector<std::string>& names,
                                 const std::vector<std::string>& units,
                                 const MonteCarloOptions& options, const PropagationResult* guf) {
  return run_impl(inputs, correlations, &expressions, nullptr, names, units, options, guf);
}

MonteCarloResult run_monte_carlo(const std::vector<Input>& inputs,
                                 const std::vector<Correlation>& correlations,
                                 const ModelFunction& function,
                                 const std::vector<std::string>& names,
                                 const std::vector<std::string>& units,
                                 const MonteCarloOptions& options, const PropagationResult* guf) {
  return run_impl(inputs, correlations, nullptr, &function, names, units, options, guf);
}

}  // namespace accelcal::uncertainty
