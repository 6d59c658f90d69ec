// The dividing head, and a driver for the vendor ASCII protocols heads speak: the commands,
// reply patterns and terminators come from the station file (docs/station-file.md), so that a
// new head is configured, not coded.
#pragma once

#include <chrono>
#include <memory>
#include <regex>
#include <string>

#include "accelcal/instruments/scpi_client.hpp"

namespace accelcal::instruments {

class Positioner {
 public:
  virtual ~Positioner() = default;
  /// Starts a move to the indexing angle (deg).
  virtual void move_to(double angle_deg) = 0;
  /// The head's reading of its angle, deg.
  virtual double position_deg() = 0;
  /// Whether the head reports the last move finished and settled.
  virtual bool settled() = 0;
};

/// A head's protocol. `{angle}` in move_command is replaced by the angle with `angle_decimals`
/// decimals. Each pattern is a regular expression (ECMAScript) matched against the whole reply;
/// position_reply captures the angle in its first group.
struct PositionerProtocol {
  std::string move_command = "MOVE {angle}";
  int angle_decimals = 4;
  std::string move_reply;  ///< expected acknowledgement of a move; empty: none is sent
  std::string position_query = "POS?";
  std::string position_reply = "POS ([-+0-9.eE]+)";
  std::string settled_query = "STAT?";
  std::string settled_reply = "READY";   ///< matches: settled
  std::string busy_reply = "BUSY";       ///< matches: still moving
  std::string error_reply = "ERR (.*)";  ///< matches: the head reports an error (group 1)
  void validate() const;
};

class AsciiPositioner final : public Positioner {
 public:
  AsciiPositioner(ScpiClient& client, PositionerProtocol protocol);
  void move_to(double angle_deg) override;
  double position_deg() override;
  bool settled() override;

 private:
  std::string checked(const std::string& reply, const std::regex& expected, const std::string& what,
                      std::smatch* match);

  ScpiClient& client_;
  PositionerProtocol protocol_;
  std::regex move_reply_, position_reply_, settled_reply_, busy_reply_, error_reply_;
};

}  // namespace accelcal::instruments
