#include "accelcal/instruments/voltmeter.hpp"

#include <fmt/format.h>

#include <cmath>

#include "accelcal/core/check.hpp"
#include "accelcal/instruments/instrument_error.hpp"

namespace accelcal::instruments {

void VoltmeterSettings::validate() const {
  check::positive(range_V, "range_V");
  if (!(nplc >= 0.02 && nplc <= 100.0)) {
    throw Error("nplc must lie in [0.02, 100], got " + format_number(nplc));
  }
  if (samples < 1 || samples > 50000) {
    throw Error("samples must lie in 1..50000, got " + std::to_string(samples));
  }
  if (line_hz != 50.0 && line_hz != 60.0) throw Error("line_hz must be 50 or 60");
}

void ScpiDmm::configure(const VoltmeterSettings& s) {
  s.validate();
  client_.command("*CLS");
  client_.command(fmt::format("CONF:VOLT:DC {}", format_number(s.range_V)));
  client_.command(fmt::format("VOLT:DC:NPLC {}", format_number(s.nplc)));
  client_.command("TRIG:SOUR IMM");
  client_.command(fmt::format("SAMP:COUN {}", s.samples));
  client_.check_errors("after configuration");
  settings_ = s;
}

std::vector<double> ScpiDmm::read() {
  // The readings take samples x NPLC / line frequency; the reply's deadline allows twice that
  // beyond the link's own timeout.
  const double seconds = settings_.samples * settings_.nplc / settings_.line_hz;
  const auto timeout = std::chrono::milliseconds(static_cast<long>(2000.0 * seconds) + 3000);
  const std::string& name = client_.name();
  const int expected = settings_.samples;
  return client_.query_parsed<std::vector<double>>(
      "READ?", timeout, [&name, expected](const std::string& reply) {
        auto v = parse_scpi_readings(reply, name);
        if (static_cast<int>(v.size()) != expected) {
          throw InstrumentError(
              FaultKind::garbled, name,
              fmt::format("READ? gave {} readings, expected {}", v.size(), expected));
        }
        return v;
      });
}

}  // namespace accelcal::instruments
