// The drivers against the simulated station over real TCP on 127.0.0.1: what a SCPI client
// sees, the faults it recovers from, and what it must not hide.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "accelcal/instruments/instrument_error.hpp"
#include "accelcal/instruments/positioner.hpp"
#include "accelcal/instruments/power_supply.hpp"
#include "accelcal/instruments/scpi_client.hpp"
#include "accelcal/instruments/sensors.hpp"
#include "accelcal/instruments/transport.hpp"
#include "accelcal/instruments/voltmeter.hpp"
#include "accelcal/simulator/scpi_server.hpp"
#include "accelcal/simulator/station_sim.hpp"

namespace accelcal {
namespace {

using namespace std::chrono_literals;
using instruments::FaultKind;

simulator::StationSimOptions seed_like_station() {
  simulator::StationSimOptions o;
  o.unit.coefficients.k1_A_per_g = 0.1998e-3;
  o.unit.coefficients.k0_g = -250e-6;
  o.unit.coefficients.k2_g_per_g2 = 80e-6;
  o.unit.coefficients.delta_o_rad = -830e-6;
  o.unit.white_noise_g = 2e-6;
  o.head.settle_s = 0.5;
  o.dmm.noise_V_at_1plc = 1e-6;
  o.time_scale = 100.0;
  return o;
}

std::unique_ptr<instruments::Transport> link_to(int port) {
  instruments::TcpOptions t;
  t.port = port;
  return instruments::open_tcp(t);
}

TEST(SimServer, DmmReadsTheUnitAtTheHeadsAngle) {
  simulator::StationSim station(seed_like_station());
  simulator::SimServer server(station, 0, 0);
  auto dmm_link = link_to(server.dmm_port());
  auto head_link = link_to(server.head_port());
  instruments::ScpiClient dmm_client(*dmm_link, "DMM");
  instruments::ScpiClient head_client(*head_link, "head");
  instruments::ScpiDmm dmm(dmm_client);
  instruments::AsciiPositioner head(head_client, {});
  EXPECT_EQ(dmm.identify().model, "34401A");
  dmm.configure({1.0, 10.0, 20, 50.0});
  head.move_to(90.0);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!head.settled()) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "the head never settled";
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_NEAR(head.position_deg(), 90.0, 1e-9);
  const auto v = dmm.read();
  ASSERT_EQ(v.size(), 20u);
  double mean = 0.0;
  for (double x : v) mean += x / 20.0;
  // Noise per reading: 2 ug over 0.2 s (0.1 uV) and 0.3 uV of DMM noise; 20 readings.
  EXPECT_NEAR(mean, station.true_output_V(90.0, 23.0), 1e-6);
}

// The simulated DMM's errors: the global gain and offset, or a range's own where it has them;
// without noise a reading is exactly v (1 + gain) + offset, to the resolution.
TEST(SimStation, DmmErrorsPerRange) {
  simulator::StationSimOptions o = seed_like_station();
  o.unit.white_noise_g = 0.0;
  o.dmm.noise_V_at_1plc = 0.0;
  o.dmm.resolution_digits = 12.0;
  o.dmm.gain_error = 20e-6;
  o.dmm.offset_V = 3e-6;
  o.dmm.range_errors = {{1.0, 100e-6, -5e-6}};
  simulator::StationSim station(o);
  const double v = station.true_output_V(0.0, 23.0);
  EXPECT_NEAR(station.dmm_read_V(1.0, 10.0), v * (1 + 100e-6) - 5e-6, 1e-11);
  EXPECT_NEAR(station.dmm_read_V(10.0, 10.0), v * (1 + 20e-6) + 3e-6, 1e-10);
  EXPECT_EQ(station.dmm_range_for(0.5), 1.0);
  EXPECT_EQ(station.dmm_range_for(2.0), 10.0);
}

// A command the instrument does not know shows in its error queue, and check_errors says so.
TEST(SimServer, ErrorQueueIsReported) {
  simulator::StationSim station(seed_like_station());
  simulator::SimServer server(station, 0, 0);
  auto link = link_to(server.dmm_port());
  instruments::ScpiClient client(*link, "DMM");
  client.command("VOLT:DC:FROB 3");
  try {
    client.check_errors("after configuration");
    FAIL();
  } catch (const instruments::InstrumentError& e) {
    EXPECT_EQ(e.kind(), FaultKind::instrument);
    EXPECT_NE(std::string(e.what()).find("-113 \"Undefined header\""), std::string::npos)
        << e.what();
  }
  client.check_errors("afterwards");  // the queue was emptied
}

// A dropped link, a reply stalled past the 300 ms timeout and a garbled reply are each recovered
// from by reopening the link and asking again, within the retry bound.
TEST(SimServer, TransientFaultsAreRetried) {
  for (int fault = 0; fault < 3; ++fault) {
    SCOPED_TRACE(fault);
    simulator::StationSim station(seed_like_station());
    simulator::FaultPlan plan;
    if (fault == 0) plan.drop_at = 1;
    if (fault == 1) {
      plan.stall_at = 1;
      plan.stall = 700ms;
    }
    if (fault == 2) plan.garbage_at = 1;
    simulator::SimServer server(station, 0, 0, plan);
    auto link = link_to(server.dmm_port());
    instruments::ScpiClient client(*link, "DMM", {300ms, 2});
    instruments::ScpiDmm dmm(client);
    dmm.configure({1.0, 1.0, 3, 50.0});  // reply 1 (SYST:ERR?): the fault, then the retry's
    const auto v = dmm.read();
    EXPECT_EQ(v.size(), 3u);
    EXPECT_EQ(client.faults_recovered(), 1);
  }
}

// The unit's power supply (issue 21), on the head controller's port of the simulated station:
// set and read back, switched off and on (the unit's output and draw follow), and its own
// readings of voltage and current.
TEST(SimSupply, SetSwitchedAndMeasured) {
  simulator::StationSimOptions o = seed_like_station();
  o.unit.white_noise_g = 0.0;
  o.dmm.noise_V_at_1plc = 0.0;
  simulator::StationSim station(o);
  simulator::SimServer server(station, 0, 0);
  auto link = link_to(server.head_port());
  instruments::ScpiClient client(*link, "supply");
  instruments::ScpiSupply supply(client);
  supply.configure({"P25V", 15.0, 0.1});
  EXPECT_TRUE(supply.output_on());  // the simulated unit is powered from the start
  // 25 mA of its own and its output current at 0 deg: |K0 + delta_o| K1 (both tiny) ~ 0.
  const double output_A = std::abs(station.true_output_V(0.0, 23.0)) / o.resistance_ohm;
  instruments::SupplyReading r = supply.measure();
  EXPECT_DOUBLE_EQ(r.voltage_V, 15.0);
  // The reply has 7 significant digits (+2.500000E-02); the head's true angle differs from 0 deg
  // by its settling, which moves the output current by far less than 1e-6 A.
  EXPECT_NEAR(r.current_A, 0.025 + output_A, 1e-6);
  supply.output(false);
  EXPECT_FALSE(supply.output_on());
  EXPECT_FALSE(station.supply_output_on());
  EXPECT_EQ(supply.measure().current_A, 0.0);
  // Unpowered, the unit gives nothing: the DMM reads its own offset (0 here).
  EXPECT_EQ(station.dmm_read_V(1.0, 10.0), 0.0);
  supply.output(true);
  EXPECT_TRUE(station.supply_output_on());
  EXPECT_NEAR(station.dmm_read_V(1.0, 10.0), station.true_output_V(0.0, 23.0), 1e-6);
}

// What the supply refuses lands in its error queue and is reported with the setting that caused
// it: an output it does not have, a voltage beyond the output's rating.
TEST(SimSupply, RefusedSettingsAreReported) {
  simulator::StationSim station(seed_like_station());
  simulator::SimServer server(station, 0, 0);
  auto link = link_to(server.head_port());
  instruments::ScpiClient client(*link, "supply");
  instruments::ScpiSupply supply(client);
  for (const auto& [settings, error] :
       {std::pair<instruments::SupplySettings, std::string>{{"P25V", 30.0, 0.1}, "-222"},
        {{"P99V", 15.0, 0.1}, "-224"},
        {{"N25V", 15.0, 0.1}, "-222"}}) {
    SCOPED_TRACE(settings.output + " " + std::to_string(settings.voltage_V));
    try {
      supply.configure(settings);
      FAIL() << "accepted";
    } catch (const instruments::InstrumentError& e) {
      EXPECT_EQ(e.kind(), FaultKind::instrument);
      EXPECT_NE(std::string(e.what()).find(error), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("after APPL " + settings.output), std::string::npos)
          << e.what();
    }
  }
  supply.configure({"N25V", -15.0, 0.1});  // the negative output takes a negative voltage
  EXPECT_THROW(supply.configure({"P25V", 15.0, 0.0}), Error);  // no current limit: refused here
  EXPECT_THROW(supply.configure({"P25V, OUTP OFF", 15.0, 0.1}), Error);
}

// A supply that stops answering: after the retries the fault is a timeout or a lost link, naming
// the address; one stalled reply is ridden through.
TEST(SimSupply, NoReplyIsATimeout) {
  simulator::StationSim station(seed_like_station());
  simulator::FaultPlan stall_once;
  stall_once.stall_at = 1;
  stall_once.stall = 700ms;
  {
    simulator::SimServer server(station, 0, 0, {}, stall_once);
    auto link = link_to(server.head_port());
    instruments::ScpiClient client(*link, "supply", {300ms, 2});
    instruments::ScpiSupply supply(client);
    EXPECT_TRUE(supply.output_on());
    EXPECT_EQ(client.faults_recovered(), 1);
  }
  simulator::SimServer server(station, 0, 0);
  auto link = link_to(server.head_port());
  instruments::ScpiClient client(*link, "supply", {300ms, 1});
  instruments::ScpiSupply supply(client);
  server.stop();
  try {
    supply.output_on();
    FAIL() << "answered";
  } catch (const instruments::InstrumentError& e) {
    EXPECT_TRUE(e.kind() == FaultKind::timeout || e.kind() == FaultKind::disconnected) << e.what();
    EXPECT_NE(e.instrument().find("127.0.0.1:"), std::string::npos) << e.instrument();
  }
}

// Past the retry bound the fault is reported, with its kind; an overload is never retried.
TEST(SimServer, PersistentFaultsAndOverloadStop) {
  simulator::StationSimOptions o = seed_like_station();
  simulator::StationSim station(o);
  simulator::SimServer server(station, 0, 0);
  auto link = link_to(server.dmm_port());
  instruments::ScpiClient client(*link, "DMM", {300ms, 1});
  instruments::ScpiDmm dmm(client);
  dmm.configure({0.1, 1.0, 1, 50.0});
  // A unit of 1 V per g on the 0.1 V range overloads at 90 deg.
  simulator::StationSimOptions big = o;
  big.unit.coefficients.k1_A_per_g = 2e-3;  // 1 V at 1 g
  simulator::StationSim station2(big);
  simulator::SimServer server2(station2, 0, 0);
  auto link2 = link_to(server2.dmm_port());
  instruments::ScpiClient client2(*link2, "DMM", {300ms, 1});
  instruments::ScpiDmm dmm2(client2);
  dmm2.configure({0.1, 1.0, 1, 50.0});
  station2.head_move(90.0);
  std::this_thread::sleep_for(100ms);
  try {
    dmm2.read();
    FAIL();
  } catch (const instruments::InstrumentError& e) {
    EXPECT_EQ(e.kind(), FaultKind::out_of_range);
    EXPECT_EQ(client2.faults_recovered(), 0);
  }
  server.stop();
  try {
    dmm.read();
    FAIL();
  } catch (const instruments::InstrumentError& e) {
    EXPECT_EQ(e.kind(), FaultKind::disconnected);
  }
}

// A raw client socket on 127.0.0.1, for what a well-behaved driver never does.
struct RawClient {
  int fd = -1;
  explicit RawClient(int port) {
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      ::close(fd);
      fd = -1;
    }
  }
  ~RawClient() {
    if (fd >= 0) ::close(fd);
  }
  bool send(const std::string& s) const {
    return ::send(fd, s.data(), s.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(s.size());
  }
  /// Whether the server closed the connection within `timeout` (reading what it sends).
  bool closed_within(std::chrono::milliseconds timeout) const {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    char buf[4096];
    while (std::chrono::steady_clock::now() < deadline) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 20) <= 0) continue;
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) return true;
    }
    return false;
  }
};

// After 200 short connections the server holds none of their threads (before, each stayed
// until the server stopped: 1.8 GB of virtual memory after 200, abort after 161 under a
// 1.5 GB limit).
TEST(SimServer, FinishedConnectionsAreReclaimed) {
  simulator::StationSim station(seed_like_station());
  simulator::SimServer server(station, 0, 0);
  for (int i = 0; i < 200; ++i) {
    auto link = link_to(server.dmm_port());
    instruments::ScpiClient client(*link, "DMM");
    ASSERT_EQ(client.identify().model, "34401A");
  }
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (server.connections() > 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_EQ(server.connections(), 0u);
}

// No more than kMaxClients at once: the next is closed at once, the first ones still served.
TEST(SimServer, ClientsAreBounded) {
  simulator::StationSim station(seed_like_station());
  simulator::SimServer server(station, 0, 0);
  std::vector<std::unique_ptr<RawClient>> held;
  for (std::size_t i = 0; i < simulator::SimServer::kMaxClients; ++i) {
    held.push_back(std::make_unique<RawClient>(server.dmm_port()));
    ASSERT_GE(held.back()->fd, 0);
  }
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (server.connections() < simulator::SimServer::kMaxClients &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  RawClient extra(server.dmm_port());
  EXPECT_TRUE(extra.closed_within(2s));
  EXPECT_TRUE(held[0]->send("*IDN?\n"));
  EXPECT_FALSE(held[0]->closed_within(200ms));
  held.clear();
  auto link = link_to(server.dmm_port());  // room again once they are gone
  instruments::ScpiClient client(*link, "DMM", {2000ms, 3});
  EXPECT_EQ(client.identify().model, "34401A");
}

// A line that never ends is cut off past kMaxLineBytes instead of being buffered without
// bound; MOVE nan is refused as a bad angle; the DMM's error queue keeps 20 errors and
// reports the overflow as a 34401A does.
TEST(SimServer, LinesAnglesAndErrorQueueAreBounded) {
  simulator::StationSim station(seed_like_station());
  simulator::SimServer server(station, 0, 0);
  RawClient flood(server.dmm_port());
  ASSERT_GE(flood.fd, 0);
  flood.send(std::string(simulator::SimServer::kMaxLineBytes + 8192, 'A'));
  EXPECT_TRUE(flood.closed_within(2s));

  auto head_link = link_to(server.head_port());
  instruments::ScpiClient head(*head_link, "head");
  EXPECT_EQ(head.query("MOVE nan"), "ERR bad angle 'nan'");
  EXPECT_EQ(head.query("MOVE inf"), "ERR bad angle 'inf'");
  EXPECT_EQ(head.query("POS?"), "POS 0.0000000");

  auto link = link_to(server.dmm_port());
  instruments::ScpiClient dmm(*link, "DMM");
  for (int i = 0; i < 30; ++i) dmm.command("FROB");
  std::vector<std::string> queue;
  for (int i = 0; i < 25; ++i) {
    const std::string e = dmm.query("SYST:ERR?");
    if (e.rfind("+0,", 0) == 0) break;
    queue.push_back(e);
  }
  ASSERT_EQ(queue.size(), simulator::DmmEmulator::kErrorQueueLength);
  EXPECT_EQ(queue.front(), "-113,\"Undefined header\"");
  EXPECT_EQ(queue.back(), "-350,\"Queue overflow\"");
}

// Issue 45: a station whose clock moves by commands ([simulator] clock = "commands") is the same
// station however long the host takes between them. Its clock moves only with SIM:TIME and by
// each READ?'s integrations; the head stays BUSY until the clock has passed its travel and
// settling, whatever the wall clock did meanwhile; and two stations of one seed, given the
// same commands with different pauses between them, give the same readings bit for bit (the
// unit's flicker and walk included).
struct CommandedStation {
  simulator::StationSim station;
  simulator::SimServer server;
  std::unique_ptr<instruments::Transport> dmm_link, head_link;
  instruments::ScpiClient dmm_client, head_client;
  instruments::ScpiDmm dmm;
  instruments::AsciiPositioner head;
  instruments::SimulatedClock clock;

  static simulator::StationSimOptions options() {
    simulator::StationSimOptions o = seed_like_station();
    o.manual_clock = true;
    o.unit.bias_instability_g = 0.3e-6;
    o.unit.random_walk_g_per_sqrt_s = 0.05e-6;
    o.unit.dead_band_g = 6e-6;
    return o;
  }
  CommandedStation()
      : station(options()),
        server(station, 0, 0),
        dmm_link(link_to(server.dmm_port())),
        head_link(link_to(server.head_port())),
        dmm_client(*dmm_link, "DMM"),
        head_client(*head_link, "head"),
        dmm(dmm_client),
        head(head_client, {}),
        clock(head_client) {}
};

// Moves to each angle, lets the station's clock run until the head is settled (1 s at a time)
// and reads; `pause` is slept on the host before each command.
std::vector<double> commanded_campaign(CommandedStation& s, std::chrono::milliseconds pause) {
  s.dmm.configure({1.0, 10.0, 5, 50.0});
  std::vector<double> all;
  for (double angle : {90.0, 0.0, 0.001, 270.0, 180.0}) {
    std::this_thread::sleep_for(pause);
    s.head.move_to(angle);
    while (!s.head.settled()) {
      std::this_thread::sleep_for(pause);
      s.clock.move_to_s(s.clock.now_s() + 1.0);
    }
    std::this_thread::sleep_for(pause);
    for (double v : s.dmm.read()) all.push_back(v);
  }
  return all;
}

TEST(SimServer, ClockMovesByCommandsAlone) {
  CommandedStation s;
  EXPECT_EQ(s.clock.now_s(), 0.0);
  s.head.move_to(90.0);                // 3 s of travel at 30 deg/s, then 3 x 0.5 s of settling
  std::this_thread::sleep_for(100ms);  // 10 s of a wall clock at time scale 100
  EXPECT_EQ(s.clock.now_s(), 0.0);
  EXPECT_FALSE(s.head.settled());
  s.clock.move_to_s(4.0);
  EXPECT_FALSE(s.head.settled());
  s.clock.move_to_s(4.5);
  EXPECT_TRUE(s.head.settled());
  // An earlier time leaves the clock where it is; read back, that is a fault of the clock.
  EXPECT_THROW(s.clock.move_to_s(2.0), instruments::InstrumentError);
  EXPECT_EQ(s.clock.now_s(), 4.5);
  // 20 readings at 10 NPLC (0.2 s each on a 50 Hz line) move it by 4 s.
  s.dmm.configure({1.0, 10.0, 20, 50.0});
  ASSERT_EQ(s.dmm.read().size(), 20u);
  EXPECT_DOUBLE_EQ(s.clock.now_s(), 8.5);
}

TEST(SimServer, CommandedClockGivesTheSameReadingsAtAnyPace) {
  CommandedStation fast, slow;
  const std::vector<double> a = commanded_campaign(fast, 0ms);
  const std::vector<double> b = commanded_campaign(slow, 15ms);
  ASSERT_EQ(a.size(), 25u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(fast.clock.now_s(), slow.clock.now_s());
}

// A station with the wall clock's: SIM:TIME is read, but moving it is refused on read-back.
TEST(SimServer, WallClockIsNotMovedByCommands) {
  simulator::StationSim station(seed_like_station());
  simulator::SimServer server(station, 0, 0);
  auto head_link = link_to(server.head_port());
  instruments::ScpiClient head_client(*head_link, "head");
  instruments::SimulatedClock clock(head_client);
  EXPECT_GE(clock.now_s(), 0.0);
  try {
    clock.move_to_s(1e6);
    ADD_FAILURE() << "a wall clock was moved";
  } catch (const instruments::InstrumentError& e) {
    EXPECT_NE(std::string(e.what()).find("wall clock"), std::string::npos) << e.what();
  }
}

// stop() (what SIGTERM calls) returns at once even with a client that sends queries and never
// reads the replies, whose socket buffers are full.
TEST(SimServer, StopsWithAClientThatNeverReads) {
  simulator::StationSim station(seed_like_station());
  auto server = std::make_unique<simulator::SimServer>(station, 0, 0);
  RawClient hog(server->head_port());
  ASSERT_GE(hog.fd, 0);
  std::string burst;
  for (int i = 0; i < 20000; ++i) burst += "*IDN?\n";
  for (int i = 0; i < 40; ++i) {
    pollfd p{hog.fd, POLLOUT, 0};
    if (::poll(&p, 1, 50) <= 0) break;  // the server stopped reading: its replies are stuck
    ::send(hog.fd, burst.data(), burst.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  }
  const auto start = std::chrono::steady_clock::now();
  server->stop();
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);
}

}  // namespace
}  // namespace accelcal
