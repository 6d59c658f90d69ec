// The plan's [sequence] table: the unit, the positions and their order, the settling wait, the
// samples per position and the number of runs (docs/plan-file.md); and the steps it expands
// to, the same every time it is read, so that a resumed run knows which step comes next.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/model/static_model.hpp"

namespace accelcal::calibration {

enum class Order { forward, reverse, both };

struct Sequence {
  std::string unit;
  std::vector<double> positions_deg;
  Order order = Order::forward;
  model::Mounting mounting = model::Mounting::output_axis_along_head;
  /// Wait after the head reports settled, s (of the station's clock: a simulated station with
  /// time_scale 100 waits a hundredth of it).
  double settle_s = 2.0;
  int samples = 10;  ///< readings per position (one READ?)
  int runs = 1;
  /// Chamber set points, degC, each soaked before its runs; empty: no chamber (the room's).
  std::vector<double> temperatures_C;
  /// The plan's [turn_on]: each run after a power cycle of the unit (turn-on repeatability).
  struct TurnOn {
    double cool_down_s = 600.0;  ///< off before each turn-on (station clock)
    double stabilise_s = 300.0;  ///< on before the run's first reading
  };
  std::optional<TurnOn> turn_on;
  /// The plan's [warm_up]: each run a record of the output at positions_deg[0] from a turn-on.
  struct WarmUp {
    double cool_down_s = 600.0;  ///< off before the turn-on (station clock)
    double duration_s = 3600.0;  ///< the record's length from the turn-on
    double interval_s = 10.0;    ///< between readings
    double band_g = 0.0;         ///< the band about the final value the output must stay within
  };
  std::optional<WarmUp> warm_up;
  /// The plan's [bias_stability]: each run a record of the output at positions_deg[0].
  struct BiasStability {
    double duration_s = 3600.0;
    double interval_s = 1.0;
    double average_s = 10.0;  ///< the averaging time: a whole number of intervals
    double warm_up_s = 0.0;   ///< the unit on this long before the record starts
  };
  std::optional<BiasStability> bias_stability;
  /// The plan's [threshold]: small steps of the input about each of inputs_g, made by tilting
  /// the head (docs/test-programme.md).
  struct Threshold {
    std::vector<double> inputs_g{0.0, 0.98};
    std::vector<double> steps_g;  ///< ascending, each > 0
    double fraction = 0.5;        ///< of the expected output change a step must give
    int cycles = 3;               ///< base and stepped positions alternated this many times
    double warm_up_s = 0.0;       ///< the unit on this long before the first step
  };
  std::optional<Threshold> threshold;
};

/// A record test's readings are taken at fixed times, not after a move and a settle.
inline bool is_record(const Sequence& s) {
  return s.warm_up || s.bias_stability;
}
/// The record's interval between readings, s; 0 for a plan that is not a record.
double record_interval_s(const Sequence& s);
/// How long the unit is left on before the first reading a start or resume takes, s (a
/// bias stability or threshold test's warm_up_s).
inline double warm_up_before_s(const Sequence& s) {
  if (s.bias_stability) return s.bias_stability->warm_up_s;
  if (s.threshold) return s.threshold->warm_up_s;
  return 0.0;
}
/// Each run begins with a power cycle of the unit ([turn_on] and [warm_up] plans).
inline bool powers_per_run(const Sequence& s) {
  return s.turn_on || s.warm_up;
}

/// One position of a threshold test: the head at the angle whose input along IA is
/// input_g (+ step_g when stepped), g sin(angle).
struct ThresholdPoint {
  std::size_t input = 0;  ///< index in Threshold::inputs_g
  std::size_t step = 0;   ///< index in Threshold::steps_g
  bool stepped = false;
  double angle_deg = 0.0;
};
/// The positions of one run of a threshold test, in order: for each input and each step size,
/// the base and the stepped position alternated `cycles` times, ending at the base.
std::vector<ThresholdPoint> threshold_points(const Sequence::Threshold& t);

struct Step {
  long index = 0;   ///< 0-based, over the whole plan
  long repeat = 1;  ///< the run number, 1-based, counting on from one temperature to the next
  double angle_deg = 0.0;
  model::Direction direction = model::Direction::forward;
  std::optional<double> set_C;  ///< the chamber set point of this step, if the plan has one
  /// A record's reading: its time from the run's start (a warm-up's turn-on), station seconds.
  std::optional<double> due_s;
};

/// Reads [sequence] from a plan (throws accelcal::Error naming file, line, key).
Sequence parse_sequence(const std::string& plan_text, const std::string& file);
Sequence read_sequence(const std::string& plan_path);

/// At each temperature (or once without), each run visits the positions forward, in reverse,
/// or forward then in reverse; a record's run is its readings at positions_deg[0], due one
/// interval apart; a threshold test's run its threshold_points.
std::vector<Step> expand(const Sequence& s);

}  // namespace accelcal::calibration
