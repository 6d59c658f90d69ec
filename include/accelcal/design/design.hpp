// Test design: the cheapest campaign that reaches every target uncertainty. Each candidate
// (instrument settings, position set, readings per position, runs) is a plan; its predicted
// uncertainty is the station's own budget of that plan (accelcal/calibration/station_model.hpp
// and n_position_station.hpp) at the unit's expected readings, with the systematic components
// once and the random ones over the runs as the analysis of the mean of runs takes them
// (accelcal/analysis/tumble_fit.hpp, MeanUncertainty); its time is the cost model's. The
// search, the criterion and the cost model: docs/design.md.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/calibration/plan.hpp"
#include "accelcal/design/spec.hpp"
#include "accelcal/model/coefficient.hpp"

namespace accelcal::design {

/// The instrument settings of a candidate.
struct Settings {
  std::optional<model::Mounting> mounting;  ///< none: the plan's
  std::string dmm_range;
  std::string dmm_interval;
  double nplc = 10.0;
  /// Indices in Candidates::resistors, levels and encoders (0 with the plan's own), and their
  /// names ("the plan's" for the plan's own).
  std::size_t resistor = 0, level = 0, encoder = 0;
  std::string resistor_name, level_name, encoder_name;
};

/// A group of the budget's components with one name (every position's ruling error is one),
/// and its standard uncertainty in the coefficient's unit.
struct Component {
  std::string name;
  double std_uncertainty = 0.0;
};

/// One wanted coefficient of a candidate, in its reported unit.
struct Prediction {
  model::Coefficient coefficient = model::Coefficient::k1;
  std::string name;  ///< K1, K0, ...
  std::string unit;  ///< mA/g, µg, ...
  double target = 0.0;
  double u_systematic = 0.0;  ///< once, whatever the runs
  double dof_systematic = 0.0;
  double u_random_run = 0.0;  ///< of one run: instruments, reading noise, the unit's repeatability
  double std_uncertainty = 0.0;  ///< of the mean of the runs
  double coverage_factor = 0.0;
  double expanded = 0.0;
  /// The largest systematic component: what stops the uncertainty falling with more runs.
  Component dominant;
  bool met() const { return expanded <= target; }
};

struct Design {
  Settings settings;
  std::string position_set;  ///< "four-point", "12 equally spaced, fitting K1, K0, ..."
  std::vector<double> positions_deg;
  /// The terms the plan's [fit] asks for (empty: the largest set the positions identify).
  std::vector<model::Coefficient> fit_terms;
  int samples = 1;
  int runs = 1;
  double nominal_output_V = 0.0;  ///< the unit's expected output at +1 g, as the plan states it
  double run_time_s = 0.0;        ///< one run, the cost model's
  double total_time_s = 0.0;
  std::vector<std::string> fitted_terms;  ///< what the analysis fits at these positions
  std::vector<Prediction> predictions;    ///< one per target, in the spec's order
  /// The largest U / target over the targets (<= 1: every target met).
  double worst_ratio() const;
  bool meets_targets() const { return worst_ratio() <= 1.0; }
};

/// A target no candidate meets however many runs it takes.
struct UnreachableTarget {
  model::Coefficient coefficient = model::Coefficient::k1;
  std::string name, unit;
  double target = 0.0;
  double lowest = 0.0;  ///< the lowest U of any candidate with runs without end (systematic part)
  Settings settings;    ///< of that candidate
  std::string position_set;
  Component limiting;   ///< its largest systematic component
  std::string message;  ///< "U(K1) is bounded below by ...", in words
};

struct DesignOptions {
  /// Candidates kept on the Pareto front at most (the cheapest first).
  std::size_t pareto_limit = 40;
  void validate() const;
};

struct DesignResult {
  std::optional<Design> chosen;  ///< the cheapest that meets every target
  /// Time against the worst U / target: each entry cheaper than the next and worse in it.
  std::vector<Design> pareto;
  std::vector<UnreachableTarget> unreachable;
  /// Position sets, ranges and other candidates left out, and why (e.g. "four-point: K3 is not
  /// identified: it folds into K1").
  std::vector<std::string> notes;
  std::size_t candidates = 0;  ///< designs evaluated
  bool usable() const { return chosen.has_value(); }
  std::string reason;  ///< why there is no design, when there is none
};

/// The candidates' plans and predictions, and the cheapest that meets every target. Throws
/// accelcal::Error for a spec whose plan or candidates do not read (naming file, line, key).
DesignResult design_campaign(const DesignSpec& spec, const calibration::Catalogue& catalogue,
                             const DesignOptions& options = {});

/// The plan file of a design: the spec's plan with the chosen settings and a [sequence], which
/// `accelcal run` executes unchanged.
std::string plan_text(const DesignSpec& spec, const Design& d);

/// The plan of a design, read as `run` and the analysis read it.
calibration::Plan design_plan(const DesignSpec& spec, const Design& d,
                              const calibration::Catalogue& catalogue);

/// The positions of a set of `count` (4: the four-point tumble), in degrees.
std::vector<double> position_set(int count);

/// A K1 figure (value, u or U in K1's printed unit, mA/g) in ppm of the unit's expected K1:
/// how targets for K1 are usually set.
double k1_ppm(double value, const DesignSpec& spec);

/// The station time of one run of `positions` (the cost model of docs/design.md).
double run_time_s(const Costs& c, const std::vector<double>& positions_deg, int samples,
                  double nplc);

}  // namespace accelcal::design
