// From tumble data to fitted coefficients, each run's uncertainty from the plan's instruments,
// and per unit and temperature set point the mean of its runs with an uncertainty of its own:
// the analysis every command and the report read (docs/decisions/0011-analysis-layer.md).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "accelcal/calibration/plan.hpp"
#include "accelcal/calibration/station_model.hpp"
#include "accelcal/core/gravity.hpp"
#include "accelcal/fit/four_point.hpp"
#include "accelcal/fit/n_position.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/model/coefficient.hpp"
#include "accelcal/stats/summary.hpp"
#include "accelcal/uncertainty/propagation.hpp"

namespace accelcal::analysis {

enum class FitMethod { automatic, four_point, n_position };
/// "automatic", "four_point" or "n_position", as the JSON writes a run's method.
const char* to_string(FitMethod m);

/// Where a run's std_uncertainty comes from.
enum class UncertaintyBasis {
  none,         ///< four points without a plan
  instruments,  ///< a plan was given: the station's budget
  residuals,    ///< an N-position fit without a plan: the fit's residuals
};
/// "none", "instruments" or "residuals", as the JSON writes it.
const char* to_string(UncertaintyBasis b);

struct FitOptions {
  /// Sampling resistor, ohm; required when the outputs are voltages.
  std::optional<double> resistance_ohm;
  /// options.gravity_g is not read: the fit takes gravity.value_g().
  fit::FourPointOptions options;
  /// The site's gravity the coefficients are per g_n with (or, assumed, per local g); every
  /// document states it next to the results.
  gravity::SiteGravity gravity = gravity::assumed_standard();
  /// automatic: N-position least squares for runs of 8 or more positions, else the four-point
  /// closed form (strict about its positions).
  FitMethod method = FitMethod::automatic;
  std::vector<fit::Term> terms;  ///< N-position terms; empty: the largest identifiable set
  /// The station's plan: each run's coefficients then also get their uncertainty from the
  /// instruments, through the uncertainty engine, and that is the one used. The plan supplies
  /// R, theta0, g and the default mounting.
  const calibration::Plan* plan = nullptr;
  /// Runs of a unit whose mean temperatures lie within this of each other (in a chain) are one
  /// temperature set point, summarised apart from the others. degC, > 0.
  double set_point_tolerance_C = 2.0;
};

/// One systematic component of a value's uncertainty from the plan's instruments and where it
/// comes from (calibration::StationModel::sources): runs with a source in common share that
/// component's error.
struct SystematicPart {
  std::string source;
  double contribution = 0.0;  ///< c u, in the value's unit (signed as the sensitivity)
};

/// A reported value: its JSON key (with its unit, e.g. k1_mA_per_g) and value in that unit.
struct KeyedValue {
  std::string key;
  /// The static model's coefficient the value is (none for a quantity that is not one).
  std::optional<model::Coefficient> coefficient;
  double value = 0.0;
  std::optional<double> std_uncertainty;  ///< the one used (RunFit::uncertainty_basis)
  std::optional<double> u_residuals;      ///< from the residuals of an N-position fit
  std::optional<double> u_instruments;    ///< from the plan's instruments
  /// From the plan's instruments, all components: U = k u_instruments with its k and nu_eff.
  std::optional<double> expanded_uncertainty;
  std::optional<double> coverage_factor;
  std::optional<double> dof_eff;
  /// The parts of u_instruments from the systematic and from the random components alone (the
  /// plan's classes), with the systematic part's nu_eff.
  std::optional<double> u_systematic;
  std::optional<double> u_random;
  std::vector<SystematicPart> systematic_parts;  ///< u_systematic's components, by source
  std::optional<double> dof_systematic;
};

/// Forward against reverse sequence at the same angles: (I_reverse - I_forward) / K1.
struct SequenceHysteresis {
  std::size_t pairs = 0;
  double largest_ug = 0.0;  ///< the largest in magnitude
  double at_angle_deg = 0.0;
  double mean_ug = 0.0;
};

struct RunFit {
  std::string unit;
  long run = 0;
  FitMethod method = FitMethod::four_point;  ///< four_point or n_position
  /// The run's mounting (the file's, else --mounting); for a run in both, the default.
  model::Mounting mounting = model::Mounting::output_axis_along_head;
  bool both_mountings = false;
  bool usable = false;
  std::string reason;
  /// Where std_uncertainty comes from.
  UncertaintyBasis uncertainty_basis = UncertaintyBasis::none;
  std::vector<KeyedValue> values;  ///< the reported coefficients, in report order
  fit::FourPointResult result;     ///< the four-point result (method four_point)
  std::optional<fit::NPositionResult> n_position;
  std::optional<SequenceHysteresis> hysteresis;  ///< when forward and reverse share angles
  std::vector<io::ReferenceValue> references;
  /// The mean temperature of the run's positions, when every position has one.
  std::optional<double> temperature_C;
  /// The engine's result from the plan's instruments (all components), when a plan was given.
  std::optional<uncertainty::PropagationResult> instrument_result;

  const KeyedValue* find(const std::string& key) const;
  /// output_axis_along_head, pendulous_axis_along_head or both.
  std::string mounting_name() const;
};

/// Where the random part of a mean's uncertainty comes from.
enum class RandomBasis {
  observed_spread,  ///< s / sqrt(n) of the runs, nu = n - 1 ([JCGM100] 4.2.3)
  budget,  ///< the runs' budgets' random part / sqrt(n): one run, or runs closer than it allows
};
const char* to_string(RandomBasis b);

/// The uncertainty of the mean of a unit's runs at one set point: the systematic components once
/// (they do not average out over runs on the same station), the random ones through the runs'
/// observed spread s / sqrt(n) or, where larger (and for one run), the budget's random part
/// over sqrt(n).
struct MeanUncertainty {
  double u_systematic = 0.0;
  double dof_systematic = 0.0;  ///< infinite when every systematic component is
  /// u_systematic by source: each source's contribution averaged over the runs, scaled so that
  /// their squares add up to u_systematic².
  std::vector<SystematicPart> systematic_parts;
  double u_random = 0.0;
  double dof_random = 0.0;
  RandomBasis random_basis = RandomBasis::observed_spread;
  double std_uncertainty = 0.0;
  double dof_eff = 0.0;  ///< Welch-Satterthwaite, [JCGM100] eq. (G.2b)
  double coverage_factor = 0.0;
  double expanded_uncertainty = 0.0;
};

/// The largest expanded uncertainty among a unit's runs at one set point, each at its own
/// readings: what one run of this unit is good to.
struct RunUncertainty {
  double std_uncertainty = 0.0;
  double coverage_factor = 0.0;
  double expanded_uncertainty = 0.0;
};

/// The runs of one unit at one temperature set point.
struct RunGroup {
  std::string unit;
  std::optional<double> temperature_C;  ///< the mean of its runs' temperatures; none: no chamber
  std::vector<std::size_t> runs;        ///< indices into the data's runs (and FitResult::fits)
};

/// One reported quantity over the usable runs of a unit at one set point.
struct QuantitySummary {
  std::string unit;
  std::optional<double> temperature_C;            ///< the set point (RunGroup::temperature_C)
  std::vector<long> runs;                         ///< the group's run numbers
  std::string quantity;                           ///< JSON key of the quantity, e.g. k1_mA_per_g
  std::optional<model::Coefficient> coefficient;  ///< the coefficient it is, where it is one
  stats::Summary summary;
  double population_std_deviation = 0.0;  ///< divisor n; shown only where asked for
  std::optional<RunUncertainty> one_run;  ///< with a plan
  std::optional<MeanUncertainty> mean;    ///< with a plan: the uncertainty of summary.mean
};

struct FitResult {
  std::vector<RunFit> fits;
  std::vector<RunGroup> groups;
  std::vector<QuantitySummary> summaries;
  /// Whatever a reader of the results should know (e.g. a plan's nominal output far from the
  /// unit's own).
  std::vector<std::string> warnings;
};

/// The runs of `data` by unit and temperature set point: units in order of first appearance,
/// set points in rising temperature. Runs without a temperature form one group per unit.
std::vector<RunGroup> group_runs(const io::TumbleData& data, double set_point_tolerance_C);

/// The uncertainty of the mean of `values` (one per run) whose runs' systematic and random parts
/// are `runs`; `fixed_k` or else Student t at `coverage_probability`.
MeanUncertainty mean_uncertainty(std::span<const double> values, std::span<const KeyedValue> runs,
                                 double coverage_probability, std::optional<double> fixed_k,
                                 bool truncate_dof);

/// The four outputs of a run as currents (A), matched to 0/90/180/270 deg. Throws
/// accelcal::Error naming the file, line and field for an angle off the four positions, two
/// angles on one position, or a missing position.
fit::FourPointOutputs four_point_outputs(const io::TumbleRun& run, double amperes_per_output_unit,
                                         double angle_tolerance_deg);

/// The four readings of a run in V for the station's measurement model, matched to 0, 90, 180
/// and 270 deg. Throws accelcal::Error for current files and for the position errors of
/// four_point_outputs.
calibration::RunReadings four_point_readings(const io::TumbleData& data, const io::TumbleRun& run);

/// Fits every run and summarises every unit. Throws accelcal::Error on bad input.
FitResult fit_tumble_data(const io::TumbleData& data, const FitOptions& settings);

/// Settings taken from a station's plan: R, theta0, g, the mounting, and the plan itself (so
/// that each run's uncertainty comes from the instruments). `plan` must outlive the settings.
void use_plan(FitOptions& settings, const calibration::Plan& plan);

/// true when every run took the four-point closed form (what the station budget models).
bool all_four_point(const FitResult& report);

/// Name and scale of a four-point reported quantity: the JSON key and the factor from SI.
struct ReportedQuantity {
  const char* key;  ///< e.g. k1_mA_per_g (its table heading: key_label)
  double from_si;
};

/// The four reported quantities, in report order, for a mounting (delta_o or delta_p).
std::vector<ReportedQuantity> reported_quantities(model::Mounting mounting);

/// The value of four-point quantity `index` (as ordered by reported_quantities) in its unit.
double reported_value(const fit::FourPointResult& r, std::size_t index);

/// The table heading of a key, e.g. "K3 (µg/g³)" for k3_ug_per_g3.
std::string key_label(const std::string& key);

}  // namespace accelcal::analysis
