#include "accelcal/instruments/power_supply.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "accelcal/core/check.hpp"
#include "accelcal/instruments/instrument_error.hpp"

namespace accelcal::instruments {

void SupplySettings::validate() const {
  if (output.empty() || output.find_first_of(" ,;\t\r\n") != std::string::npos) {
    throw Error("the supply's output must be one word such as P25V, got '" + output + "'");
  }
  if (!std::isfinite(voltage_V)) throw Error("voltage_V must be a finite number");
  check::positive(current_limit_A, "current_limit_A");
}

namespace {

// APPL? <output> of an E3631A: "+15.000000,+0.100000", with the quotes.
std::pair<double, double> parse_applied(const std::string& reply, const std::string& name) {
  std::string t = reply;
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
  const auto comma = t.find(',');
  if (comma == std::string::npos || t.size() > kMaxPatternReply) {
    throw InstrumentError(FaultKind::garbled, name,
                          "APPL? should answer \"<volts>,<amps>\", got " + quoted_reply(reply));
  }
  return {parse_scpi_number(t.substr(0, comma), name),
          parse_scpi_number(t.substr(comma + 1), name)};
}

// Within the supply's setting resolution (an E3631A's is 1 mV and 0.1 mA; its reply has six
// decimals).
bool close_to(double a, double b, double resolution) {
  return std::abs(a - b) <= resolution;
}

}  // namespace

void ScpiSupply::configure(const SupplySettings& s) {
  s.validate();
  settings_ = s;
  client_.command(fmt::format("APPL {},{:.6f},{:.6f}", s.output, s.voltage_V, s.current_limit_A));
  client_.check_errors(fmt::format("after APPL {} (voltage {} V, current limit {} A)", s.output,
                                   s.voltage_V, s.current_limit_A));
  const std::function<std::pair<double, double>(const std::string&)> parse =
      [this](const std::string& reply) { return parse_applied(reply, client_.name()); };
  const auto [volts, amps] = client_.query_parsed("APPL? " + s.output, client_.timeout(), parse);
  if (!close_to(volts, s.voltage_V, 1.5e-3) || !close_to(amps, s.current_limit_A, 1.5e-4)) {
    throw InstrumentError(FaultKind::instrument, client_.name(),
                          fmt::format("{} set to {} V and {} A reads back {} V and {} A", s.output,
                                      s.voltage_V, s.current_limit_A, volts, amps));
  }
}

void ScpiSupply::output(bool on) {
  client_.command(on ? "OUTP ON" : "OUTP OFF");
  client_.check_errors(on ? "after OUTP ON" : "after OUTP OFF");
  if (output_on() != on) {
    throw InstrumentError(FaultKind::instrument, client_.name(),
                          fmt::format("the output was switched {} but OUTP? says it is {}",
                                      on ? "on" : "off", on ? "off" : "on"));
  }
}

bool ScpiSupply::output_on() {
  const std::function<bool(const std::string&)> parse = [this](const std::string& reply) {
    const double v = parse_scpi_number(reply, client_.name());
    if (v != 0.0 && v != 1.0) {
      throw InstrumentError(FaultKind::garbled, client_.name(),
                            "OUTP? should answer 0 or 1, got " + quoted_reply(reply));
    }
    return v == 1.0;
  };
  return client_.query_parsed("OUTP?", client_.timeout(), parse);
}

SupplyReading ScpiSupply::measure() {
  const std::function<double(const std::string&)> parse = [this](const std::string& reply) {
    return parse_scpi_number(reply, client_.name());
  };
  SupplyReading r;
  r.voltage_V = client_.query_parsed("MEAS:VOLT? " + settings_.output, client_.timeout(), parse);
  r.current_A = client_.query_parsed("MEAS:CURR? " + settings_.output, client_.timeout(), parse);
  return r;
}

}  // namespace accelcal::instruments
