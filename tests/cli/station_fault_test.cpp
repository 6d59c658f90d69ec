// Faults between `accelcal run` and the simulated station, injected by a line proxy
// (tests/cli/line_proxy.py) or by restarting the server: whatever the links do, every stored
// reading is at its planned angle, and a run that cannot make it so stops as interrupted with
// the reason. Every wait is bounded (run_accelcal's 60 s, the servers' and proxies' durations).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "accelcal/store/store.hpp"
#include "postgresql_db.hpp"
#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;

const std::string kPlan = "examples/station/campaign-001.toml";

// Events of a run of the given kind, as `db show --json` lists them.
std::vector<std::string> events_of(const std::string& db, long run_id, const std::string& kind) {
  const auto shown =
      json_of(run_accelcal({"db", "show", std::to_string(run_id), "--db", db, "--json"}));
  std::vector<std::string> found;
  for (const auto& e : shown["events"]) {
    if (e["kind"] == kind) found.push_back(e["message"].get<std::string>());
  }
  return found;
}

// `run --json` ended with exit status 1, the run interrupted for `reason` with `readings` kept.
void expect_interrupted(const CommandResult& r, const std::string& reason, int readings) {
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_THAT(j["reason"].get<std::string>(), HasSubstr(reason));
  EXPECT_EQ(j["readings"], readings);
}

enum class Link { dmm, head };

// The seed campaign for unit 001 run once on a simulated station with a line proxy, with the
// fault rules given, between the sequencer and one of its links.
struct ProxiedRun {
  std::string db;
  std::string proxy_log;
  CommandResult result;
};

ProxiedRun run_behind_proxy(const std::string& tag, Link link,
                            const std::vector<std::string>& rules) {
  ProxiedRun out{temp_path(tag + ".db"), "", {}};
  SimStation s("001", tag);
  if (!s.server) {
    ADD_FAILURE() << "the sim-server did not start";
    return out;
  }
  LineProxy proxy(link == Link::dmm ? s.port : s.port + 1, rules, tag);
  out.proxy_log = proxy.log;
  if (proxy.port == 0) {
    ADD_FAILURE() << "the proxy did not start: " << read_file(proxy.log + ".err");
    return out;
  }
  if (link == Link::dmm) {
    s.point_dmm_at(proxy.port);
  } else {
    s.point_head_at(proxy.port);
  }
  out.result = run_accelcal(
      {"run", source_path(kPlan), "--station", s.station_file, "--db", out.db, "--json"});
  return out;
}

// The link drops while MOVE 180 is on its way: the head stays at 90 deg and reports settled.
// Before position verification the run stored run 1's 180 deg readings at 90 deg and ended
// complete; now the mismatch is seen, the move commanded again, and every reading is in place.
TEST(StationFaults, LostMoveIsCommandedAgain) {
  const auto [db, proxy_log, r] =
      run_behind_proxy("lost-move", Link::head, {"--cut", "up", "MOVE 180(\\.0*)?", "1"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json_of(r)["status"], "complete");
  EXPECT_THAT(read_file(proxy_log), HasSubstr("cut up 'MOVE 180"));
  expect_exact_readings(db, 1);
  expect_positions_as_planned(db, 1, kStationTolerance_deg);
  const auto moves = events_of(db, 1, "position");
  ASSERT_EQ(moves.size(), 1u);
  EXPECT_THAT(moves[0], HasSubstr("the head reports 90 deg for the planned 180 deg"));
  // The dropped link itself was ridden through, and is an event too.
  const auto retries = events_of(db, 1, "retry");
  ASSERT_FALSE(retries.empty());
  EXPECT_THAT(retries[0], HasSubstr("positioner: tcp 127.0.0.1"));
  // The report counts what the run rode through.
  const auto report = run_accelcal({"report", "1", "--db", db, "--json"});
  ASSERT_EQ(report.status, 0) << report.err;
  const auto faults = json_of(report)["identification"]["faults_ridden_through"];
  EXPECT_EQ(faults["position"], 1);
  EXPECT_EQ(faults["retry"], static_cast<int>(retries.size()));
}

// A head that keeps going elsewhere (every MOVE 180 rewritten to 90): after move_retries
// re-commanded moves the run stops as interrupted, saying where the head is, with only the
// readings taken before it.
TEST(StationFaults, PersistentMismatchInterrupts) {
  const auto [db, proxy_log, r] = run_behind_proxy(
      "mismatch", Link::head, {"--rewrite", "up", "MOVE 180(\\.0*)?", "1+", "MOVE 90"});
  expect_interrupted(r, "the head reports 90 deg for the planned 180 deg", 20);  // 0, 90 deg
  expect_positions_as_planned(db, 1, kStationTolerance_deg);
  EXPECT_EQ(events_of(db, 1, "position").size(), 2u);  // move_retries = 2 by default
}

// Replies far longer than a head sends: 200 KB (past the link's 64 KiB bound) and 30 KB (under
// it, but past what is matched against a pattern). Before the bounds, std::regex recursed once
// per character and `run` died of SIGSEGV; now each is a garbled reply, retried, and the run
// completes with every reading in place.
TEST(StationFaults, HugeRepliesAreGarbledNotACrash) {
  const auto [db, proxy_log, r] =
      run_behind_proxy("long-reply", Link::head,
                       {"--rewrite", "down", "POS .*", "3", "POS {repeat:200000:1}", "--rewrite",
                        "down", "POS .*", "6", "POS {repeat:30000:2}"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json_of(r)["status"], "complete");
  // Both long replies were sent: each rule logs the line it replaced, once, when it fires.
  const std::string fired = read_file(proxy_log);
  int rewrites = 0;
  for (auto at = fired.find("line_proxy: rewrite down 'POS "); at != std::string::npos;
       at = fired.find("line_proxy: rewrite down 'POS ", at + 1)) {
    ++rewrites;
  }
  EXPECT_EQ(rewrites, 2);
  expect_exact_readings(db, 1);
  expect_positions_as_planned(db, 1, kStationTolerance_deg);
}

// A DMM whose *IDN? reply carries an ESC sequence and a byte that is not UTF-8: before, the run
// completed but stored them raw, `db show` printed the ESC to the terminal and every later
// `report` failed (invalid UTF-8 in the JSON writer, exit 3). Now they are stored escaped.
TEST(StationFaults, InstrumentTextIsStoredPrintable) {
  const auto [db, proxy_log, r] = run_behind_proxy(
      "idn", Link::dmm, {"--rewrite", "down", ".*34401A.*", "1", "ACME\\x1b[31m,34401A\\xff,1,2"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(read_file(proxy_log), HasSubstr("rewrite down"));
  const auto shown = run_accelcal({"db", "show", "1", "--db", db});
  ASSERT_EQ(shown.status, 0) << shown.err;
  EXPECT_EQ(shown.out.find('\x1b'), std::string::npos);
  EXPECT_THAT(shown.out, HasSubstr("ACME\\x1b[31m 34401A\\xff"));
  const auto report =
      run_accelcal({"report", "1", "--db", db, "--html", temp_path("idn-report.html")});
  EXPECT_EQ(report.status, 0) << report.err;
}

// A DMM that did not take the range it was sent (here the proxy turns CONF:VOLT:DC 1 into 10 V):
// the configuration read back says so, and the run stops before the first reading.
TEST(StationFaults, DmmConfigurationIsReadBack) {
  const auto [db, proxy_log, r] = run_behind_proxy(
      "dmm-conf", Link::dmm, {"--rewrite", "up", "CONF:VOLT:DC 1", "1", "CONF:VOLT:DC 10"});
  expect_interrupted(r,
                     "the configuration read back is not the one sent: range 10 V, the station "
                     "file's range_V = 1 V",
                     0);
}

// The station's server (the DMM and the head) restarted three times during a run: each time
// the DMM comes back on its default 10 V range and the head at 0 deg. Before, the readings
// after a restart were stored on the 10 V range and some at the wrong angle, and the run was
// called complete; now the DMM is configured and read back after every reconnect and the head
// verified, so that every reading is at its planned angle on its planned range, and the range
// and NPLC are stored with each. A run the restarts interrupt is resumed.
TEST(StationFaults, ServerRestartsAreRiddenThrough) {
  const std::string db = temp_path("restarts.db");
  SimStation s("001", "restarts", {}, {{"nplc = 10", "nplc = 5"}});
  ASSERT_TRUE(s.server);
  const std::string plan = source_path(kPlan);
  int resumes = 0;
  {
    Background run({"run", plan, "--station", s.station_file, "--db", db},
                   temp_path("restarts-run.log"));
    for (int k = 0; k < 3; ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(900));
      s.server.reset();
      s.start({}, "restarts-" + std::to_string(k));
      ASSERT_TRUE(s.server) << "the sim-server did not start again";
    }
    EXPECT_NE(run.wait(60.0), -1) << "the run did not end";
  }
  for (; resumes < 3; ++resumes) {
    const auto shown = json_of(run_accelcal({"db", "show", "1", "--db", db, "--json"}));
    if (shown["status"] == "complete") break;
    run_accelcal({"run", "--resume", "1", "--db", db});
  }
  std::cout << "[ restarts ] " << resumes << " resume(s) after 3 server restarts\n";
  const auto shown = json_of(run_accelcal({"db", "show", "1", "--db", db, "--json"}));
  ASSERT_EQ(shown["status"], "complete");
  expect_exact_readings(db, 1);
  expect_positions_as_planned(db, 1, kStationTolerance_deg);
  expect_dmm_as_planned(db, 1, 1.0, 5.0);
}

// Waits (at most 20 s) until run 1 has at least `readings` readings stored.
bool wait_for_readings(const std::string& db, int readings) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    const auto r = run_accelcal({"db", "show", "1", "--db", db, "--json"});
    if (r.status == 0 && json_of(r)["readings"].get<int>() >= readings) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

// One process drives a run, and one run a station. Before, a second `run --resume` of a
// running run was accepted and both drove the head; a killed run stayed `running` forever.
TEST(StationLeases, OneProcessPerRunAndPerStation) {
  const std::string db = temp_path("leases.db");
  // The station's clock at a fifth of the examples' speed: the run lasts about 20 s, so that it
  // is still running after the checks below, even under the sanitizers on a loaded machine
  // (at time_scale 100 it once completed first, in a CI run with the machine busy).
  SimStation s("001", "leases", {}, {{"time_scale = 100", "time_scale = 20"}});
  ASSERT_TRUE(s.server);
  const std::string plan = source_path(kPlan);
  Background first({"run", plan, "--station", s.station_file, "--db", db},
                   temp_path("leases-first.log"));
  ASSERT_TRUE(wait_for_readings(db, 10)) << read_file(temp_path("leases-first.log.err"));
  const auto second = run_accelcal({"run", "--resume", "1", "--db", db});
  EXPECT_EQ(second.status, 2) << second.err;
  EXPECT_THAT(second.err, HasSubstr("run 1 is in use by another accelcal run (PID " +
                                    std::to_string(first.pid())));
  const auto other = run_accelcal({"run", plan, "--station", s.station_file, "--db", db});
  EXPECT_EQ(other.status, 2) << other.err;
  EXPECT_THAT(other.err, HasSubstr("the station (dmm tcp 127.0.0.1:" + std::to_string(s.port)));
  EXPECT_EQ(json_of(run_accelcal({"db", "list", "--db", db, "--json"})).size(), 1u);
  EXPECT_EQ(json_of(run_accelcal({"db", "show", "1", "--db", db, "--json"}))["status"], "running");
  first.kill(9);
  // Its holder is gone: the run shows interrupted, and a resume takes it over.
  const auto shown = json_of(run_accelcal({"db", "show", "1", "--db", db, "--json"}));
  EXPECT_EQ(shown["status"], "interrupted");
  EXPECT_THAT(shown["reason"].get<std::string>(), HasSubstr("the process that ran it is gone"));
  const auto resumed = run_accelcal({"run", "--resume", "1", "--db", db, "--json"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  expect_exact_readings(db, 1);
  // Released at the end: the station takes a new run.
  EXPECT_TRUE(store::Store(db).leases().empty());
}

// A resume with a station file other than the run's is refused unless --station-changed, and
// then it is an event of the run.
TEST(StationLeases, ResumingOnAnotherStationFileIsExplicit) {
  const std::string db = temp_path("station-changed.db");
  SimStation s("001", "station-changed");
  ASSERT_TRUE(s.server);
  {
    Background first({"run", source_path(kPlan), "--station", s.station_file, "--db", db},
                     temp_path("station-changed-first.log"));
    ASSERT_TRUE(wait_for_readings(db, 10));
    first.kill(9);
  }
  std::string text = read_file(s.station_file);
  replace_all(text, "title = \"Simulated seed station, unit 001\"", "title = \"Moved station\"");
  const std::string moved = temp_path("moved-station.toml");
  std::ofstream(moved) << text;
  const auto refused = run_accelcal({"run", "--resume", "1", "--db", db, "--station", moved});
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr("moved-station.toml: this is not the station file run 1 "
                                     "started with; give --station-changed"));
  const auto resumed = run_accelcal(
      {"run", "--resume", "1", "--db", db, "--station", moved, "--station-changed", "--json"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const auto events = events_of(db, 1, "station");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_THAT(events[0], HasSubstr("resumed with another station file"));
  expect_exact_readings(db, 1);
}

// The PostgreSQL server goes away during a run (here the connection runs through a proxy that
// is stopped, then started again). Before, the run ended with exit 2 and the connection error,
// no resume advice; now it stops as interrupted (exit 1) with the resume command, and the
// resume completes it.
TEST(StationFaults, PostgresqlOutageInterruptsResumably) {
  ACCELCAL_NEED_POSTGRESQL();
  const std::string direct = fresh_postgresql_database("pg_outage");
  const std::string server = postgresql_server();  // postgresql://accelcal@127.0.0.1:PORT
  const int pg_port = std::stoi(server.substr(server.rfind(':') + 1));
  auto proxy = std::make_unique<LineProxy>(pg_port, std::vector<std::string>{"--raw"}, "pg-outage");
  ASSERT_GT(proxy->port, 0);
  const int proxy_port = proxy->port;
  const std::string db = "postgresql://accelcal@127.0.0.1:" + std::to_string(proxy_port) +
                         direct.substr(direct.rfind('/'));
  SimStation s("001", "pg-outage");
  ASSERT_TRUE(s.server);
  const std::string log = temp_path("pg-outage-run.log");
  Background run({"run", source_path(kPlan), "--station", s.station_file, "--db", db, "--json"},
                 log);
  ASSERT_TRUE(wait_for_readings(direct, 40)) << read_file(log + ".err");
  proxy.reset();  // the server is gone for the run
  const int status = run.wait(40.0);
  ASSERT_NE(status, -1) << "the run did not stop";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status << read_file(log + ".err");
  const auto j = json_of({0, read_file(log), ""});
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_THAT(j["resume"].get<std::string>(), HasSubstr("accelcal run --resume 1 --db " + db));
  // The server is back.
  proxy = std::make_unique<LineProxy>(pg_port, std::vector<std::string>{"--raw"}, "pg-outage-2",
                                      100.0, proxy_port);
  ASSERT_EQ(proxy->port, proxy_port);
  const auto resumed = run_accelcal({"run", "--resume", "1", "--db", db, "--json"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(json_of(resumed)["status"], "complete");
  expect_exact_readings(direct, 1);
  expect_positions_as_planned(direct, 1, kStationTolerance_deg);
}

// `--duration-s inf` serves until stopped (it had meant "stop now": the conversion to clock ticks
// overflowed); zero, negative and NaN durations are refused.
TEST(SimServerCommand, DurationIsForeverOrRefused) {
  const std::string station = source_path("examples/station/simulated-001.toml");
  for (const char* bad : {"0", "-1", "nan"}) {
    const auto r =
        run_accelcal({"sim-server", "--station", station, "--port", "0", "--duration-s", bad});
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_THAT(r.err, HasSubstr("--duration-s must be a positive number of seconds")) << bad;
  }
  const std::string log = temp_path("forever.log");
  Background server({"sim-server", "--station", station, "--port", "0", "--duration-s", "inf"},
                    log);
  EXPECT_THAT(wait_for_output(log, "DMM on", 5.0), HasSubstr("DMM on"));
  EXPECT_EQ(server.wait(1.0), -1) << "stopped at once";
  const int status = server.kill(SIGTERM);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
}

}  // namespace
}  // namespace accelcal::testing
