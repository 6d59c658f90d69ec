// The unit's power supply, for the tests that power-cycle it (turn-on repeatability, warm-up:
// GJB 1037A, IEEE Std 1293-2018 §12.3), and its driver for Keysight E3631A-class bench supplies
// over SCPI: APPL <output>,<V>,<A> and APPL? <output>, OUTP ON|OFF and OUTP?, MEAS:CURR? and
// MEAS:VOLT? <output>, the error queue read after every setting.
#pragma once

#include <string>

#include "accelcal/instruments/scpi_client.hpp"

namespace accelcal::instruments {

struct SupplySettings {
  std::string output = "P25V";  ///< the supply's output (E3631A: P6V, P25V, N25V)
  double voltage_V = 15.0;
  double current_limit_A = 0.1;
  /// Throws accelcal::Error naming the setting: an output name that is empty or holds spaces or
  /// commas, a voltage that is not finite, a current limit that is not positive.
  void validate() const;
};

/// What the supply says it is set to and delivers.
struct SupplyReading {
  double voltage_V = 0.0;
  double current_A = 0.0;
};

class PowerSupply {
 public:
  virtual ~PowerSupply() = default;
  virtual Identification identify() = 0;
  /// Sets the output's voltage and current limit, checks the error queue and reads the setting
  /// back: an error or a mismatch throws InstrumentError (instrument).
  virtual void configure(const SupplySettings& settings) = 0;
  /// Switches the output on or off and reads the state back (a mismatch throws
  /// InstrumentError (instrument)).
  virtual void output(bool on) = 0;
  virtual bool output_on() = 0;
  /// The output's voltage and current as measured.
  virtual SupplyReading measure() = 0;
};

class ScpiSupply final : public PowerSupply {
 public:
  explicit ScpiSupply(ScpiClient& client) : client_(client) {}
  Identification identify() override { return client_.identify(); }
  void configure(const SupplySettings& settings) override;
  void output(bool on) override;
  bool output_on() override;
  SupplyReading measure() override;

 private:
  ScpiClient& client_;
  SupplySettings settings_;
};

}  // namespace accelcal::instruments
