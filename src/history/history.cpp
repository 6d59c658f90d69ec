#include "accelcal/history/history.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "accelcal/core/error.hpp"
#include "accelcal/core/utc.hpp"
#include "accelcal/stats/comparison.hpp"
#include "accelcal/uncertainty/coverage.hpp"

namespace accelcal::history {

namespace {

// d2 for moving ranges of two consecutive values ([ISO7870-2], the constant for n = 2).
constexpr double kD2 = 1.128;
// The tests for special causes this chart applies ([ISO7870-2]).
constexpr std::size_t kRunLength = 9, kTrendLength = 6;

std::vector<Point> with_uncertainty(const std::vector<Point>& points) {
  std::vector<Point> out;
  for (const auto& p : points) {
    if (p.expanded_uncertainty > 0.0 && p.coverage_factor > 0.0) out.push_back(p);
  }
  return out;
}

bool run_on_one_side(const std::vector<Point>& points, double centre) {
  std::size_t above = 0, below = 0;
  for (const auto& p : points) {
    above = p.value > centre ? above + 1 : 0;
    below = p.value < centre ? below + 1 : 0;
    if (above >= kRunLength || below >= kRunLength) return true;
  }
  return false;
}

bool trend(const std::vector<Point>& points) {
  std::size_t rising = 1, falling = 1;
  for (std::size_t i = 1; i < points.size(); ++i) {
    rising = points[i].value > points[i - 1].value ? rising + 1 : 1;
    falling = points[i].value < points[i - 1].value ? falling + 1 : 1;
    if (rising >= kTrendLength || falling >= kTrendLength) return true;
  }
  return false;
}

// Whether value ± k u_next at `years` leaves the tolerance, and by which limit.
std::string leaves(const Drift& d, double k, double years,
                   const calibration::ToleranceLimits& tolerance) {
  const double y = d.intercept + d.rate_per_year * years;
  const double band = k * d.next_calibration_u(years);
  if (tolerance.upper && y + band > *tolerance.upper) return "upper";
  if (tolerance.lower && y - band < *tolerance.lower) return "lower";
  return "";
}

}  // namespace

void HistoryOptions::validate() const {
  if (!(confidence > 0.5 && confidence < 1.0)) {
    throw Error("the interval's confidence must lie between 0.5 and 1, got " +
                std::to_string(confidence));
  }
  if (!(max_interval_years > 0.0 && max_interval_years <= 50.0)) {
    throw Error("the longest interval must lie between 0 and 50 years, got " +
                std::to_string(max_interval_years));
  }
}

// [JCGM100] F.1.2.3: a component from one standard or instrument in both is fully correlated.
double shared_covariance(const Point& a, const Point& b) {
  double c = 0.0;
  for (const auto& x : a.shared) {
    for (const auto& y : b.shared) {
      if (x.source == y.source) c += x.contribution * y.contribution;
    }
  }
  return c;
}

double Drift::prediction_u(double years) const {
  const double v =
      u_intercept * u_intercept + years * years * u_rate * u_rate + 2.0 * years * covariance;
  return std::sqrt(std::max(v, 0.0));
}

// var(y_next − ŷ(t)) = var(ŷ(t)) + var(y_next) − 2 cov(y_next, ŷ(t)), the last through the
// sources the next calibration shares with those of the line ([JCGM100] eq. (13) for the
// difference of two correlated estimates).
double Drift::next_calibration_u(double years) const {
  const double line = prediction_u(years);
  const double v = line * line + next_variance - 2.0 * (next_cov_intercept + years * next_cov_rate);
  return std::sqrt(std::max(v, 0.0));
}

// [ISO13528] §9.7 at each step (stats::normalised_error), the change's uncertainty from both
// calibrations' with what they share: U(Δ)² = U_a² + U_b² − 2 k_a k_b cov(a, b).
std::vector<Step> steps_of(const std::vector<Point>& points) {
  std::vector<Step> out;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Point& a = points[i - 1];
    const Point& b = points[i];
    Step s;
    s.from_run = a.run_id;
    s.to_run = b.run_id;
    s.change = b.value - a.value;
    const double shared = a.coverage_factor * b.coverage_factor * shared_covariance(a, b);
    s.expanded_uncertainty =
        stats::difference_uncertainty(b.expanded_uncertainty, a.expanded_uncertainty, shared);
    s.normalised_error = stats::normalised_error(b.value, b.expanded_uncertainty, a.value,
                                                 a.expanded_uncertainty, shared);
    s.consistent = std::abs(s.normalised_error) <= 1.0;
    out.push_back(s);
  }
  return out;
}

namespace {

// The calibrations' covariance matrix: u_i² on the diagonal, shared_covariance between two.
Eigen::MatrixXd covariance_matrix(const std::vector<Point>& points) {
  const auto n = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd v(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Point& p = points[static_cast<std::size_t>(i)];
    v(i, i) = p.std_uncertainty() * p.std_uncertainty();
    for (Eigen::Index j = 0; j < i; ++j) {
      v(i, j) = v(j, i) = shared_covariance(p, points[static_cast<std::size_t>(j)]);
    }
  }
  return v;
}

std::size_t count_shared_sources(const std::vector<Point>& points) {
  std::map<std::string, std::size_t> seen;
  for (const auto& p : points) {
    std::set<std::string> own;
    for (const auto& s : p.shared) own.insert(s.source);
    for (const auto& s : own) ++seen[s];
  }
  return static_cast<std::size_t>(
      std::count_if(seen.begin(), seen.end(), [](const auto& e) { return e.second > 1; }));
}

// The Birge ratio of the line's chi² at n − 2 degrees of freedom, and the scale it sets.
void scale_by_scatter(Drift& d, std::size_t n) {
  d.dof = n - 2;
  d.birge_ratio = std::sqrt(d.chi_squared / static_cast<double>(d.dof));
  d.scale = std::max(1.0, d.birge_ratio);
}

// Whether the rate differs from zero: |t| against the two-sided 95 % point.
void test_rate(Drift& d) {
  d.t_statistic = d.rate_per_year / d.u_rate;
  const double nu = d.scale > 1.0 ? static_cast<double>(d.dof) : INFINITY;
  d.critical = uncertainty::coverage_factor(0.95, nu, false);
  d.significant = std::abs(d.t_statistic) > d.critical;
}

}  // namespace

// Generalised least squares for the straight line y = a + b t ([JCGM100] H.3 with the
// calibrations' covariance V in place of its weights; [JCGM100] F.1.2.3 for V): with X = [1 t],
// (a, b) = (X' V⁻¹ X)⁻¹ X' V⁻¹ y, their covariance (X' V⁻¹ X)⁻¹ and χ² = r' V⁻¹ r. Where
// χ² / (n − 2) exceeds 1 the uncertainties are scaled by the Birge ratio and the test uses
// Student t at n − 2 degrees of freedom; otherwise they stand as stated and the test uses the
// normal distribution. With no shared sources, V is diagonal and this is the weighted line.
std::optional<Drift> drift_of(const std::vector<Point>& all, std::string* reason) {
  const std::vector<Point> points = with_uncertainty(all);
  auto refuse = [&](std::string why) -> std::optional<Drift> {
    if (reason != nullptr) *reason = std::move(why);
    return std::nullopt;
  };
  if (points.size() < 3) {
    return refuse(
        "a drift line needs three or more calibrations with their uncertainty, this history "
        "has " +
        std::to_string(points.size()));
  }
  const bool one_date = std::all_of(points.begin(), points.end(),
                                    [&](const Point& p) { return p.years == points[0].years; });
  if (one_date) return refuse("the calibrations are all on one date: no drift line");
  const auto n = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd x(n, 2);
  Eigen::VectorXd y(n), shared_with_last(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Point& p = points[static_cast<std::size_t>(i)];
    x(i, 0) = 1.0;
    x(i, 1) = p.years;
    y(i) = p.value;
    shared_with_last(i) = shared_covariance(p, points.back());
  }
  const Eigen::LLT<Eigen::MatrixXd> v(covariance_matrix(points));
  if (v.info() != Eigen::Success) {
    return refuse(
        "the calibrations' covariance is singular (calibrations whose uncertainty is all "
        "shared with others): no drift line");
  }
  const Eigen::MatrixXd wx = v.solve(x);
  const Eigen::Matrix2d c = (x.transpose() * wx).inverse();
  const Eigen::Vector2d beta = c * (wx.transpose() * y);
  const Eigen::VectorXd r = y - x * beta;
  Drift d;
  d.intercept = beta(0);
  d.rate_per_year = beta(1);
  d.chi_squared = r.dot(v.solve(r));
  scale_by_scatter(d, points.size());
  const double s2 = d.scale * d.scale;
  d.u_rate = d.scale * std::sqrt(c(1, 1));
  d.u_intercept = d.scale * std::sqrt(c(0, 0));
  d.covariance = s2 * c(0, 1);
  test_rate(d);
  d.shared_sources = count_shared_sources(points);
  // The next calibration shares the last one's sources: cov(y_next, (a, b)) = C X' V⁻¹ v.
  const Eigen::Vector2d g = c * (wx.transpose() * shared_with_last);
  const double u_last = points.back().std_uncertainty();
  d.next_variance = s2 * u_last * u_last;
  d.next_cov_intercept = s2 * g(0);
  d.next_cov_rate = s2 * g(1);
  return d;
}

// [JCGM100] eq. (4) about the mean; about the line with n − 2.
std::optional<Stability> stability_of(const std::vector<Point>& points, const Drift* drift,
                                      bool relative) {
  if (points.size() < 2) return std::nullopt;
  const double n = static_cast<double>(points.size());
  double mean = 0.0;
  for (const auto& p : points) mean += p.value / n;
  double ss = 0.0;
  for (const auto& p : points) ss += (p.value - mean) * (p.value - mean);
  Stability s;
  s.s_about_mean = std::sqrt(ss / (n - 1.0));
  if (drift != nullptr && points.size() > 2) {
    double rs = 0.0;
    for (const auto& p : points) {
      const double r = p.value - drift->intercept - drift->rate_per_year * p.years;
      rs += r * r;
    }
    s.s_about_drift = std::sqrt(rs / (n - 2.0));
  }
  if (relative && mean != 0.0) s.relative_ppm = s.s_about_mean / std::abs(mean) * 1e6;
  return s;
}

// [ISO7870-2]: the individuals chart, sigma from the mean moving range over d2.
std::optional<ControlChart> control_chart_of(const std::vector<Point>& points) {
  if (points.size() < 3) return std::nullopt;
  ControlChart c;
  const double n = static_cast<double>(points.size());
  for (const auto& p : points) c.centre += p.value / n;
  double mr = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    mr += std::abs(points[i].value - points[i - 1].value) / (n - 1.0);
  }
  c.sigma = mr / kD2;
  c.lower = c.centre - 3.0 * c.sigma;
  c.upper = c.centre + 3.0 * c.sigma;
  for (const auto& p : points) {
    if (p.value < c.lower || p.value > c.upper) c.outside.push_back(p.run_id);
  }
  c.run_on_one_side = run_on_one_side(points, c.centre);
  c.trend = trend(points);
  return c;
}

double prediction_factor(const Drift& drift, const HistoryOptions& options) {
  const double nu = drift.scale > 1.0 ? static_cast<double>(drift.dof) : INFINITY;
  // The one-sided quantile at c is the two-sided one at 2c − 1.
  return uncertainty::coverage_factor(2.0 * options.confidence - 1.0, nu, false);
}

// [ILACG24] method 2 (control chart, calendar time), with the drift line as the chart's model:
// the first day after the last calibration on which intercept + rate t ± k u_pred(t) crosses a
// tolerance limit, k the one-sided quantile at the stated confidence.
Interval interval_of(const std::vector<Point>& points, const std::optional<Drift>& drift,
                     const std::optional<calibration::ToleranceLimits>& tolerance,
                     const std::string& first_date_utc, const HistoryOptions& options) {
  Interval out;
  if (!tolerance) {
    out.reason = "no tolerance for this coefficient in the plan's [limits]";
    return out;
  }
  if (points.size() < 3) {
    out.reason =
        "a recalibration interval needs three or more calibration dates, this "
        "history has " +
        std::to_string(points.size());
    return out;
  }
  if (!drift) {
    out.reason = "no drift line to extrapolate";
    return out;
  }
  const auto first = utc::parse(first_date_utc);
  if (!first) throw Error("the first calibration's date '" + first_date_utc + "' is not a date");
  const double k = prediction_factor(*drift, options);
  const double last = points.back().years;
  const double day = 1.0 / 365.25;
  double t = last;
  std::string limit = leaves(*drift, k, t, *tolerance);
  while (limit.empty() && t < last + options.max_interval_years) {
    t = std::min(t + day, last + options.max_interval_years);
    limit = leaves(*drift, k, t, *tolerance);
  }
  out.available = true;
  out.years_after_last = t - last;
  out.limit = limit;
  out.capped = limit.empty();
  out.next_date_utc = utc::date(utc::add_years(*first, t));
  if (out.capped) {
    out.reason = "within the tolerance for the longest interval allowed";
  } else if (out.years_after_last == 0.0) {
    out.reason = "the " + limit +
                 " tolerance limit is within the prediction band already at "
                 "the last calibration: calibrate again now";
  }
  return out;
}

void evaluate(CoefficientHistory& h, const std::string& first_date_utc,
              const HistoryOptions& options) {
  h.steps = steps_of(h.points);
  h.drift = drift_of(h.points, &h.drift_reason);
  h.stability = stability_of(h.points, h.drift ? &*h.drift : nullptr,
                             h.coefficient == model::Coefficient::k1);
  h.chart = control_chart_of(h.points);
  h.interval = interval_of(h.points, h.drift, h.tolerance, first_date_utc, options);
}

}  // namespace accelcal::history
