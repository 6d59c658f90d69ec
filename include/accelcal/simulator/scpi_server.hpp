// The simulated station's instruments on TCP, bound to 127.0.0.1 only: the DMM speaks SCPI
// (a 34401A's subset: *IDN?, *RST, *CLS, CONF:VOLT:DC, VOLT:DC:NPLC, TRIG:SOUR, SAMP:COUN, READ?,
// MEAS:VOLT:DC?, SYST:ERR?, and the queries CONF?, VOLT:DC:RANG?, VOLT:DC:NPLC?, TRIG:SOUR?,
// SAMP:COUN?) and the dividing head the default ASCII protocol of
// accelcal::instruments::PositionerProtocol (MOVE <deg>, POS?, STAT?), and on the same port the
// level (TILT?, in urad), the chamber (TEMP?, TEMP:SET <degC>) and the unit's power supply (an
// E3631A's APPL, OUTP, MEAS:VOLT?, MEAS:CURR?, SYST:ERR?). Faults can be injected
// once per link: a dropped connection, a stalled reply, a garbled reply.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "accelcal/simulator/station_sim.hpp"

namespace accelcal::simulator {

struct FaultPlan {
  std::size_t drop_at = 0;   ///< close the link instead of sending reply number n (0: never)
  std::size_t stall_at = 0;  ///< delay reply number n by `stall` (0: never)
  std::chrono::milliseconds stall{0};
  std::size_t garbage_at = 0;  ///< send garbage instead of reply number n (0: never)
};

/// The DMM's command interpreter: the reply to a line, if the line asks for one.
class DmmEmulator {
 public:
  static constexpr std::size_t kErrorQueueLength = 20;  ///< as a 34401A's
  explicit DmmEmulator(StationSim& station) : station_(station) {}
  std::optional<std::string> handle(const std::string& line);

 private:
  void push_error(std::string error);

  StationSim& station_;
  std::mutex mutex_;
  double range_V_ = 10.0;
  double nplc_ = 10.0;
  int samples_ = 1;
  std::string trigger_ = "IMM";
  std::vector<std::string> errors_;
};

/// The unit's power supply, an E3631A's subset: `APPL <output>,<V>[,<A>]`, `APPL? <output>`,
/// OUTP ON|OFF|1|0, OUTP?, MEAS:VOLT? and `MEAS:CURR? [<output>]`, SYST:ERR?, *CLS, *RST. An
/// output name other than P6V, P25V or N25V, or a value beyond its ratings, is an error in the
/// queue (-224 "Illegal parameter value", -222 "Data out of range"), as on the instrument.
class SupplyEmulator {
 public:
  static constexpr std::size_t kErrorQueueLength = 20;
  explicit SupplyEmulator(StationSim& station);
  /// Whether `header` (normalised, e.g. "MEAS:CURR?") is one of the supply's.
  static bool handles(const std::string& header);
  std::optional<std::string> handle(const std::string& line);

 private:
  struct Output {
    double max_V, max_A;  ///< the rating; N25V's voltage is negative, down to -max_V
    double set_V = 0.0, limit_A = 0.0;
  };
  void push_error(std::string error);
  Output* output_named(const std::string& name);

  StationSim& station_;
  std::mutex mutex_;
  std::vector<std::pair<std::string, Output>> outputs_;
  std::string selected_ = "P25V";  ///< the output MEAS? reads without one named
  std::vector<std::string> errors_;
};

/// The dividing head's controller; on the simulated station the level, the chamber and the
/// unit's power supply answer on its port too (the supply's *IDN? is the controller's).
class HeadEmulator {
 public:
  explicit HeadEmulator(StationSim& station) : station_(station), supply_(station) {}
  std::optional<std::string> handle(const std::string& line);

 private:
  std::optional<std::string> clock(const std::string& header, const std::string& args);

  StationSim& station_;
  SupplyEmulator supply_;
};

/// Served on 127.0.0.1 like a LAN instrument, and bounded like one: at most kMaxClients
/// connections at once (more are closed at once), lines of at most kMaxLineBytes, a client that
/// never reads cannot hold up stop(), and the threads of closed connections are reclaimed.
class SimServer {
 public:
  static constexpr std::size_t kMaxClients = 16;
  static constexpr std::size_t kMaxLineBytes = 64 * 1024;

  /// Port 0 takes a free port (see dmm_port(), head_port()).
  SimServer(StationSim& station, int dmm_port, int head_port, FaultPlan dmm_faults = {},
            FaultPlan head_faults = {});
  ~SimServer();
  SimServer(const SimServer&) = delete;
  SimServer& operator=(const SimServer&) = delete;

  int dmm_port() const { return dmm_.port; }
  int head_port() const { return head_.port; }
  /// Connections being served now.
  std::size_t connections();
  void stop();
  /// Serves until `stop_flag` is set or `duration_s` has passed (inf, or anything past a
  /// century: until stopped), looking at the flag every 50 ms, then stops.
  void serve_until(const std::atomic<bool>& stop_flag, double duration_s);

 private:
  struct Listener {
    int fd = -1;
    int port = 0;
    FaultPlan faults;
    std::atomic<std::size_t> replies{0};
    std::thread thread;
  };
  void listen_on(Listener& l, int port);
  void accept_loop(Listener& l, bool dmm);
  void serve(int fd, Listener& l, bool dmm);
  bool send_all(int fd, const std::string& data);
  void reap_finished();

  struct Connection {
    std::thread thread;
    std::shared_ptr<std::atomic<bool>> done;
  };

  DmmEmulator dmm_emulator_;
  HeadEmulator head_emulator_;
  Listener dmm_, head_;
  std::atomic<bool> stopping_{false};
  std::mutex connections_mutex_;
  std::vector<Connection> connections_;
};

}  // namespace accelcal::simulator
