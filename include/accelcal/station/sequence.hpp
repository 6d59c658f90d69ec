// The plan's [sequence] table: the unit, the positions and their order, the settling wait, the
// samples per position and the number of runs (docs/plan-file.md); and the steps it expands
// to, the same every time it is read, so that a resumed run knows which step comes next.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace accelcal::station {

enum class Order { forward, reverse, both };

struct Sequence {
  std::string unit;
  std::vector<double> positions_deg;
  Order order = Order::forward;
  std::string mounting = "oa";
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
};

struct Step {
  long index = 0;   ///< 0-based, over the whole plan
  long repeat = 1;  ///< the run number, 1-based, counting on from one temperature to the next
  double angle_deg = 0.0;
  std::string direction;        ///< forward or reverse
  std::optional<double> set_C;  ///< the chamber set point of this step, if the plan has one
};

/// Reads [sequence] from a plan (throws accelcal::Error naming file, line, key).
Sequence parse_sequence(const std::string& plan_text, const std::string& file);
Sequence read_sequence(const std::string& plan_path);

/// At each temperature (or once without), each run visits the positions forward, in reverse,
/// or forward then in reverse.
std::vector<Step> expand(const Sequence& s);

}  // namespace accelcal::station
