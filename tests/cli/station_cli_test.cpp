// The station end to end: `accelcal sim-server` and `accelcal run` as separate processes talking
// TCP on 127.0.0.1, faults injected at the server, the sequencer killed and resumed. Every wait
// is bounded (run_accelcal's 60 s limit, the servers' --duration-s, explicit deadlines).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/socket.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "postgresql_db.hpp"
#include "run_command.hpp"
#include "sim_station.hpp"
#include "small_disk.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;

// The seed's campaign, 2 units x 8 runs x 4 positions x 10 readings, through the servers, in
// under a minute; each run's K1 lies within its expanded uncertainty (k = 2, from the
// instruments) of the simulator's true value.
// fit, budget and report of a stored run need nothing but the database and the run (the plan is
// stored with it), and give the same coefficients and U: one analysis behind all three.
void expect_one_analysis(const std::string& db, int run_id) {
  const std::string id = std::to_string(run_id);
  const auto fit = run_accelcal({"fit", "--db", db, "--run", id, "--json"});
  ASSERT_EQ(fit.status, 0) << fit.err;
  const auto budget = run_accelcal({"budget", "--db", db, "--run", id, "--json"});
  ASSERT_EQ(budget.status, 0) << budget.err;
  const auto report = run_accelcal({"report", "--run", id, "--db", db, "--json", "--mc", "10000"});
  ASSERT_EQ(report.status, 0) << report.err;
  const auto f = json_of(fit), b = json_of(budget), r = json_of(report);
  const auto& fits = f["fits"];
  ASSERT_EQ(fits.size(), b["runs"].size());
  ASSERT_EQ(fits, r["fit"]["fits"]);
  EXPECT_EQ(f["summaries"], r["fit"]["summaries"]);
  const std::vector<std::pair<const char*, const char*>> keys{
      {"k1_mA_per_g", "K1"}, {"k0_ug", "K0"}, {"k2_ug_per_g2", "K2"}, {"delta_o_urad", "delta_o"}};
  for (std::size_t i = 0; i < fits.size(); ++i) {
    EXPECT_EQ(fits[i]["uncertainty_basis"], "instruments");
    const auto& outputs = b["runs"][i]["budget"]["outputs"];
    for (std::size_t q = 0; q < keys.size(); ++q) {
      const auto& [key, name] = keys[q];
      ASSERT_EQ(outputs[q]["name"], name);
      const double v = fits[i][key].get<double>();
      EXPECT_NEAR(v, outputs[q]["value"].get<double>(), 1e-9 * std::abs(v) + 1e-12) << key;
      EXPECT_EQ(fits[i]["std_uncertainty"][key], outputs[q]["std_uncertainty"]) << key;
      EXPECT_EQ(fits[i]["expanded_uncertainty"][key], outputs[q]["expanded_uncertainty"]) << key;
    }
  }
  EXPECT_EQ(b["runs"], r["budget"]["runs"]);
  EXPECT_EQ(b["repeatability"], r["budget"]["repeatability"]);
}

TEST(CliStation, SeedCampaignEndToEnd) {
  const auto start = std::chrono::steady_clock::now();
  const std::string db = temp_path("campaign.db");
  const std::map<std::string, double> true_k1{{"001", 0.199835}, {"002", 0.199879}};
  for (const auto& [unit, k1] : true_k1) {
    SimStation s(unit, "campaign-" + unit);
    ASSERT_TRUE(s.server) << "the sim-server did not start";
    const auto r = run_accelcal({"run", source_path("examples/station/campaign-" + unit + ".toml"),
                                 "--station", s.station_file, "--db", db, "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = json_of(r);
    EXPECT_EQ(j["status"], "complete");
    const auto& fits = j["fit"]["fits"];
    ASSERT_EQ(fits.size(), 8u);
    for (const auto& f : fits) {
      const double u = f["std_uncertainty"]["k1_mA_per_g"].get<double>();
      EXPECT_EQ(f["uncertainty_basis"], "instruments");
      EXPECT_NEAR(f["k1_mA_per_g"].get<double>(), k1, 2.0 * u) << unit << " run " << f["run"];
    }
    expect_exact_readings(db, j["run_id"].get<int>());
    // The run's budget is stored with it: the spread test of its 8 runs is there.
    const auto shown = json_of(
        run_accelcal({"db", "show", std::to_string(j["run_id"].get<int>()), "--db", db, "--json"}));
    EXPECT_EQ(shown["budget"]["runs"].size(), 8u);
    EXPECT_FALSE(shown["budget"]["repeatability"].empty());
    expect_one_analysis(db, j["run_id"].get<int>());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ campaign ] 2 units x 8 runs x 4 positions in " << seconds << " s\n";
  EXPECT_LT(seconds, 60.0);
  const auto list = run_accelcal({"db", "list", "--db", db, "--json"});
  ASSERT_EQ(list.status, 0);
  EXPECT_EQ(json_of(list).size(), 2u);
}

// The server drops the DMM link, answers garbage and stalls past the timeout, once each: the
// run rides through all three and completes with exactly the planned readings.
TEST(CliStation, TransientFaultsDoNotCostReadings) {
  const std::string db = temp_path("faults.db");
  // 1 NPLC: a READ? of 10 readings then has a 3.4 s deadline, which the 4 s stall exceeds.
  SimStation s("001", "faults",
               {"--drop-at", "8", "--garbage-at", "15", "--stall-at", "22", "--stall-ms", "4000"},
               {{"nplc = 10", "nplc = 1"}});
  ASSERT_TRUE(s.server);
  const auto r = run_accelcal({"run", source_path("examples/station/campaign-001.toml"),
                               "--station", s.station_file, "--db", db, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json_of(r)["status"], "complete");
  expect_exact_readings(db, 1);
}

// A station set up otherwise than the plan's budget assumed (issue 17): the 10 V range at
// 1 NPLC against a plan budgeted for the 1 V range at 10 NPLC. Both are warned before the first
// reading, are events of the stored run, and the run stores what it used with every reading.
TEST(CliStation, DmmSetUpOtherThanBudgetedIsWarned) {
  const std::string db = temp_path("departures.db");
  SimStation s("001", "departures", {},
               {{"range_V = 1\n", "range_V = 10\n"}, {"nplc = 10", "nplc = 1"}});
  ASSERT_TRUE(s.server);
  std::string plan = read_file(source_path("examples/station/campaign-001.toml"));
  replace_all(plan, "interval = \"1y\"\n\n[resistor]",
              "interval = \"1y\"\nnplc = 10\n\n[resistor]");
  replace_all(plan, "runs = 8", "runs = 2");  // two runs are enough to say it
  const std::string plan_file = temp_path("departures-plan.toml");
  std::ofstream(plan_file) << plan;
  const auto r = run_accelcal({"run", plan_file, "--station", s.station_file, "--db", db});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("warning: the station's DMM measures on its 10 V range"));
  EXPECT_THAT(r.err, HasSubstr("where the plan's budget is for the 1 V range"));
  EXPECT_THAT(r.err, HasSubstr("integrates over 1 power-line cycles"));
  // Stored in order: both warnings before the DMM was first spoken to (its identity), then
  // the settings it was given.
  const auto shown = json_of(run_accelcal({"db", "show", "1", "--db", db, "--json"}));
  std::vector<std::string> kinds;
  std::size_t set_up = 0;
  for (const auto& e : shown["events"]) {
    kinds.push_back(e["kind"].get<std::string>());
    if (e["message"].get<std::string>().find("DMM set up for DC volts, 10 V range, 1 NPLC") !=
        std::string::npos)
      set_up = kinds.size();
  }
  ASSERT_GE(kinds.size(), 4u) << shown["events"].dump();
  EXPECT_EQ(kinds[0], "warning");
  EXPECT_EQ(kinds[1], "warning");
  EXPECT_EQ(kinds[2], "instrument");  // the DMM's identity: the first thing sent to it
  EXPECT_EQ(set_up, 4u) << shown["events"].dump();
  // The same plan on a station set up as budgeted says nothing.
  SimStation agreeing("001", "agreeing");
  ASSERT_TRUE(agreeing.server);
  const auto quiet = run_accelcal(
      {"run", plan_file, "--station", agreeing.station_file, "--db", temp_path("agreeing.db")});
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_THAT(quiet.err, ::testing::Not(HasSubstr("warning")));
}

// The unit's last calibration (issue 17): a second calibration of unit 001 whose K1 moved by
// 0.5 % (the simulator's unit changed) is warned by fit, report and run with its E_n; one that
// agrees is not.
TEST(CliStation, ChangeSinceTheLastCalibrationIsWarned) {
  const std::string db = temp_path("recalibration.db");
  std::string plan = read_file(source_path("examples/station/campaign-001.toml"));
  replace_all(plan, "runs = 8", "runs = 2");
  const std::string plan_file = temp_path("recalibration-plan.toml");
  std::ofstream(plan_file) << plan;
  auto calibrate = [&](const std::string& tag, const std::map<std::string, std::string>& edits) {
    SimStation s("001", tag, {}, edits);
    EXPECT_TRUE(s.server);
    return run_accelcal({"run", plan_file, "--station", s.station_file, "--db", db});
  };
  const auto first = calibrate("first", {});
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_THAT(first.out, ::testing::Not(HasSubstr("last calibration")));
  const auto same = calibrate("same", {});
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_THAT(same.out, ::testing::Not(HasSubstr("last calibration")));
  const auto moved = calibrate("moved", {{"k1_mA_per_g = 0.199835", "k1_mA_per_g = 0.200834"}});
  ASSERT_EQ(moved.status, 0) << moved.err;
  EXPECT_THAT(moved.out, HasSubstr("warning: unit 001 at 23.0 °C: K1 = 0.20083"));
  EXPECT_THAT(moved.out, HasSubstr("where its last calibration (run 2,"));
  EXPECT_THAT(moved.out, HasSubstr("more than the two calibrations' uncertainties allow"));
  const auto fit = json_of(run_accelcal({"fit", "--db", db, "--run", "3", "--json"}));
  bool warned = false;
  for (const auto& w : fit["warnings"]) {
    warned = warned || w.get<std::string>().find("E_n = ") != std::string::npos;
  }
  EXPECT_TRUE(warned) << fit["warnings"].dump();
  const auto report = json_of(run_accelcal({"report", "--run", "3", "--db", db, "--json"}));
  EXPECT_EQ(report["fit"]["warnings"], fit["warnings"]);
}

// Waits (at most 30 s) until run 1 is recorded in `db`: a delay before a kill counts from
// there, since on a loaded machine (a sanitizer build) the process may take longer than the
// shortest delay to get that far, and a kill before it is not the case under test.
void wait_for_run_record(const std::string& db) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (run_accelcal({"db", "show", "1", "--db", db}).status != 0 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// kill -9 of the sequencer at a random moment, then --resume: the run completes with exactly
// the planned readings, none lost and none twice.
TEST(CliStation, KillNineAndResume) {
  const std::string db = temp_path("kill.db");
  SimStation s("001", "kill");
  ASSERT_TRUE(s.server);
  std::random_device rd;
  const double delay_s = std::uniform_real_distribution<double>(0.5, 3.5)(rd);
  std::cout << "[ kill -9 ] after " << delay_s << " s of the run\n";
  {
    Background run({"run", source_path("examples/station/campaign-001.toml"), "--station",
                    s.station_file, "--db", db},
                   temp_path("kill-run.log"));
    wait_for_run_record(db);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
    run.kill(9);
  }
  const auto before = run_accelcal({"db", "show", "1", "--db", db, "--json"});
  ASSERT_EQ(before.status, 0) << before.err;
  const int had = json_of(before)["readings"].get<int>();
  std::cout << "[ kill -9 ] " << had << " readings stored before the kill\n";
  EXPECT_EQ(had % 10, 0);
  const auto resumed = run_accelcal({"run", "--resume", "1", "--db", db, "--json"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(json_of(resumed)["status"], "complete");
  expect_exact_readings(db, 1);
}

// Ctrl-C (SIGINT) finishes the step in hand and stops: exit status 1, the run interrupted with
// the reason, and resumable to exactly the planned readings.
TEST(CliStation, CtrlCStopsCleanly) {
  const std::string db = temp_path("sigint.db");
  SimStation s("001", "sigint");
  ASSERT_TRUE(s.server);
  {
    Background run({"run", source_path("examples/station/campaign-001.toml"), "--station",
                    s.station_file, "--db", db},
                   temp_path("sigint-run.log"));
    wait_for_run_record(db);
    std::this_thread::sleep_for(std::chrono::milliseconds(1200));
    ::kill(run.pid(), SIGINT);
    const int status = run.wait(20.0);
    ASSERT_NE(status, -1) << "the run did not stop on SIGINT";
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1);
  }
  const auto shown = json_of(run_accelcal({"db", "show", "1", "--db", db, "--json"}));
  EXPECT_EQ(shown["status"], "interrupted");
  EXPECT_EQ(shown["reason"], "stopped by the operator");
  EXPECT_EQ(shown["readings"].get<int>() % 10, 0);
  const auto resumed = run_accelcal({"run", "--resume", "1", "--db", db, "--json"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  expect_exact_readings(db, 1);
}

// A full disk: the database on a small tmpfs almost filled by another file. The run stops with
// a clear message, exit status 1, its readings intact; with space freed, --resume completes it.
// Needs the right to mount a tmpfs (root on the project's machines); skipped, saying so, where
// that is refused.
TEST(CliStation, FullDiskStopsCleanlyAndResumes) {
  SmallDisk disk("small-disk", "4m");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here: " << disk.why();
  const std::filesystem::path dir = disk.dir();
  struct statvfs fs {};
  ASSERT_EQ(::statvfs(dir.c_str(), &fs), 0);
  const auto free_bytes = static_cast<std::size_t>(fs.f_bavail) * fs.f_frsize;
  const std::string filler = (dir / "filler").string();
  {
    std::ofstream f(filler, std::ios::binary);
    const std::string block(4096, 'x');
    // Left free: 512 KiB, of which creating the database takes about 290 KiB of write-ahead
    // log (schema 8), so that some steps are stored before the disk fills, and not all 32.
    for (std::size_t n = 0; n + 4096 + 512 * 1024 < free_bytes; n += 4096) f << block;
  }
  const std::string db = (dir / "run.db").string();
  SimStation s("001", "full-disk");
  ASSERT_TRUE(s.server);
  const auto r = run_accelcal({"run", source_path("examples/station/campaign-001.toml"),
                               "--station", s.station_file, "--db", db});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("the disk is full: free space, then resume the run"));
  std::filesystem::remove(filler);
  const auto shown = json_of(run_accelcal({"db", "show", "1", "--db", db, "--json"}));
  std::cout << "[ full disk ] " << shown["readings"] << " readings stored when the disk filled\n";
  EXPECT_GT(shown["readings"].get<int>(), 0);
  EXPECT_EQ(shown["readings"].get<int>() % 10, 0);
  const auto resumed = run_accelcal({"run", "--resume", "1", "--db", db, "--json"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  expect_exact_readings(db, 1);
}

// The station going away is not transient for long: the run stops, marked interrupted with the
// reason, exit status 1; with the station back, --resume completes it.
TEST(CliStation, LostStationInterruptsAndResumes) {
  const std::string db = temp_path("lost.db");
  auto s = std::make_unique<SimStation>("001", "lost");
  ASSERT_TRUE(s->server);
  {
    Background run({"run", source_path("examples/station/campaign-001.toml"), "--station",
                    s->station_file, "--db", db},
                   temp_path("lost-run.log"));
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    s->server->kill(9);
    const int status = run.wait(30.0);
    ASSERT_NE(status, -1) << "the run did not stop";
    EXPECT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1);
    EXPECT_THAT(read_file(temp_path("lost-run.log") + ".err"), HasSubstr("interrupted after"));
  }
  const auto shown = json_of(run_accelcal({"db", "show", "1", "--db", db, "--json"}));
  EXPECT_EQ(shown["status"], "interrupted");
  EXPECT_THAT(shown["reason"].get<std::string>(), HasSubstr("disconnected"));
  s->start({}, "lost-again");
  ASSERT_TRUE(s->server);
  const auto resumed =
      run_accelcal({"run", "--resume", "1", "--station", s->station_file, "--db", db, "--json"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  expect_exact_readings(db, 1);
}

// PyVISA (pyvisa-py, Debian's python3-pyvisa-py) as the client: identification, configuration
// with its error queue, readings, and a bad command that shows in the queue.
TEST(CliStation, PyVisaTalksToTheSimServer) {
  SimStation s("001", "pyvisa");
  ASSERT_TRUE(s.server);
  const std::string out = temp_path("pyvisa.json");
  const std::string cmd = "timeout 30 /usr/bin/python3 " +
                          source_path("tests/cli/pyvisa_client.py") + " " + std::to_string(s.port) +
                          " > " + out + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_file(out);
  const auto j = nlohmann::json::parse(read_file(out));
  EXPECT_THAT(j["identity"].get<std::string>(), HasSubstr("34401A"));
  EXPECT_EQ(j["error"], "+0,\"No error\"");
  ASSERT_EQ(j["readings"].size(), 5u);
  for (const auto& v : j["readings"]) EXPECT_LT(std::abs(v.get<double>()), 1.0);
  EXPECT_EQ(j["after_bad_command"], "-113,\"Undefined header\"");
}

// Temperature steps: the chamber is set and soaked before each set point's runs, every reading
// carries the chamber's temperature, and tempco on the exported run recovers the simulator's
// scale-factor coefficient (20 ppm/degC) within its stated uncertainty (k = 3).
TEST(CliStation, TemperatureStepsWithSoak) {
  const std::string db = temp_path("temperature.db");
  SimStation s("001", "temperature", {}, {{"time_scale = 100 ", "time_scale = 1000 "}});
  ASSERT_TRUE(s.server);
  const auto r = run_accelcal({"run", source_path("examples/station/campaign-001-temperature.toml"),
                               "--station", s.station_file, "--db", db, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto shown = json_of(run_accelcal({"db", "show", "1", "--db", db, "--json"}));
  int soaked = 0;
  for (const auto& e : shown["events"]) {
    soaked += e["message"].get<std::string>().rfind("soaked at", 0) == 0 ? 1 : 0;
  }
  EXPECT_EQ(soaked, 2);
  // The campaign's results are per set point: 2 runs at 20 degC and 2 at 40 degC, never pooled.
  const auto fit = json_of(run_accelcal({"fit", "--db", db, "--run", "1", "--json"}));
  std::map<long, int> runs_at;
  for (const auto& sm : fit["summaries"]) {
    if (sm["quantity"] != "k1_mA_per_g") continue;
    ASSERT_TRUE(sm["temperature_C"].is_number()) << sm;
    runs_at[std::lround(sm["temperature_C"].get<double>())] = sm["n"].get<int>();
    EXPECT_TRUE(sm["mean_uncertainty"].is_object());
  }
  EXPECT_EQ(runs_at, (std::map<long, int>{{20, 2}, {40, 2}}));
  const auto budget = json_of(run_accelcal({"budget", "--db", db, "--run", "1", "--json"}));
  std::set<long> spread_at;
  for (const auto& t : budget["repeatability"])
    spread_at.insert(std::lround(t["temperature_C"].get<double>()));
  EXPECT_EQ(spread_at, (std::set<long>{20, 40}));
  const std::string csv = temp_path("temperature.csv");
  ASSERT_EQ(run_accelcal({"db", "export", "1", "--db", db, "--out", csv}).status, 0);
  std::istringstream in(read_file(csv));
  std::string line;
  std::getline(in, line);
  EXPECT_THAT(line, HasSubstr("temperature_C"));
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    const double t = std::stod(line.substr(line.rfind(',') + 1));
    EXPECT_TRUE(std::abs(t - 20.0) < 0.15 || std::abs(t - 40.0) < 0.15) << line;
  }
  EXPECT_EQ(rows, 2 * 2 * 4 * 5);
  // The exported file has no plan: its site's gravity (examples/station/campaign-001-temperature
  // .toml) is given as the stored run's plan gives it.
  const auto tc = run_accelcal(
      {"tempco", csv, "--resistance-ohm", "500", "--gravity-m-s2", "9.801486", "--json"});
  ASSERT_EQ(tc.status, 0) << tc.err;
  const auto j = json_of(tc);
  const auto& unit = j["units"][0];
  EXPECT_NEAR(unit["scale_factor_tc_ppm_per_C"].get<double>(), 20.0,
              3.0 * unit["scale_factor_tc_std_uncertainty"].get<double>())
      << tc.out;
  // Issue 19: the stored campaign itself, R from its plan, gives the same coefficients as its
  // exported file.
  const auto stored = run_accelcal({"tempco", "--db", db, "--run", "1", "--json"});
  ASSERT_EQ(stored.status, 0) << stored.err;
  const auto stored_json = json_of(stored);
  const auto& from_db = stored_json["units"][0];
  for (const char* key : {"scale_factor_tc_ppm_per_C", "scale_factor_tc_std_uncertainty",
                          "bias_tc_ug_per_C", "bias_tc_std_uncertainty"}) {
    ASSERT_TRUE(unit.contains(key) && from_db.contains(key)) << key;
    EXPECT_NEAR(from_db[key].get<double>(), unit[key].get<double>(),
                1e-12 * std::max(1.0, std::abs(unit[key].get<double>())))
        << key;
  }
  EXPECT_EQ(from_db["runs"], unit["runs"]);
  // ... and its report has the temperature section with the same coefficients.
  const auto report = json_of(run_accelcal({"report", "--run", "1", "--db", db, "--json"}));
  ASSERT_TRUE(report["temperature"].is_object()) << report["temperature"];
  EXPECT_NEAR(report["temperature"]["units"][0]["scale_factor_tc_ppm_per_C"].get<double>(),
              from_db["scale_factor_tc_ppm_per_C"].get<double>(), 1e-9);
  EXPECT_EQ(report["temperature"]["units"][0]["runs_in_order"]["temperature_C"].size(), 4u);
}

// The example temperature campaign cut to one run at one set point, 30 °C: one soak.
std::string one_soak_plan(const std::string& name) {
  std::string plan = read_file(source_path("examples/station/campaign-001-temperature.toml"));
  replace_all(plan, "runs = 2 ", "runs = 1 ");
  replace_all(plan, "temperatures_C = [20, 40]", "temperatures_C = [30]");
  const std::string plan_file = temp_path(name);
  std::ofstream(plan_file, std::ios::trunc) << plan;
  return plan_file;
}

// Issue 19: on a terminal, a chamber soak shows the chamber's reading, its distance to the set
// point and the time still to hold (the run under script(1), which gives it a terminal).
TEST(CliStation, SoakShownOnATerminal) {
  const std::string db = temp_path("soak-terminal.db");
  const std::string plan_file = one_soak_plan("soak-terminal-plan.toml");
  SimStation s("001", "soak-terminal");
  ASSERT_TRUE(s.server);
  const std::string command = std::string(ACCELCAL_BINARY) + " run '" + plan_file +
                              "' --station '" + s.station_file + "' --db '" + db + "'";
  const auto r = run_program("script", {"-qfec", command, "/dev/null"});
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("soaking at 30 °C: chamber "));
  EXPECT_THAT(r.out, HasSubstr(" to hold"));  // before it is within the tolerance
  EXPECT_THAT(r.out, ::testing::ContainsRegex("of 0:05:00 held, [0-9:]+ left"));
}

// Issue 20: with its output in a log file, a run writes a line per step while it runs (each
// flushed), and a line per minute of a soak; the default off a terminal, or --progress lines.
TEST(CliStation, ProgressLinesInALog) {
  const std::string db = temp_path("progress-log.db");
  const std::string plan_file = one_soak_plan("progress-log-plan.toml");
  SimStation s("001", "progress-log");
  ASSERT_TRUE(s.server);
  const std::string log = temp_path("progress-run.log");
  Background run({"run", plan_file, "--station", s.station_file, "--db", db}, log);
  // While the run goes on: the soak's lines, then the first step's.
  const std::string soaking = wait_for_output(log, "soaking at 30 °C: chamber", 60.0);
  EXPECT_THAT(soaking, HasSubstr("soaking at 30 °C: chamber"));
  const std::string first = wait_for_output(log, "step 1/4", 60.0);
  ASSERT_THAT(first, HasSubstr("step 1/4"));
  EXPECT_THAT(first, ::testing::Not(HasSubstr("step 4/4")));  // seen before the end
  EXPECT_EQ(run.wait(60.0), 0);
  const std::string all = read_file(log);
  for (const char* step : {"step 2/4", "step 3/4", "step 4/4"}) EXPECT_THAT(all, HasSubstr(step));
  // A soak of 300 s on the station's clock: a line at its start and one per minute.
  int soak_lines = 0;
  for (auto at = all.find("soaking at"); at != std::string::npos;
       at = all.find("soaking at", at + 1))
    ++soak_lines;
  EXPECT_GE(soak_lines, 5) << all;
}

// Issue 20: fit --partial on an interrupted run fits its complete tumbles and names the others;
// without it, the incomplete tumble is refused as before.
TEST(CliStation, PartialFitOfAnInterruptedRun) {
  const std::string db = temp_path("partial.db");
  SimStation s("001", "partial");
  ASSERT_TRUE(s.server);
  {
    Background run({"run", source_path("examples/station/campaign-001.toml"), "--station",
                    s.station_file, "--db", db},
                   temp_path("partial-run.log"));
    // Until two tumbles and a part of the third are stored (each tumble 40 readings).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    int readings = 0;
    while (std::chrono::steady_clock::now() < deadline) {
      const auto shown = run_accelcal({"db", "show", "1", "--db", db, "--json"});
      if (shown.status == 0) readings = json_of(shown)["readings"].get<int>();
      if (readings >= 90) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    run.kill(9);
  }
  const int readings = json_of(run_accelcal({"db", "show", "1", "--db", db, "--json"}))["readings"];
  ASSERT_GE(readings, 90);
  const int complete = readings / 40;
  const auto whole = run_accelcal({"fit", "--db", db, "--run", "1"});
  if (readings % 40 != 0) {
    EXPECT_EQ(whole.status, 2);
    EXPECT_THAT(whole.err, HasSubstr("missing angle"));
  }
  const auto partial = run_accelcal({"fit", "--db", db, "--run", "1", "--partial", "--json"});
  ASSERT_EQ(partial.status, 0) << partial.err;
  const auto j = json_of(partial);
  EXPECT_EQ(j["fits"].size(), static_cast<std::size_t>(complete));
  EXPECT_EQ(j["preliminary"]["left_out"].size(), readings % 40 != 0 ? 1u : 0u);
  EXPECT_THAT(partial.err, HasSubstr("preliminary"));
}

// A CSV imported into the database fits as the file does; exported again, it reads back the
// same; budget reads the stored run too.
TEST(CliDb, ImportExportFit) {
  const std::string db = temp_path("import.db");
  const std::string csv = source_path("examples/long-form/sn1042.csv");
  const auto imported = run_accelcal({"db", "import", csv, "--db", db});
  ASSERT_EQ(imported.status, 0) << imported.err;
  EXPECT_THAT(imported.out, HasSubstr("imported 1 run(s)"));
  const auto from_file = run_accelcal({"fit", csv, "--resistance-ohm", "500", "--json"});
  const auto from_db =
      run_accelcal({"fit", "--db", db, "--run", "1", "--resistance-ohm", "500", "--json"});
  ASSERT_EQ(from_file.status, 0) << from_file.err;
  ASSERT_EQ(from_db.status, 0) << from_db.err;
  const auto a = json_of(from_file)["fits"][0];
  const auto b = json_of(from_db)["fits"][0];
  for (const char* key : {"k1_mA_per_g", "k0_ug", "k2_ug_per_g2", "delta_o_urad"}) {
    EXPECT_NEAR(a[key].get<double>(), b[key].get<double>(),
                1e-12 * std::max(1.0, std::abs(a[key].get<double>())))
        << key;
  }
  const std::string exported = temp_path("exported.csv");
  ASSERT_EQ(run_accelcal({"db", "export", "1", "--db", db, "--out", exported}).status, 0);
  const auto refit = run_accelcal({"fit", exported, "--resistance-ohm", "500", "--json"});
  ASSERT_EQ(refit.status, 0) << refit.err;
  EXPECT_NEAR(json_of(refit)["fits"][0]["k1_mA_per_g"].get<double>(),
              a["k1_mA_per_g"].get<double>(), 1e-12);
  const auto budget = run_accelcal({"budget", source_path("examples/yu-xiong-2018/plan.toml"),
                                    "--db", db, "--run", "1", "--json"});
  ASSERT_EQ(budget.status, 0) << budget.err;
  EXPECT_EQ(json_of(budget)["runs"].size(), 3u);  // the file's three runs, one stored run
  const auto missing = run_accelcal({"fit", "--db", db, "--run", "9"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.err, HasSubstr("no run 9 in the database"));
}

// Two stations of a lab run their campaigns at the same time into one PostgreSQL database: each
// run gets exactly its planned readings, and db, fit and budget read them from the server as
// they do from a file.
TEST(CliStation, TwoStationsShareAPostgresqlDatabase) {
  ACCELCAL_NEED_POSTGRESQL();
  const std::string db = fresh_postgresql_database("cli_shared");
  SimStation s1("001", "pg-001");
  SimStation s2("002", "pg-002");
  ASSERT_TRUE(s1.server && s2.server);
  std::vector<std::string> logs{temp_path("pg-run-1.json"), temp_path("pg-run-2.json")};
  {
    Background a({"run", source_path("examples/station/campaign-001.toml"), "--station",
                  s1.station_file, "--db", db, "--json"},
                 logs[0]);
    Background b({"run", source_path("examples/station/campaign-002.toml"), "--station",
                  s2.station_file, "--db", db, "--json"},
                 logs[1]);
    const int sa = a.wait(60.0);
    const int sb = b.wait(60.0);
    ASSERT_TRUE(WIFEXITED(sa) && WEXITSTATUS(sa) == 0) << read_file(logs[0] + ".err");
    ASSERT_TRUE(WIFEXITED(sb) && WEXITSTATUS(sb) == 0) << read_file(logs[1] + ".err");
  }
  std::set<int> ids;
  for (const auto& log : logs) {
    const auto j = nlohmann::json::parse(read_file(log));
    EXPECT_EQ(j["status"], "complete");
    ids.insert(j["run_id"].get<int>());
    expect_exact_readings(db, j["run_id"].get<int>());
  }
  EXPECT_EQ(ids, (std::set<int>{1, 2}));
  const auto list = run_accelcal({"db", "list", "--db", db, "--json"});
  ASSERT_EQ(list.status, 0) << list.err;
  EXPECT_EQ(json_of(list).size(), 2u);
  const auto fit =
      run_accelcal({"fit", "--db", db, "--run", "2", "--resistance-ohm", "500", "--json"});
  ASSERT_EQ(fit.status, 0) << fit.err;
  EXPECT_EQ(json_of(fit)["fits"].size(), 8u);
  const auto budget = run_accelcal({"budget", source_path("examples/yu-xiong-2018/plan.toml"),
                                    "--db", db, "--run", "1", "--json"});
  ASSERT_EQ(budget.status, 0) << budget.err;
  EXPECT_EQ(json_of(budget)["runs"].size(), 8u);
  const auto shown = run_accelcal({"db", "show", "1", "--db", db, "--json"});
  ASSERT_EQ(shown.status, 0) << shown.err;
  EXPECT_FALSE(json_of(shown)["events"].empty());
  EXPECT_EQ(json_of(shown)["budget"]["runs"].size(), 8u);
  // The report of a run on the server, from the plan stored with it.
  const std::string html = temp_path("pg-run-2.html");
  const auto report = run_accelcal({"report", "2", "--db", db, "--html", html, "--json"});
  ASSERT_EQ(report.status, 0) << report.err;
  const auto doc = json_of(report);
  ASSERT_FALSE(doc["identification"]["instruments"].empty());  // what answered *IDN?
  EXPECT_EQ(doc["identification"]["instruments"][0]["role"], "dmm");
  EXPECT_EQ(doc["budget"]["runs"].size(), 8u);
  const auto checked = run_program("python3", {source_path("tests/report/check_report.py"), html,
                                               "--expect-charts", "chart-pareto,chart-mc"});
  EXPECT_EQ(checked.status, 0) << checked.out;
  // A server that is not there: bad input (2), named without its password.
  const auto down = run_accelcal({"db", "list", "--db", "postgresql://lab:pw@127.0.0.1:1/runs"});
  EXPECT_EQ(down.status, 2);
  EXPECT_THAT(down.err, HasSubstr("postgresql://lab@127.0.0.1:1/runs"));
  EXPECT_THAT(down.err, ::testing::Not(HasSubstr("pw")));
}

TEST(CliStation, BadStationAndPlanFiles) {
  const std::string plan = source_path("examples/station/campaign-001.toml");
  auto station_with = [](const std::string& name, const std::string& from, const std::string& to) {
    std::string t = read_file(source_path("examples/station/simulated-001.toml"));
    replace_all(t, from, to);
    const std::string f = temp_path(name);
    std::ofstream(f) << t;
    return f;
  };
  struct Case {
    std::string file;
    std::string message;
  } cases[] = {
      {station_with("port.toml", "127.0.0.1:5025", "127.0.0.1:99999"),
       "port.toml:13:7 (field 'dmm.tcp'): tcp: port must lie in 1..65535, got 99999"},
      {station_with("notcp.toml", "tcp = \"127.0.0.1:5025\"", "tcpp = \"x\""),
       "notcp.toml:13:1 (field 'dmm.tcpp'): unknown key 'tcpp' in dmm"},
      {station_with("regex.toml", "POS ([-+0-9.eE]+)", "POS ([-+0-9.eE]+"),
       "is not a regular expression"},
      {station_with("nogroup.toml", "POS ([-+0-9.eE]+)", "POS [-+0-9.eE]+"),
       "position_reply must capture the angle in a group"},
      {station_with("nplc.toml", "nplc = 10", "nplc = 1000"), "nplc must lie in [0.02, 100]"},
  };
  for (const auto& c : cases) {
    const auto r = run_accelcal({"run", plan, "--station", c.file, "--db", temp_path("bad.db")});
    EXPECT_EQ(r.status, 2) << c.file;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.file;
  }
  // A plan without [sequence], and one whose sequence is malformed.
  const auto no_seq = run_accelcal({"run", source_path("examples/yu-xiong-2018/plan.toml"),
                                    "--station", cases[0].file, "--db", temp_path("bad.db")});
  EXPECT_EQ(no_seq.status, 2);
  EXPECT_THAT(no_seq.err, HasSubstr("the plan has no [sequence] table"));
  std::string text = read_file(plan);
  replace_all(text, "samples = 10", "samples = 2.5");
  const std::string bad_plan = temp_path("bad-plan.toml");
  std::ofstream(bad_plan) << text;
  const auto bad_samples = run_accelcal({"run", bad_plan, "--station",
                                         source_path("examples/station/simulated-001.toml"), "--db",
                                         temp_path("bad.db")});
  EXPECT_EQ(bad_samples.status, 2);
  EXPECT_THAT(bad_samples.err,
              HasSubstr("(field 'sequence.samples'): samples must be a whole number"));
  const auto no_run = run_accelcal({"run", "--resume", "77", "--db", temp_path("bad.db")});
  EXPECT_EQ(no_run.status, 2);
  EXPECT_THAT(no_run.err, HasSubstr("no run 77 to resume"));
}

}  // namespace
}  // namespace accelcal::testing
