// The static tests other than the tumble that the same station performs ([GJB1037A];
// [IEEE1293] §12.3): the warm-up from a turn-on, the short-term bias stability, and the
// threshold and resolution by small tilts of the head. Each from a stored run's readings under
// the plan's test table (calibration::Sequence), outputs converted to g by the plan's nominal
// output at +1 g.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/calibration/plan.hpp"
#include "accelcal/calibration/sequence.hpp"
#include "accelcal/fit/exponential.hpp"
#include "accelcal/stats/allan.hpp"

namespace accelcal::analysis {

/// One sample of a record as the station took it (a stored run's readings, campaign's
/// record_readings).
struct RecordReading {
  long step = 0;    ///< index in the plan's sequence of positions
  long repeat = 1;  ///< the plan's run number
  double angle_deg = 0.0;
  std::optional<double> head_deg;  ///< the head's reading of its angle
  double output_V = 0.0;
  std::string time_utc;        ///< the end of its READ?
  std::optional<double> nplc;  ///< the DMM's integration time as read back, PLC
};

/// One run of a record test: the mean output of each reading time as an indicated
/// acceleration, g, at its time from the run's start (a warm-up's turn-on), s.
struct RecordSeries {
  long run = 0;
  std::vector<double> t_s;
  std::vector<double> a_g;
  std::size_t samples = 0;  ///< per reading time
};

/// How a record's reading times are read from their stamps: the stamps' seconds times
/// `stamp_scale` are the station's (1 for a real station, or a simulated one whose readings the
/// station's clock stamps; its time_scale when the host's clock stamped them), and a reading's
/// time is the middle of its READ?, whose samples integrate one after another for samples ×
/// NPLC / line_hz.
struct RecordClock {
  double line_hz = 50.0;
  double stamp_scale = 1.0;
};

/// The runs of a record plan: each reading time's mean output as indicated acceleration
/// (`volts_per_g`), at its time from the run's first reading, which is taken at the time it was
/// due (a warm-up's turn-on, a record's start).
std::vector<RecordSeries> record_series(const std::vector<RecordReading>& readings,
                                        const calibration::Sequence& sequence, double volts_per_g,
                                        const RecordClock& clock);

struct WarmUpResult {
  long run = 0;
  bool usable = false;
  std::string reason;
  RecordSeries series;
  fit::ExponentialFit fit;  ///< in g and s; its covariance scaled by serial_correlation
  /// The residuals' integrated autocorrelation time (>= 1), by which the fit's covariance is
  /// scaled: the unit's slow noise makes neighbouring residuals alike.
  double serial_correlation = 1.0;
  double band_g = 0.0;
  /// From the fit: tau ln(|A| / band), 0 when the transient starts within the band; its
  /// standard uncertainty from the fit's covariance.
  double time_to_band_s = 0.0;
  double u_time_to_band_s = 0.0;
  /// From the data: the first reading time from which every reading lies within the band of
  /// the fitted final value; empty when the last one does not.
  std::optional<double> observed_time_to_band_s;
};

WarmUpResult warm_up(const RecordSeries& series, const calibration::Sequence::WarmUp& spec);

struct BiasStabilityResult {
  long run = 0;
  bool usable = false;
  std::string reason;
  RecordSeries series;
  double average_s = 0.0;
  std::vector<double> averages_g;  ///< consecutive, non-overlapping
  double mean_g = 0.0;
  double stability_g = 0.0;                                 ///< s of the averages, divisor n − 1
  double stability_lower_g = 0.0, stability_upper_g = 0.0;  ///< 95 % chi-square interval
  std::vector<stats::AllanPoint> allan;                     ///< of the same record, octave tau
};

BiasStabilityResult bias_stability(const RecordSeries& series,
                                   const calibration::Sequence::BiasStability& spec);

/// One step size about one input.
struct ThresholdStep {
  double step_g = 0.0;       ///< as planned
  double applied_g = 0.0;    ///< g (sin theta_s − sin theta_b) from the head's readings
  double u_applied_g = 0.0;  ///< from the encoder's counting error at both positions
  double change_g = 0.0;     ///< mean output stepped − mean output at the base, in g
  double u_change_g = 0.0;   ///< Type A, from the positions' means
  double ratio = 0.0;        ///< change / applied
  double u_ratio = 0.0;
  bool passed = false;  ///< ratio >= the plan's fraction
};

struct ThresholdInput {
  double input_g = 0.0;
  std::string kind;  ///< "threshold" (about 0 g) or "resolution"
  std::vector<ThresholdStep> steps;
  /// The smallest step from which every larger one passes; empty when the largest fails.
  std::optional<double> result_g;
  std::optional<double> u_result_g;  ///< of that step's input
  /// The largest step below it that fails: the threshold lies in (below, result].
  std::optional<double> below_g;
};

struct ThresholdResult {
  long run = 0;
  bool usable = false;
  std::string reason;
  double fraction = 0.5;
  std::vector<ThresholdInput> inputs;
};

/// From one run's readings; `u_angle_rad` is the standard uncertainty of one position's angle
/// from the encoder's counting (random) error, `gravity_g` the local g.
ThresholdResult threshold(const std::vector<RecordReading>& readings, long run,
                          const calibration::Sequence::Threshold& spec, double volts_per_g,
                          double gravity_g, double u_angle_rad);

}  // namespace accelcal::analysis
