#include "accelcal/instruments/sensors.hpp"

#include <fmt/format.h>

#include <cmath>

#include "accelcal/instruments/instrument_error.hpp"

namespace accelcal::instruments {

void ValueQuery::validate(const std::string& what) const {
  if (query.empty()) throw Error(what + ": the query is empty");
  const std::regex r = compile_reply_pattern(reply, what + ": reply");
  if (r.mark_count() < 1) {
    throw Error(what + ": reply must capture the value in a group, e.g. '([-+0-9.eE]+)'");
  }
  if (!std::isfinite(scale) || scale == 0.0)
    throw Error(what + ": scale must be a finite non-zero number");
}

QueriedValue::QueriedValue(ScpiClient& client, ValueQuery q)
    : client_(client), q_(std::move(q)), reply_(compile_reply_pattern(q_.reply, "reply")) {}

double QueriedValue::read() {
  return client_.query_parsed<double>(
      q_.query, std::chrono::milliseconds(3000), [this](const std::string& reply) {
        std::smatch m;
        if (reply.size() > kMaxPatternReply || !std::regex_match(reply, m, reply_)) {
          throw InstrumentError(FaultKind::garbled, client_.name(),
                                q_.query + ": reply " + quoted_reply(reply) + " (" +
                                    std::to_string(reply.size()) +
                                    " bytes) does not match the station file's pattern");
        }
        return parse_scpi_number(m[1].str(), client_.name()) * q_.scale;
      });
}

Chamber::Chamber(ScpiClient& client, std::string set_command, QueriedValue temperature)
    : client_(client), set_command_(std::move(set_command)), temperature_(std::move(temperature)) {
  if (set_command_.find("{value}") == std::string::npos) {
    throw Error("chamber set_command must contain {value}, got '" + set_command_ + "'");
  }
}

void Chamber::set_point_C(double c) {
  if (!std::isfinite(c)) throw Error("chamber: the set point is not a finite number");
  std::string cmd = set_command_;
  cmd.replace(cmd.find("{value}"), 7, fmt::format("{:.3f}", c));
  client_.command(cmd);
}

double SimulatedClock::now_s() {
  return client_.query_parsed<double>(
      "SIM:TIME?", std::chrono::milliseconds(3000),
      [this](const std::string& reply) { return parse_scpi_number(reply, client_.name()); });
}

void SimulatedClock::move_to_s(double t_s) {
  if (!std::isfinite(t_s) || t_s < 0.0) {
    throw Error("simulated clock: the time to move to is not a finite number of seconds >= 0");
  }
  // 17 digits: the station holds the very double sent, and a repeat of the command on a
  // reconnect leaves it there.
  client_.command(fmt::format("SIM:TIME {:.17g}", t_s));
  const double now = now_s();
  if (now != t_s) {
    throw InstrumentError(FaultKind::instrument, client_.name(),
                          fmt::format("the simulated station's clock reads {:.17g} s after it "
                                      "was moved to {:.17g} s: another client moves it, or it "
                                      "runs with the wall clock ([simulator] clock)",
                                      now, t_s));
  }
}

}  // namespace accelcal::instruments
