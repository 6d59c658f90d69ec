#include "accelcal/instruments/positioner.hpp"

#include <fmt/format.h>

#include <cmath>

#include "accelcal/instruments/instrument_error.hpp"

namespace accelcal::instruments {

namespace {

std::regex compile(const std::string& pattern, const char* key) {
  return compile_reply_pattern(pattern, std::string("positioner ") + key);
}

}  // namespace

void PositionerProtocol::validate() const {
  if (move_command.find("{angle}") == std::string::npos) {
    throw Error("positioner move_command must contain {angle}, got '" + move_command + "'");
  }
  if (angle_decimals < 0 || angle_decimals > 9) {
    throw Error("positioner angle_decimals must lie in 0..9");
  }
  if (position_query.empty() || settled_query.empty()) {
    throw Error("positioner position_query and settled_query must not be empty");
  }
  const std::regex r = compile(position_reply, "position_reply");
  if (r.mark_count() < 1) {
    throw Error(
        "positioner position_reply must capture the angle in a group, e.g. "
        "'POS ([-+0-9.eE]+)'; got '" +
        position_reply + "'");
  }
  for (const auto& [p, key] :
       {std::pair{&move_reply, "move_reply"}, std::pair{&settled_reply, "settled_reply"},
        std::pair{&busy_reply, "busy_reply"}, std::pair{&error_reply, "error_reply"}}) {
    compile(*p, key);
  }
}

AsciiPositioner::AsciiPositioner(ScpiClient& client, PositionerProtocol protocol)
    : client_(client), protocol_(std::move(protocol)) {
  protocol_.validate();
  move_reply_ = compile(protocol_.move_reply, "move_reply");
  position_reply_ = compile(protocol_.position_reply, "position_reply");
  settled_reply_ = compile(protocol_.settled_reply, "settled_reply");
  busy_reply_ = compile(protocol_.busy_reply, "busy_reply");
  error_reply_ = compile(protocol_.error_reply, "error_reply");
}

std::string AsciiPositioner::checked(const std::string& reply, const std::regex& expected,
                                     const std::string& what, std::smatch* match) {
  std::smatch m;
  if (reply.size() > kMaxPatternReply) {
    throw InstrumentError(FaultKind::garbled, client_.name(),
                          what + ": a reply of " + std::to_string(reply.size()) +
                              " bytes, longer than a head sends (" +
                              std::to_string(kMaxPatternReply) +
                              " at most): " + quoted_reply(reply));
  }
  if (!protocol_.error_reply.empty() && std::regex_match(reply, m, error_reply_)) {
    throw InstrumentError(
        FaultKind::instrument, client_.name(),
        what + ": the head reports " + quoted_reply(m.size() > 1 ? m[1].str() : reply));
  }
  if (!std::regex_match(reply, m, expected)) {
    throw InstrumentError(
        FaultKind::garbled, client_.name(),
        what + ": reply " + quoted_reply(reply) + " does not match the station file's pattern");
  }
  if (match != nullptr) *match = m;
  return reply;
}

void AsciiPositioner::move_to(double angle_deg) {
  if (!std::isfinite(angle_deg)) throw Error("positioner: the angle is not a finite number");
  std::string cmd = protocol_.move_command;
  cmd.replace(cmd.find("{angle}"), 7, fmt::format("{:.{}f}", angle_deg, protocol_.angle_decimals));
  if (protocol_.move_reply.empty()) {
    client_.command(cmd);
    return;
  }
  client_.query_parsed<std::string>(
      cmd, std::chrono::milliseconds(3000),
      [this](const std::string& reply) { return checked(reply, move_reply_, "move", nullptr); });
}

double AsciiPositioner::position_deg() {
  return client_.query_parsed<double>(protocol_.position_query, std::chrono::milliseconds(3000),
                                      [this](const std::string& reply) {
                                        std::smatch m;
                                        checked(reply, position_reply_, "position", &m);
                                        return parse_scpi_number(m[1].str(), client_.name());
                                      });
}

bool AsciiPositioner::settled() {
  return client_.query_parsed<bool>(
      protocol_.settled_query, std::chrono::milliseconds(3000), [this](const std::string& reply) {
        std::smatch m;
        if (reply.size() <= kMaxPatternReply && std::regex_match(reply, m, busy_reply_))
          return false;
        checked(reply, settled_reply_, "settled", nullptr);
        return true;
      });
}

}  // namespace accelcal::instruments
