// The voltmeter of a tumble station, and its driver for 34401A/34461A-class DMMs over SCPI.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "accelcal/instruments/scpi_client.hpp"

namespace accelcal::instruments {

struct VoltmeterSettings {
  double range_V = 1.0;   ///< DC voltage range, V (the instrument's nearest range at or above)
  double nplc = 10.0;     ///< integration time in power-line cycles
  int samples = 1;        ///< readings per READ?
  double line_hz = 50.0;  ///< power line frequency, for the reading time
  void validate() const;
};

/// The configuration as the instrument reports it.
struct ActiveSettings {
  double range_V = 0.0;
  double nplc = 0.0;
};

class Voltmeter {
 public:
  virtual ~Voltmeter() = default;
  virtual Identification identify() = 0;
  /// Sets DC volts, range, NPLC and sample count, checks the error queue, and reads the
  /// configuration back: a mismatch throws InstrumentError (instrument).
  virtual void configure(const VoltmeterSettings& settings) = 0;
  /// `samples` readings, V. Throws InstrumentError on overload, garbage or a wrong count.
  virtual std::vector<double> read() = 0;
  /// The range and integration time the last read() was taken with, as read back.
  virtual ActiveSettings active() const = 0;
};

/// `CONF:VOLT:DC <range>; VOLT:DC:NPLC <n>; TRIG:SOUR IMM; SAMP:COUN <n>`; then CONF?,
/// VOLT:DC:NPLC?, TRIG:SOUR? and SAMP:COUN? read back; READ?. After the link was reopened (the
/// instrument may have been power-cycled, and be at its defaults) the configuration is sent
/// and read back again before the next reading, and a reading during which the link was
/// reopened is taken again.
class ScpiDmm final : public Voltmeter {
 public:
  explicit ScpiDmm(ScpiClient& client) : client_(client) {}
  Identification identify() override { return client_.identify(); }
  void configure(const VoltmeterSettings& settings) override;
  std::vector<double> read() override;
  ActiveSettings active() const override { return active_; }

 private:
  /// Sends the settings and reads them back until no reconnect came in between.
  void apply();
  ActiveSettings read_back();
  std::vector<double> read_once();

  ScpiClient& client_;
  VoltmeterSettings settings_;
  bool configured_ = false;
  int link_generation_ = -1;    ///< client_.faults_recovered() when the settings were verified
  ActiveSettings active_;       ///< as read back
  double first_range_V_ = 0.0;  ///< the range the instrument chose at the first configuration
};

}  // namespace accelcal::instruments
