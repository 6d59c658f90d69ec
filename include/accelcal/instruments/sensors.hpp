// The station's other instruments: the base level (tilt), the thermometer and the temperature
// chamber. Their protocols are as varied as dividing heads', so one driver serves them all,
// configured by a query, a reply pattern capturing the value, and the value's unit factor.
#pragma once

#include <regex>
#include <string>

#include "accelcal/instruments/scpi_client.hpp"

namespace accelcal::instruments {

/// How to read one value: send `query`, match the whole reply against `reply` (ECMAScript; group
/// 1 is the number), multiply by `scale` (e.g. 4.8481e-6 for a level reading in arcsec to rad).
struct ValueQuery {
  std::string query;
  std::string reply = "([-+0-9.eE]+)";
  double scale = 1.0;
  void validate(const std::string& what) const;
};

class QueriedValue {
 public:
  QueriedValue(ScpiClient& client, ValueQuery q);
  /// The value in the unit `scale` converts to. Throws InstrumentError (garbled) for a reply
  /// that does not match, (out_of_range) for an overload.
  double read();

 private:
  ScpiClient& client_;
  ValueQuery q_;
  std::regex reply_;
};

class Level {
 public:
  explicit Level(QueriedValue v) : v_(std::move(v)) {}
  double tilt_rad() { return v_.read(); }

 private:
  QueriedValue v_;
};

class Thermometer {
 public:
  explicit Thermometer(QueriedValue v) : v_(std::move(v)) {}
  double temperature_C() { return v_.read(); }

 private:
  QueriedValue v_;
};

/// A chamber: `set_command` with {value} replaced by the set point in degC; its temperature
/// read as a QueriedValue.
class Chamber {
 public:
  Chamber(ScpiClient& client, std::string set_command, QueriedValue temperature);
  void set_point_C(double c);
  double temperature_C() { return temperature_.read(); }

 private:
  ScpiClient& client_;
  std::string set_command_;
  QueriedValue temperature_;
};

/// The simulated station's clock where it moves only by commands ([simulator] clock =
/// "commands", docs/station-file.md): the run that drives the station lets its waits pass on
/// it, so that the station's state depends on what it was told and not on the host's timing.
class SimulatedClock {
 public:
  explicit SimulatedClock(ScpiClient& client) : client_(client) {}
  /// The station's time, simulated seconds since it started (SIM:TIME?).
  double now_s();
  /// Moves the clock to `t_s` (SIM:TIME) and reads it back; a clock that does not reach it
  /// (another client moved it on, or it runs with the wall clock) is an InstrumentError.
  void move_to_s(double t_s);

 private:
  ScpiClient& client_;
};

}  // namespace accelcal::instruments
