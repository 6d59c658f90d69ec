// The fault campaign: one campaign of the seed's unit 001 (8 runs x 4 positions x 10 readings)
// through every kind of fault at once, at least 20 of them: lines dropped, cut and garbled on
// both links, replies stalled past their deadline and far too long, the station's server
// restarted and killed, the sequencer killed with SIGKILL, the PostgreSQL server stopped and
// started (a proxy in front of it, killed and started again). Afterwards every one of the 320
// readings is stored once, at its planned angle, on its planned DMM range and NPLC, and each
// run's K1 lies within its expanded uncertainty of the simulator's truth. Bounded: at most 40
// starts of the sequencer and 150 s.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "postgresql_db.hpp"
#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using Clock = std::chrono::steady_clock;

// Faults the proxies inject as the campaign goes: on the head's link (moves, positions,
// settled replies) and the DMM's (configuration, readings). Each rule fires once.
const std::vector<std::string> kHeadFaults{
    "--cut",
    "up",
    "MOVE 180(\\.0*)?",
    "1",  // link lost with a move on its way
    "--drop",
    "up",
    "MOVE 90(\\.0*)?",
    "3",  // a move lost, the link kept
    "--drop",
    "up",
    "MOVE 270(\\.0*)?",
    "4",
    "--rewrite",
    "down",
    "POS .*",
    "12",
    "#\\x01?garbage",
    "--rewrite",
    "down",
    "POS .*",
    "30",
    "POS {repeat:100000:7}",
    "--stall",
    "down",
    "READY",
    "20",
    "3500",  // past the 3 s deadline
    "--rewrite",
    "up",
    "MOVE 0(\\.0*)?",
    "5",
    "MOVE 90",  // the head goes elsewhere
};
const std::vector<std::string> kDmmFaults{
    "--rewrite",
    "down",
    "[-+][0-9.E+-]+(,[-+][0-9.E+-]+)+",
    "4",
    "#\\x01?garbage",
    "--cut",
    "down",
    "[-+][0-9.E+-]+(,[-+][0-9.E+-]+)+",
    "9",
    "--stall",
    "down",
    "[-+][0-9.E+-]+(,[-+][0-9.E+-]+)+",
    "15",
    "4000",
    "--drop",
    "down",
    "[-+][0-9.E+-]+(,[-+][0-9.E+-]+)+",
    "22",
    "--rewrite",
    "down",
    ".*No error.*",
    "3",
    "+0,\"No error\"{repeat:70000:x}",
};

int rules_in(const std::vector<std::string>& rules) {
  int n = 0;
  for (const auto& r : rules) n += r.rfind("--", 0) == 0 ? 1 : 0;
  return n;
}

TEST(FaultCampaign, EveryReadingAsPlannedThroughTwentyFaults) {
  ACCELCAL_NEED_POSTGRESQL();
  const auto start = Clock::now();
  const std::string direct = fresh_postgresql_database("fault_campaign");
  const std::string server = postgresql_server();
  const int pg_port = std::stoi(server.substr(server.rfind(':') + 1));
  auto pg = std::make_unique<LineProxy>(pg_port, std::vector<std::string>{"--raw"}, "fc-pg", 200);
  ASSERT_GT(pg->port, 0);
  const int pg_proxy = pg->port;
  const std::string db = "postgresql://accelcal@127.0.0.1:" + std::to_string(pg_proxy) +
                         direct.substr(direct.rfind('/'));
  // 1 NPLC: a READ? of 10 readings has a 3.4 s deadline, which the 4 s stall exceeds.
  SimStation s("001", "fault-campaign", {}, {{"nplc = 10", "nplc = 1"}});
  ASSERT_TRUE(s.server);
  LineProxy head(s.port + 1, kHeadFaults, "fc-head", 200);
  LineProxy dmm(s.port, kDmmFaults, "fc-dmm", 200);
  ASSERT_GT(head.port, 0);
  ASSERT_GT(dmm.port, 0);
  s.point_head_at(head.port);
  s.point_dmm_at(dmm.port);

  // The faults from outside, one every 0.8 s while the sequencer runs.
  enum class Outside { restart_server, kill_server, kill_run, stop_database };
  const std::vector<Outside> schedule{
      Outside::restart_server, Outside::kill_run,       Outside::stop_database,
      Outside::restart_server, Outside::kill_run,       Outside::kill_server,
      Outside::stop_database,  Outside::restart_server, Outside::kill_run};
  std::size_t next = 0;
  int starts = 0, injected = 0;
  bool complete = false;
  while (!complete && starts < 40 && Clock::now() - start < std::chrono::seconds(150)) {
    std::vector<std::string> args{"run", "--db", db};
    if (starts == 0) {
      args.insert(args.begin() + 1,
                  {source_path("examples/station/campaign-001.toml"), "--station", s.station_file});
    } else {
      args.insert(args.end(), {"--resume", "1"});
    }
    ++starts;
    Background run(args, temp_path("fc-run-" + std::to_string(starts) + ".log"));
    int status = -1;
    while ((status = run.wait(0.8)) == -1 && next < schedule.size()) {
      ++injected;
      switch (schedule[next++]) {
        case Outside::restart_server:  // SIGKILL and start again: the DMM at 10 V, the head at 0
        case Outside::kill_server:
          s.server.reset();
          if (schedule[next - 1] == Outside::kill_server) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // down for a while
          }
          s.start({}, "fc-server-" + std::to_string(next));
          ASSERT_TRUE(s.server);
          break;
        case Outside::kill_run:
          run.kill(9);
          break;
        case Outside::stop_database:
          pg.reset();
          std::this_thread::sleep_for(std::chrono::milliseconds(800));
          pg = std::make_unique<LineProxy>(pg_port, std::vector<std::string>{"--raw"},
                                           "fc-pg-" + std::to_string(next), 200, pg_proxy);
          ASSERT_EQ(pg->port, pg_proxy) << "the database's proxy did not come back";
          break;
      }
      if (schedule[next - 1] == Outside::kill_run) break;
    }
    if (status == -1) status = run.wait(60.0);
    const auto shown = run_accelcal({"db", "show", "1", "--db", direct, "--json"});
    complete = shown.status == 0 && json_of(shown)["status"] == "complete";
  }
  const int proxy_faults = rules_in(kHeadFaults) + rules_in(kDmmFaults);
  std::cout << "[ fault campaign ] " << injected << " faults from outside, " << proxy_faults
            << " on the links, " << starts << " starts of the sequencer, "
            << std::chrono::duration<double>(Clock::now() - start).count() << " s\n";
  ASSERT_TRUE(complete) << "the campaign did not complete";
  EXPECT_EQ(injected, static_cast<int>(schedule.size()));
  EXPECT_GE(injected + proxy_faults, 20);
  // Every link fault was met (each rule logs when it fires).
  int fired = 0;
  for (const std::string& log : {head.log, dmm.log}) {
    const std::string text = read_file(log);
    for (auto at = text.find("line_proxy: "); at != std::string::npos;
         at = text.find("line_proxy: ", at + 1)) {
      ++fired;
    }
  }
  EXPECT_EQ(fired, proxy_faults);
  expect_exact_readings(direct, 1);
  expect_positions_as_planned(direct, 1, kStationTolerance_deg);
  expect_dmm_as_planned(direct, 1, 1.0, 1.0);
  const auto shown = json_of(run_accelcal({"db", "show", "1", "--db", direct, "--json"}));
  const auto& fits = shown["fit"]["fits"];
  ASSERT_EQ(fits.size(), 8u);
  for (const auto& f : fits) {
    const double u = f["std_uncertainty"]["k1_mA_per_g"].get<double>();
    // The truth: k1_mA_per_g of examples/station/simulated-001.toml; U = 2u (k = 2).
    EXPECT_NEAR(f["k1_mA_per_g"].get<double>(), 0.199835, 2.0 * u) << "run " << f["run"];
  }
}

}  // namespace
}  // namespace accelcal::testing
