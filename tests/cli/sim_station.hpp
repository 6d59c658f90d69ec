// The simulated station of the CLI tests: `accelcal sim-server` on two free ports of
// 127.0.0.1 with a station file of its own, and the checks of what a run stored.
#pragma once

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "accelcal/store/store.hpp"
#include "run_command.hpp"

namespace accelcal::testing {

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
}

inline bool port_free(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return ok;
}

// A simulated station of one unit served by `accelcal sim-server` on two free ports, with a
// station file of its own pointing at them.
struct SimStation {
  int port = 0;
  std::string station_file;
  std::string log;
  std::unique_ptr<Background> server;

  SimStation(const std::string& unit, const std::string& tag,
             const std::vector<std::string>& faults = {},
             const std::map<std::string, std::string>& edits = {}) {
    std::string text = read_file(source_path("examples/station/simulated-" + unit + ".toml"));
    for (const auto& [from, to] : edits) replace_all(text, from, to);
    std::mt19937 rng(static_cast<unsigned>(::getpid()) * 7919u + std::hash<std::string>{}(tag));
    for (int attempt = 0; attempt < 20 && !server; ++attempt) {
      port = 20000 + static_cast<int>(rng() % 40000);
      if (!port_free(port) || !port_free(port + 1)) continue;
      station_file = temp_path(tag + "-station.toml");
      std::string t = text;
      replace_all(t, "127.0.0.1:5025", "127.0.0.1:" + std::to_string(port));
      replace_all(t, "127.0.0.1:5026", "127.0.0.1:" + std::to_string(port + 1));
      std::ofstream(station_file) << t;
      start(faults, tag);
    }
  }

  /// Points the station file's head, level, thermometer and chamber (all on the head's
  /// controller) at another port, e.g. a fault-injecting proxy's.
  void point_head_at(int other_port) { point(port + 1, other_port); }
  /// Points the station file's DMM at another port.
  void point_dmm_at(int other_port) { point(port, other_port); }

  void point(int from_port, int to_port) {
    std::string t = read_file(station_file);
    replace_all(t, "127.0.0.1:" + std::to_string(from_port) + "\"",
                "127.0.0.1:" + std::to_string(to_port) + "\"");
    std::ofstream(station_file) << t;
  }

  void start(const std::vector<std::string>& faults, const std::string& tag) {
    log = temp_path(tag + "-server.log");
    std::vector<std::string> args{"sim-server",         "--station",    station_file, "--port",
                                  std::to_string(port), "--duration-s", "100"};
    args.insert(args.end(), faults.begin(), faults.end());
    server = std::make_unique<Background>(args, log);
    if (wait_for_output(log, "DMM on", 5.0).find("DMM on") == std::string::npos) server.reset();
  }
};

inline nlohmann::json json_of(const CommandResult& r) {
  try {
    return nlohmann::json::parse(r.out);
  } catch (const std::exception&) {
    ADD_FAILURE() << "not JSON: " << r.out << "\nstderr: " << r.err;
    return {};
  }
}

// The run's readings: exactly the planned ones, each step whole (10 samples), no step twice.
inline void expect_exact_readings(const std::string& db, int run_id) {
  const auto csv = run_accelcal({"db", "export", std::to_string(run_id), "--db", db});
  ASSERT_EQ(csv.status, 0) << csv.err;
  std::istringstream in(csv.out);
  std::string line;
  std::getline(in, line);
  std::map<std::string, int> per_position;
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    // unit,run,angle,direction,mounting,output
    const auto third = line.find(',', line.find(',', line.find(',') + 1) + 1);
    ++per_position[line.substr(0, third)];
  }
  EXPECT_EQ(rows, 320);
  EXPECT_EQ(per_position.size(), 32u);  // 8 runs x 4 positions
  for (const auto& [position, n] : per_position) EXPECT_EQ(n, 10) << position;
}

// tests/cli/line_proxy.py between `accelcal run` and an instrument on 127.0.0.1, with its
// fault rules (e.g. {"--cut", "up", "MOVE 180.*", "1"}); stops by itself after duration_s.
struct LineProxy {
  int port = 0;
  std::string log;
  std::unique_ptr<Background> process;

  LineProxy(int target_port, const std::vector<std::string>& rules, const std::string& tag,
            double duration_s = 100.0, int listen_port = 0) {
    log = temp_path(tag + "-proxy.log");
    std::vector<std::string> args{source_path("tests/cli/line_proxy.py"),
                                  "--target",
                                  std::to_string(target_port),
                                  "--listen",
                                  std::to_string(listen_port),
                                  "--duration-s",
                                  std::to_string(duration_s)};
    args.insert(args.end(), rules.begin(), rules.end());
    process = std::make_unique<Background>("python3", args, log);
    const std::string out = wait_for_output(log, "proxy on 127.0.0.1:", 10.0);
    const auto at = out.find("proxy on 127.0.0.1:");
    if (at != std::string::npos) port = std::stoi(out.substr(at + 19));
  }
};

// The position tolerance of the example station files: position_tolerance_deg's default for
// the default angle_decimals = 4 (docs/station-file.md), what the station verified against.
inline constexpr double kStationTolerance_deg = 1e-3;

// Every stored reading of the run was taken with the head at its planned angle: the head's
// own reading, stored with it, lies within `tolerance_deg` of the plan's (modulo a turn).
inline void expect_positions_as_planned(const std::string& db, long run_id, double tolerance_deg) {
  const store::Store s(db);
  const auto readings = s.readings(run_id);
  ASSERT_FALSE(readings.empty());
  int wrong = 0;
  for (const auto& r : readings) {
    ASSERT_TRUE(r.head_deg.has_value()) << "step " << r.step;
    double d = std::fmod(*r.head_deg - r.angle_deg, 360.0);
    if (d >= 180.0) d -= 360.0;
    if (d < -180.0) d += 360.0;
    if (std::abs(d) > tolerance_deg) {
      ++wrong;
      ADD_FAILURE() << "run " << run_id << " step " << r.step << " sample " << r.sample
                    << ": planned " << r.angle_deg << " deg, the head read " << *r.head_deg;
    }
  }
  EXPECT_EQ(wrong, 0);
}

// Every stored reading of the run was taken on the planned DMM range and integration time, as
// the DMM read them back.
inline void expect_dmm_as_planned(const std::string& db, long run_id, double range_V, double nplc) {
  const store::Store s(db);
  int wrong = 0;
  for (const auto& r : s.readings(run_id)) {
    if (r.range_V != range_V || r.nplc != nplc) {
      ++wrong;
      ADD_FAILURE() << "run " << run_id << " step " << r.step << " sample " << r.sample
                    << ": range " << r.range_V.value_or(-1) << " V, NPLC " << r.nplc.value_or(-1);
    }
  }
  EXPECT_EQ(wrong, 0);
}

/// The example campaign (examples/station/campaign-001.toml), two of its runs, run on a
/// simulated station into `db` (a file or a PostgreSQL URL): what certificates are issued from.
inline void run_campaign_into(const std::string& db, const std::string& name) {
  std::string plan = read_file(source_path("examples/station/campaign-001.toml"));
  replace_all(plan, "runs = 8", "runs = 2");
  const std::string plan_file = temp_path(name + "-plan.toml");
  std::ofstream(plan_file) << plan;
  SimStation s("001", name);
  EXPECT_TRUE(s.server);
  const auto r = run_accelcal({"run", plan_file, "--station", s.station_file, "--db", db});
  EXPECT_EQ(r.status, 0) << r.err;
}

/// run_campaign_into a new SQLite database of the test's own.
inline std::string campaign_database(const std::string& name) {
  const std::string db = temp_path(name);
  std::remove(db.c_str());
  run_campaign_into(db, name);
  return db;
}

}  // namespace accelcal::testing
