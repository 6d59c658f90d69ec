// A test design's specification: the station (a plan file), the unit to be calibrated, the
// coefficients wanted with their target expanded uncertainty, the settings and instruments the
// design may choose among, what each action costs in station time, and the limits. Format:
// docs/design.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/model/coefficient.hpp"
#include "accelcal/model/static_model.hpp"

namespace accelcal::design {

/// The unit as the lab expects it: its coefficients (they set the readings), its noise and how
/// much it differs from run to run by itself.
struct UnitSpec {
  model::Coefficients coefficients;  ///< SI: A/g, g, g/g², rad
  double white_noise_g = 0.0;        ///< of the indicated acceleration over a 1 s average
  double bias_instability_g = 0.0;   ///< its flicker floor ([IEEE952] annex C): does not average
  double repeatability_k0_g = 0.0;   ///< run to run, a standard deviation
  double repeatability_k1_ppm = 0.0;
  /// A static record of the unit's output on the station (V, read as the station reads it):
  /// its overlapping Allan deviation at octave tau gives a position's noise at its dwell time,
  /// in place of white_noise_ug, bias_instability_ug and the DMM's noise.
  std::string allan_record;
  struct AllanPoint {
    double tau_s;
    double deviation_V;
  };
  std::vector<AllanPoint> allan;
};

/// A wanted coefficient and the expanded uncertainty its result must reach, in the coefficient's
/// reported unit (model::CoefficientInfo::unit).
struct Target {
  model::Coefficient coefficient = model::Coefficient::k1;
  double expanded = 0.0;
  std::string as_given;  ///< as the spec wrote it, e.g. "40 ppm"
};

/// One candidate for one of the plan's instrument tables ([resistor]: how R is known;
/// [level]; [encoder]): the table as plan files write it, under a name of its own.
struct TableOption {
  std::string name;
  std::string toml;      ///< the table's keys, in TOML
  SourceLocation where;  ///< its table in the spec, for messages
};

/// What the design may choose among. Empty lists mean the plan's own setting.
struct Candidates {
  std::vector<model::Mounting> mountings;  ///< which axis lies along the head's
  std::vector<std::string> dmm_ranges;     ///< of the plan's DMM, its dcv function
  std::vector<std::string> dmm_intervals;  ///< calibration intervals of its specifications
  std::vector<double> nplc;                ///< empty: the plan's [dmm] nplc, else 10
  /// 4: the four-point tumble; N >= 8: N equally spaced positions (least squares).
  std::vector<int> position_counts{4};
  std::vector<int> samples{10};  ///< readings per position
  int max_runs = 20;
  std::vector<TableOption> resistors;
  std::vector<TableOption> levels;
  std::vector<TableOption> encoders;
  double dmm_noise_V_at_1plc = 0.0;  ///< the DMM's reading noise; falls as 1/sqrt(NPLC)
  SourceLocation where;              ///< the [candidates] table in the spec, for messages
};

/// Station time of each action ([costs]).
struct Costs {
  double run_setup_s = 60.0;  ///< mounting check, level reading, start of a run
  double head_rate_deg_per_s = 30.0;
  double head_settle_s = 6.0;        ///< from arrival until the head reports settled
  double settle_s = 5.0;             ///< the plan's wait after that (the sequence's settle_s)
  double reading_overhead_s = 0.02;  ///< per reading beyond its integration time
  double line_hz = 50.0;             ///< an NPLC's length is 1 / line_hz
};

struct Limits {
  std::optional<double> max_time_s;  ///< the whole campaign's
  double angle_step_deg = 0.0;       ///< the head's angles are multiples of this; 0: any
};

struct DesignSpec {
  std::string file;
  std::string title;
  std::string plan_file;  ///< as resolved against the spec's directory
  std::string plan_text;
  std::string unit_serial = "001";
  UnitSpec unit;
  std::vector<Target> targets;  ///< in Coefficient order
  Candidates candidates;
  Costs costs;
  Limits limits;
};

/// Reads a spec; the plan it names is read too (relative to the spec's directory). Throws
/// accelcal::Error naming the file, line and key of anything malformed.
DesignSpec read_design_spec(const std::string& path);
/// The same from text; `directory` resolves the plan's path.
DesignSpec parse_design_spec(const std::string& text, const std::string& file,
                             const std::string& directory);

}  // namespace accelcal::design
