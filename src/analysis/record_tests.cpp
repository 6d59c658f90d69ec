// The record tests: a warm-up from a turn-on and the short-term bias stability.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "accelcal/analysis/static_tests.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/utc.hpp"
#include "accelcal/stats/summary.hpp"
#include "accelcal/stats/variance_test.hpp"

namespace accelcal::analysis {

namespace {

// One reading time of a record: its samples' sum and count, its stamp and integration time.
struct ReadingTime {
  double sum_V = 0.0;
  std::size_t samples = 0;
  double stamp_s = 0.0;  ///< seconds of its stamp since the epoch
  double nplc = 1.0;
};

double stamp_seconds(const std::string& time_utc) {
  const auto t = utc::parse(time_utc);
  if (!t) throw Error("a record's reading has no time: '" + time_utc + "'");
  return std::chrono::duration<double>(t->time_since_epoch()).count();
}

}  // namespace

std::vector<RecordSeries> record_series(const std::vector<RecordReading>& readings,
                                        const calibration::Sequence& sequence, double volts_per_g,
                                        const RecordClock& clock) {
  const std::vector<calibration::Step> steps = calibration::expand(sequence);
  std::map<long, ReadingTime> by_step;
  for (const RecordReading& r : readings) {
    ReadingTime& t = by_step[r.step];
    if (t.samples == 0) t.stamp_s = stamp_seconds(r.time_utc);
    t.sum_V += r.output_V;
    ++t.samples;
    t.nplc = r.nplc.value_or(1.0);
  }
  std::vector<RecordSeries> out;
  double first_stamp_s = 0.0, first_due_s = 0.0;
  for (const auto& [step, t] : by_step) {
    if (step < 0 || step >= static_cast<long>(steps.size())) continue;
    const calibration::Step& s = steps[static_cast<std::size_t>(step)];
    if (out.empty() || out.back().run != s.repeat) {
      out.push_back({s.repeat, {}, {}, t.samples});
      first_stamp_s = t.stamp_s;
      first_due_s = s.due_s.value_or(0.0);
    }
    // From the run's first reading, taken when due, by the stamps at the station's rate; each
    // reading's stamp is of the end of its READ?, its time the middle.
    const double read_s = static_cast<double>(t.samples) * t.nplc / clock.line_hz;
    out.back().t_s.push_back(first_due_s + (t.stamp_s - first_stamp_s) * clock.stamp_scale +
                             read_s / 2.0);
    out.back().a_g.push_back(t.sum_V / static_cast<double>(t.samples) / volts_per_g);
    out.back().samples = std::min(out.back().samples, t.samples);
  }
  return out;
}

namespace {

// [IEEE1293] §12.3 warm-up: the time for the transient tau ln(|A| / band) to fall within the
// band, and its standard uncertainty by the law of propagation ([JCGM100] eq. (13)) from the
// fit's covariance of A and tau.
void time_to_band(WarmUpResult& w) {
  const fit::ExponentialFit& f = w.fit;
  const double a = std::abs(f.amplitude);
  if (a <= w.band_g) return;
  const double l = std::log(a / w.band_g);
  w.time_to_band_s = f.time_constant * l;
  const double d_tau = l, d_a = f.time_constant / f.amplitude;
  const double var = d_tau * d_tau * f.covariance(2, 2) + d_a * d_a * f.covariance(1, 1) +
                     2.0 * d_tau * d_a * f.covariance(1, 2);
  w.u_time_to_band_s = std::sqrt(std::max(0.0, var));
}

// The integrated autocorrelation time of a fit's residuals, >= 1: by Geyer's initial positive
// sequence, the sums of pairs of autocorrelations taken while they stay positive
// ([Geyer1992] §3.3). The unit's flicker makes successive residuals alike, which the fit's
// covariance (for independent residuals) does not see; scaling it by this factor does.
double serial_correlation_factor(const std::vector<double>& r) {
  const std::size_t n = r.size();
  double m = 0.0;
  for (double x : r) m += x;
  m /= static_cast<double>(n);
  auto acov = [&](std::size_t lag) {
    double s = 0.0;
    for (std::size_t i = 0; i + lag < n; ++i) s += (r[i] - m) * (r[i + lag] - m);
    return s / static_cast<double>(n);
  };
  const double c0 = acov(0);
  if (!(c0 > 0.0)) return 1.0;
  double tau = -1.0;
  for (std::size_t k = 0; 2 * k + 1 < n / 2; ++k) {
    const double pair = (acov(2 * k) + acov(2 * k + 1)) / c0;
    if (!(pair > 0.0)) break;
    tau += 2.0 * pair;
  }
  return std::max(1.0, tau);
}

// The first reading time from which every reading lies within the band of the final value.
std::optional<double> observed_time_to_band(const RecordSeries& s, double final_g, double band_g) {
  std::size_t k = s.a_g.size();
  while (k > 0 && std::abs(s.a_g[k - 1] - final_g) <= band_g) --k;
  if (k == s.a_g.size()) return std::nullopt;
  return s.t_s[k];
}

}  // namespace

WarmUpResult warm_up(const RecordSeries& series, const calibration::Sequence::WarmUp& spec) {
  WarmUpResult w;
  w.run = series.run;
  w.series = series;
  w.band_g = spec.band_g;
  if (series.t_s.size() < 4) {
    w.reason = fmt::format("run {} has {} reading times: the fit needs 4 or more", series.run,
                           series.t_s.size());
    return w;
  }
  w.fit = fit::fit_exponential(series.t_s, series.a_g);
  if (!w.fit.usable) {
    w.reason = fmt::format("run {}: {}", series.run, w.fit.reason);
    return w;
  }
  w.serial_correlation = serial_correlation_factor(w.fit.residuals);
  w.fit.covariance *= w.serial_correlation;
  time_to_band(w);
  w.observed_time_to_band_s = observed_time_to_band(series, w.fit.final_value, w.band_g);
  if (!w.observed_time_to_band_s) {
    w.reason = fmt::format(
        "run {}: the record ends before the output stays within {:g} ug of its final value: "
        "make duration_s longer",
        series.run, w.band_g * 1e6);
    return w;
  }
  w.usable = true;
  return w;
}

BiasStabilityResult bias_stability(const RecordSeries& series,
                                   const calibration::Sequence::BiasStability& spec) {
  BiasStabilityResult b;
  b.run = series.run;
  b.series = series;
  b.average_s = spec.average_s;
  const auto m = static_cast<std::size_t>(std::llround(spec.average_s / spec.interval_s));
  const std::size_t n = series.a_g.size() / m;
  for (std::size_t k = 0; k < n; ++k) {
    double sum = 0.0;
    for (std::size_t i = k * m; i < (k + 1) * m; ++i) sum += series.a_g[i];
    b.averages_g.push_back(sum / static_cast<double>(m));
  }
  if (n < 2) {
    b.reason = fmt::format("run {} has {} averages of {:g} s: the stability needs 2 or more",
                           series.run, n, spec.average_s);
    return b;
  }
  // [GJB1037A] bias stability: the experimental standard deviation of the averages, with its
  // chi-square interval ([NISTeHandbook] §7.2.3.1).
  const stats::Summary s = stats::summarize(b.averages_g);
  b.mean_g = s.mean;
  b.stability_g = s.s.value_or(0.0);
  const stats::SdInterval ci =
      stats::sd_confidence_interval(b.stability_g, static_cast<double>(n - 1));
  b.stability_lower_g = ci.lower;
  b.stability_upper_g = ci.upper;
  // The Allan deviation of the same record ([IEEE952]), octave tau from one interval.
  if (series.a_g.size() >= 3) {
    const auto factors = stats::allan_factors("octave", series.a_g.size(), stats::AllanKind::oadev);
    b.allan =
        stats::allan_deviation(series.a_g, 1.0 / spec.interval_s, stats::AllanKind::oadev, factors);
  }
  b.usable = true;
  return b;
}

}  // namespace accelcal::analysis
