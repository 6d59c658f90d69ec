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

class Voltmeter {
 public:
  virtual ~Voltmeter() = default;
  virtual Identification identify() = 0;
  /// Sets DC volts, range, NPLC and sample count, then checks the error queue.
  virtual void configure(const VoltmeterSettings& settings) = 0;
  /// `samples` readings, V. Throws InstrumentError on overload, garbage or a wrong count.
  virtual std::vector<double> read() = 0;
};

/// CONF:VOLT:DC <range>; VOLT:DC:NPLC <n>; TRIG:SOUR IMM; SAMP:COUN <n>; READ?.
class ScpiDmm final : public Voltmeter {
 public:
  explicit ScpiDmm(ScpiClient& client) : client_(client) {}
  Identification identify() override { return client_.identify(); }
  void configure(const VoltmeterSettings& settings) override;
  std::vector<double> read() override;

 private:
  ScpiClient& client_;
  VoltmeterSettings settings_;
};

}  // namespace accelcal::instruments
