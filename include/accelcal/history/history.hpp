// A unit's history across calibrations (issue 19): each coefficient's values with their U in
// date order, the change at each step with its normalised error, the drift rate by weighted
// least squares with a test of whether it differs from zero, the long-term stability, a
// Shewhart chart of the unit's own history, and the recalibration interval that the drift and
// the tolerance allow. docs/history.md states the formulas and their sources.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/calibration/plan.hpp"
#include "accelcal/model/coefficient.hpp"

namespace accelcal::history {

/// A part of a calibration's uncertainty that other calibrations may share: a systematic
/// component of its budget with the source it comes from (an instrument as the plan names it
/// with its calibration, the site's gravity survey). Calibrations with a source in common have
/// that component's error in common.
struct SharedPart {
  std::string source;
  double contribution = 0.0;  ///< c u in the coefficient's reported unit, signed
};

/// One calibration's result for one coefficient.
struct Point {
  long run_id = 0;
  std::string date_utc;  ///< the calibration's date: its last reading's time
  double years = 0.0;    ///< since the history's first calibration, Julian years
  double value = 0.0;    ///< in the coefficient's reported unit
  double expanded_uncertainty = 0.0;
  double coverage_factor = 2.0;
  /// The systematic parts of std_uncertainty() by source; the rest is this calibration's own.
  std::vector<SharedPart> shared;
  double std_uncertainty() const { return expanded_uncertainty / coverage_factor; }
};

/// The covariance of two calibrations' values through the sources they share: the sum of the
/// products of their contributions (for a point with itself, its shared variance alone).
double shared_covariance(const Point& a, const Point& b);

/// The change from one calibration to the next ([ISO13528] §9.7).
struct Step {
  long from_run = 0, to_run = 0;
  double change = 0.0;  ///< value now − value before
  /// sqrt(U_now² + U_before² − 2 k_now k_before cov): what the two share cancels in the change.
  double expanded_uncertainty = 0.0;
  double normalised_error = 0.0;  ///< E_n = change / expanded_uncertainty
  bool consistent = true;         ///< |E_n| <= 1
};

/// The straight line value = intercept + rate × years, fitted by generalised least squares with
/// the covariance of the calibrations (their own parts independent, their shared parts fully
/// correlated: weighted least squares with weights 1/u² where they share nothing, [JCGM100]
/// H.3), its uncertainty scaled by the Birge ratio where the points scatter more than their
/// uncertainties say.
struct Drift {
  double intercept = 0.0;  ///< at the first calibration's date
  double rate_per_year = 0.0;
  double u_intercept = 0.0, u_rate = 0.0;
  double covariance = 0.0;  ///< of intercept and rate, scaled as they are
  double chi_squared = 0.0;
  std::size_t dof = 0;       ///< n − 2
  double birge_ratio = 0.0;  ///< sqrt(chi² / dof)
  double scale = 1.0;        ///< max(1, Birge ratio): applied to u_intercept, u_rate, covariance
  double t_statistic = 0.0;  ///< rate / u_rate
  double critical = 0.0;     ///< the two-sided 95 % point the test compares |t| with
  bool significant = false;  ///< |t| > critical
  std::size_t shared_sources = 0;  ///< sources shared by two or more calibrations
  /// The next calibration, taken to share the last one's sources and to have its own part as
  /// large as the last one's: its variance, and its covariance with the intercept and the rate
  /// (through what it shares with the calibrations of the line), scaled as they are.
  double next_variance = 0.0;
  double next_cov_intercept = 0.0, next_cov_rate = 0.0;
  /// u of the line intercept + rate × years (its confidence band).
  double prediction_u(double years) const;
  /// u of the difference between a calibration at `years` and the line there (its prediction
  /// band): the line's u, the calibration's own, less what they share.
  double next_calibration_u(double years) const;
};

/// How much the unit's coefficient varies across calibrations ([GJB1037A]: long-term
/// repeatability).
struct Stability {
  double s_about_mean = 0.0;  ///< the experimental standard deviation of the values (n − 1)
  std::optional<double> s_about_drift;  ///< of the residuals about the drift line (n − 2)
  std::optional<double> relative_ppm;   ///< s_about_mean / |mean| × 1e6, for the scale factor
};

/// A Shewhart chart for individual values of the unit's own history ([ISO7870-2]).
struct ControlChart {
  double centre = 0.0;              ///< the mean of the values
  double sigma = 0.0;               ///< the mean moving range / d2, d2 = 1.128
  double lower = 0.0, upper = 0.0;  ///< centre ∓ 3 sigma
  std::vector<long> outside;        ///< runs beyond the limits
  bool run_on_one_side = false;     ///< nine in a row on one side of the centre line
  bool trend = false;               ///< six in a row steadily rising or falling
};

/// When the coefficient, extrapolated along its drift line, may leave its tolerance.
struct Interval {
  bool available = false;
  std::string reason;         ///< why none, or what bounds it
  std::string next_date_utc;  ///< the recommended next calibration (YYYY-MM-DD)
  double years_after_last = 0.0;
  std::string limit;    ///< "lower", "upper" or "" when the cap decides
  bool capped = false;  ///< the tolerance is not reached within the cap
};

struct HistoryOptions {
  /// The one-sided confidence at which the predicted value stays within the tolerance.
  double confidence = 0.95;
  /// The longest interval recommended, even where the drift would allow more (years).
  double max_interval_years = 5.0;
  /// Only calibrations dated on or before this (utc::format); empty: all. A certificate of an
  /// earlier run states the history as it stood then.
  std::string until_utc;
  /// Calibrations per local g (their plan's site gravity assumed) join those per g_n only when
  /// converted: analysed again with the site gravity of the newest calibration per g_n (the same
  /// site, as the user asserts by asking). Without it, mixed bases are refused.
  bool convert_local_g = false;
  void validate() const;
};

/// One coefficient at one set point across the unit's calibrations.
struct CoefficientHistory {
  model::Coefficient coefficient = model::Coefficient::k1;
  /// The set point (its first calibration's, to 0.1 °C; later ones within 2 °C of it join);
  /// none where the runs had no temperature.
  std::optional<double> temperature_C;
  std::vector<Point> points;  ///< in date order
  std::vector<Step> steps;
  std::optional<Drift> drift;
  std::string drift_reason;  ///< why there is none
  std::optional<Stability> stability;
  std::optional<ControlChart> chart;
  std::optional<calibration::ToleranceLimits> tolerance;  ///< from the latest plan's [limits]
  Interval interval;
};

/// [ISO13528] §9.7 between consecutive points.
std::vector<Step> steps_of(const std::vector<Point>& points);

/// The weighted straight line through three or more points with a positive uncertainty; none
/// for fewer (`reason` says why).
std::optional<Drift> drift_of(const std::vector<Point>& points, std::string* reason);

/// The standard deviations of the values, about their mean and about `drift`.
std::optional<Stability> stability_of(const std::vector<Point>& points, const Drift* drift,
                                      bool relative);

/// The individuals chart of three or more points; none for fewer.
std::optional<ControlChart> control_chart_of(const std::vector<Point>& points);

/// The one-sided factor k of the prediction band at options.confidence: the normal quantile, or
/// Student t at the drift's dof where its uncertainty was scaled by the scatter.
double prediction_factor(const Drift& drift, const HistoryOptions& options);

/// The date at which value ± k u_next first leaves `tolerance` after the last point, u_next the
/// prediction band's for a next calibration (Drift::next_calibration_u; k the
/// one-sided quantile at options.confidence: normal, or Student t at the drift's dof when its
/// uncertainty was scaled by the scatter), capped at options.max_interval_years. Refused with a
/// reason without a tolerance, without a drift line, or with fewer than three dates.
Interval interval_of(const std::vector<Point>& points, const std::optional<Drift>& drift,
                     const std::optional<calibration::ToleranceLimits>& tolerance,
                     const std::string& first_date_utc, const HistoryOptions& options);

/// Every coefficient's history filled in from its points (steps, drift, stability, chart,
/// interval): what unit_history does once it has the points.
void evaluate(CoefficientHistory& h, const std::string& first_date_utc,
              const HistoryOptions& options);

}  // namespace accelcal::history
