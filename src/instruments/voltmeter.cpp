#include "accelcal/instruments/voltmeter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "accelcal/core/check.hpp"
#include "accelcal/core/text.hpp"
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

namespace {

// CONF? of a 34401A/34461A: "VOLT +1.000000E+00,+3.000000E-06" (function, range, resolution),
// with the quotes. Returns the function and the range.
std::pair<std::string, double> parse_conf(const std::string& reply, const std::string& name) {
  std::string t = reply;
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
  const auto space = t.find(' ');
  if (space == std::string::npos || t.size() > kMaxPatternReply) {
    throw InstrumentError(
        FaultKind::garbled, name,
        "CONF? should answer \"VOLT <range>,<resolution>\", got " + quoted_reply(reply));
  }
  const std::string rest = t.substr(space + 1);
  return {t.substr(0, space), parse_scpi_number(rest.substr(0, rest.find(',')), name)};
}

// Thrown out of a reply's parser when the link was reopened since the settings were verified.
struct LinkReopened {};

bool same(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

}  // namespace

void ScpiDmm::configure(const VoltmeterSettings& s) {
  s.validate();
  settings_ = s;
  configured_ = true;
  first_range_V_ = 0.0;
  apply();
}

void ScpiDmm::apply() {
  // A reconnect while the settings are sent or read back leaves them unproven: again, within
  // bounds (each reconnect already cost the link its own retries).
  for (int attempt = 0; attempt < 3; ++attempt) {
    const int generation = client_.faults_recovered();
    client_.command("*CLS");
    client_.command(fmt::format("CONF:VOLT:DC {}", format_number(settings_.range_V)));
    client_.command(fmt::format("VOLT:DC:NPLC {}", format_number(settings_.nplc)));
    client_.command("TRIG:SOUR IMM");
    client_.command(fmt::format("SAMP:COUN {}", settings_.samples));
    client_.check_errors("after configuration");
    const ActiveSettings got = read_back();
    if (client_.faults_recovered() == generation) {
      active_ = got;
      link_generation_ = generation;
      return;
    }
  }
  throw InstrumentError(FaultKind::disconnected, client_.name(),
                        "the link was reopened every time the configuration was sent and read "
                        "back (3 times): the settings cannot be verified");
}

ActiveSettings ScpiDmm::read_back() {
  const std::string& name = client_.name();
  const auto [function, range] = parse_conf(client_.query("CONF?"), name);
  const double nplc = parse_scpi_number(client_.query("VOLT:DC:NPLC?"), name);
  const std::string trigger = client_.query("TRIG:SOUR?");
  const double count = parse_scpi_number(client_.query("SAMP:COUN?"), name);
  std::string wrong;
  auto add = [&wrong](const std::string& w) { wrong += (wrong.empty() ? "" : "; ") + w; };
  if (function != "VOLT" && function != "VOLT:DC") {
    add("function " + text::printable(function) + ", the station file's DC volts (VOLT)");
  }
  // The instrument takes its nearest range at or above the one asked for, which with ranges a
  // decade apart lies below ten times it; after that, the same range every time (another one
  // is not what the budget was computed for).
  if (range < settings_.range_V * (1.0 - 1e-9) ||
      range >= 10.0 * settings_.range_V * (1.0 - 1e-9) ||
      (first_range_V_ > 0.0 && !same(range, first_range_V_))) {
    add(fmt::format("range {} V, the station file's range_V = {} V", format_number(range),
                    format_number(first_range_V_ > 0.0 ? first_range_V_ : settings_.range_V)));
  }
  if (!same(nplc, settings_.nplc)) {
    add(fmt::format("NPLC {}, the station file's nplc = {}", format_number(nplc),
                    format_number(settings_.nplc)));
  }
  if (trigger != "IMM" && trigger != "IMMEDIATE") {
    add("trigger source " + quoted_reply(trigger) + ", IMM");
  }
  if (!same(count, settings_.samples)) {
    add(fmt::format("sample count {}, the plan's samples = {}", format_number(count),
                    settings_.samples));
  }
  if (!wrong.empty()) {
    throw InstrumentError(FaultKind::instrument, name,
                          "the configuration read back is not the one sent: " + wrong);
  }
  if (first_range_V_ == 0.0) first_range_V_ = range;
  return {range, nplc};
}

std::vector<double> ScpiDmm::read() {
  if (!configured_) throw Error("the DMM is read before it is configured");
  // Each attempt follows a fault the link rode through; several may come close together.
  constexpr int kAttempts = 5;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    if (client_.faults_recovered() != link_generation_) apply();
    try {
      return read_once();
    } catch (const LinkReopened&) {
      // The link was reopened while reading: the reply would come from an instrument whose
      // settings have not been verified since (it may have been restarted at its defaults).
      // Configure again and read again.
    }
  }
  throw InstrumentError(
      FaultKind::disconnected, client_.name(),
      fmt::format("the link was reopened during each of {} readings: none is kept", kAttempts));
}

std::vector<double> ScpiDmm::read_once() {
  // The readings take samples x NPLC / line frequency; the reply's deadline allows twice that
  // beyond the link's own timeout.
  const double seconds = settings_.samples * settings_.nplc / settings_.line_hz;
  const auto timeout = std::chrono::milliseconds(static_cast<long>(2000.0 * seconds) + 3000);
  const std::string& name = client_.name();
  const int expected = settings_.samples;
  return client_.query_parsed<std::vector<double>>(
      "READ?", timeout, [this, &name, expected](const std::string& reply) {
        if (client_.faults_recovered() != link_generation_) throw LinkReopened{};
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
