// The unit's power supply on the station (issue 21): powered for a run and switched off however
// it ends, and the turn-on to turn-on repeatability test it makes possible, on the simulated
// station.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;

// Issue 21: a station with the unit's power supply ([supply] of
// examples/station/simulated-001.toml, on the simulated head controller's port) powers the unit for
// the run and switches it off however the run ends. One line to the simulated supply and, for a
// query, its reply (empty for a command).
std::string to_supply(int port, const std::string& line) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string reply;
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
    const std::string out = line + "\n" + (line.back() == '?' ? "" : "OUTP?\n");
    if (::send(fd, out.data(), out.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(out.size())) {
      timeval tv{5, 0};
      ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
      char c = 0;
      while (::recv(fd, &c, 1, 0) == 1 && c != '\n') reply += c;
    }
  }
  ::close(fd);
  return reply;
}

int events_of_kind(const nlohmann::json& shown, const std::string& kind, const std::string& text) {
  int n = 0;
  for (const auto& e : shown["events"]) {
    n += e["kind"] == kind && e["message"].get<std::string>().find(text) != std::string::npos;
  }
  return n;
}

TEST(CliStation, SupplyOnForTheRunAndOffAtItsEnd) {
  const std::string db = temp_path("supply-end.db");
  SimStation s("001", "supply-end");
  ASSERT_TRUE(s.server);
  ASSERT_EQ(to_supply(s.port + 1, "OUTP OFF"), "0");  // the unit starts unpowered
  const auto r = run_accelcal({"run", source_path("examples/station/campaign-001.toml"),
                               "--station", s.station_file, "--db", db, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(to_supply(s.port + 1, "OUTP?"), "0");  // switched off at the end
  const auto shown = json_of(run_accelcal({"db", "show", "1", "--db", db, "--json"}));
  EXPECT_EQ(events_of_kind(shown, "supply", "unit powered: P25V set to 15 V, limit 0.1 A"), 1);
  EXPECT_EQ(events_of_kind(shown, "supply", "unit switched off"), 1);
  // Powered while it measured: K1 is the simulated unit's (0.199835 mA/g), not a dead unit's.
  const auto fit = json_of(run_accelcal({"fit", "--db", db, "--run", "1", "--json"}));
  ASSERT_EQ(fit["fits"].size(), 8u);
  EXPECT_NEAR(fit["fits"][0]["k1_mA_per_g"].get<double>(), 0.199835, 2e-5);
}

TEST(CliStation, SupplyOffAfterCtrlC) {
  const std::string db = temp_path("supply-sigint.db");
  SimStation s("001", "supply-sigint");
  ASSERT_TRUE(s.server);
  ASSERT_EQ(to_supply(s.port + 1, "OUTP OFF"), "0");
  const std::string log = temp_path("supply-sigint-run.log");
  Background run({"run", source_path("examples/station/campaign-001.toml"), "--station",
                  s.station_file, "--db", db},
                 log);
  ASSERT_THAT(wait_for_output(log, "step 2/32", 60.0), HasSubstr("step 2/32"));
  EXPECT_EQ(to_supply(s.port + 1, "OUTP?"), "1");  // powered while it runs
  ::kill(run.pid(), SIGINT);
  const int status = run.wait(30.0);
  ASSERT_NE(status, -1) << "the run did not stop on SIGINT";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1);
  EXPECT_EQ(to_supply(s.port + 1, "OUTP?"), "0");
  const auto shown = json_of(run_accelcal({"db", "show", "1", "--db", db, "--json"}));
  EXPECT_EQ(shown["status"], "interrupted");
  EXPECT_EQ(events_of_kind(shown, "supply", "unit switched off"), 1);
}

// The DMM's link cut at every READ? from the fifth on: the run stops on the fault, and the unit
// is switched off all the same.
TEST(CliStation, SupplyOffWhenALinkFails) {
  const std::string db = temp_path("supply-fault.db");
  SimStation s("001", "supply-fault");
  ASSERT_TRUE(s.server);
  LineProxy proxy(s.port, {"--cut", "up", "READ\\?", "5+"}, "supply-fault");
  ASSERT_NE(proxy.port, 0);
  s.point_dmm_at(proxy.port);
  ASSERT_EQ(to_supply(s.port + 1, "OUTP OFF"), "0");
  const auto r = run_accelcal({"run", source_path("examples/station/campaign-001.toml"),
                               "--station", s.station_file, "--db", db});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(to_supply(s.port + 1, "OUTP?"), "0");
  const auto shown = json_of(run_accelcal({"db", "show", "1", "--db", db, "--json"}));
  EXPECT_EQ(shown["status"], "interrupted");
  EXPECT_GE(events_of_kind(shown, "fault", "disconnected"), 1) << shown["events"].dump(1);
  EXPECT_EQ(events_of_kind(shown, "supply", "unit switched off"), 1);
}

// Issue 21: turn-on to turn-on repeatability on the simulated station, whose unit settles at
// each turn-on to a bias and a scale factor of its own (turn_on_k0_sigma_ug = 20,
// turn_on_k1_sigma_ppm = 30 in examples/station/simulated-001.toml): run --json ends with the
// result; each turn-on sigma's 95 % interval holds the simulator's; the report's section shows
// it, checked in Chromium.
TEST(CliStation, TurnOnRepeatabilityRecoversTheSimulatedSpread) {
  const std::string db = temp_path("turn-on.db");
  std::string plan = read_file(source_path("examples/station/campaign-001-turn-on.toml"));
  replace_all(plan, "cool_down_s = 300", "cool_down_s = 60");  // shorter, for the test's sake
  replace_all(plan, "stabilise_s = 120", "stabilise_s = 30");
  const std::string plan_file = temp_path("turn-on-plan.toml");
  std::ofstream(plan_file) << plan;
  SimStation s("001", "turn-on");
  ASSERT_TRUE(s.server);
  const auto r =
      run_accelcal({"run", plan_file, "--station", s.station_file, "--db", db, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = json_of(r);
  ASSERT_TRUE(j.contains("turn_on_repeatability")) << r.out;
  const auto& t = j["turn_on_repeatability"];
  EXPECT_TRUE(t["usable"].get<bool>());
  EXPECT_EQ(t["turn_ons"], 8);
  for (const auto& q : t["quantities"]) {
    const std::string key = q["quantity"];
    // The simulator's turn-on sigma in the quantity's unit: 20 ug; 30 ppm of K1 (mA/g).
    const double truth = key == "k0_ug" ? 20.0 : 30e-6 * q["mean"].get<double>();
    const double lo = q["sigma_turn_on_interval_95"][0], hi = q["sigma_turn_on_interval_95"][1];
    EXPECT_LE(lo, truth) << key << ": " << q.dump();
    EXPECT_GE(hi, truth) << key << ": " << q.dump();
    // The runs' own readings explain little of the spread (3 ug of white noise over 2 s a
    // position).
    EXPECT_LT(q["s_in_run"].get<double>(), 0.3 * q["s_between"].get<double>()) << q.dump();
  }
  const auto shown = json_of(run_accelcal({"db", "show", "1", "--db", db, "--json"}));
  EXPECT_EQ(events_of_kind(shown, "turn_on", "off for 60 s, on again"), 8);
  EXPECT_EQ(events_of_kind(shown, "supply", "unit switched off"), 1);

  const std::string html = temp_path("turn-on-report.html");
  const auto rep = run_accelcal({"report", "--run", "1", "--db", db, "--html", html});
  ASSERT_EQ(rep.status, 0) << rep.err;
  const std::string charts = "chart-turn-on-k0,chart-turn-on-k1";
  const auto checked = run_program(
      "python3", {source_path("tests/report/check_report.py"), html, "--expect-charts", charts});
  EXPECT_EQ(checked.status, 0) << checked.out << checked.err;
  const auto rendered = run_program(
      "python3", {source_path("tests/report/render_report.py"), "--html", html, "--out",
                  temp_path("turn-on-render"), "--expect-charts", charts, "--expect-text",
                  "Turn-on to turn-on repeatability", "--expect-text", "8 turn-ons"});
  EXPECT_EQ(rendered.status, 0) << rendered.out << rendered.err;
}

}  // namespace
}  // namespace accelcal::testing
