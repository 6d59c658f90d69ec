// The fault campaign of what is stored and certified (issue 39): each kind of fault that once
// ended in a wrong result with exit 0, tried on a database of its own: damaged stored records,
// clock jumps, overloads, concurrent issuers on both back ends, colliding outputs, a full disk
// during issue, slow HTTP clients and foreign Host headers. A fault is survived when it is
// refused with its reason and nothing wrong is stored or certified (no certificate issued over
// it). The summary states the faults tried and survived. Bounded: about 60 s.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "accelcal/core/utc.hpp"
#include "certificate_chain.hpp"
#include "postgresql_db.hpp"
#include "run_command.hpp"
#include "serve_probe.hpp"
#include "sim_station.hpp"
#include "small_disk.hpp"

namespace accelcal::testing {
namespace {

const std::string kLab = source_path("examples/lab/lab.toml");
const std::string kPlan = source_path("examples/station/campaign-001.toml");

// What a fault came to: empty when survived, else what went wrong; `tried` false when this
// machine cannot make the fault (no PostgreSQL, no tmpfs), with the reason in `what`.
struct Outcome {
  bool tried = true;
  std::string what;
};

struct Fault {
  std::string kind;
  std::string name;
  std::function<Outcome()> run;
};

std::string certificates_in(const std::string& db) {
  return run_accelcal({"certificate", "list", "--db", db, "--json"}).out;
}

// `args` must exit with `status` saying `why`, and leave the database's certificates as they
// were.
Outcome refused(const std::string& db, const std::vector<std::string>& args, int status,
                const std::string& why) {
  const std::string before = certificates_in(db);
  const auto r = run_accelcal(args);
  std::string wrong;
  if (r.status != status) wrong += "exit " + std::to_string(r.status) + "; ";
  if ((r.err + r.out).find(why) == std::string::npos) wrong += "no '" + why + "' in: " + r.err;
  if (certificates_in(db) != before) wrong += "; a certificate was issued";
  return {true, wrong};
}

std::vector<std::string> issue(const std::string& db, std::vector<std::string> more = {}) {
  std::vector<std::string> args{"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// The measured campaign's database with `from` changed to `to` in its bytes (the same length).
std::string damaged(const std::string& name, const std::string& from, const std::string& to) {
  const std::string db = campaign_database(name);
  std::string bytes = read_file(db);
  for (auto at = bytes.find(from); at != std::string::npos; at = bytes.find(from, at + 1))
    bytes.replace(at, from.size(), to);
  std::ofstream(db, std::ios::binary | std::ios::trunc) << bytes;
  return db;
}

// examples/long-form/sn1042.csv imported under the campaign's plan, with the sample `at` (a
// row's text) replaced and each row dated by `time_of(row)`; the database.
std::string imported(const std::string& name, const std::string& from, const std::string& to,
                     const std::function<std::string(int)>& time_of) {
  std::istringstream in(read_file(source_path("examples/long-form/sn1042.csv")));
  std::string out, line;
  int row = 0;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) continue;
    if (!from.empty() && line == from) line = to;
    out += line + (row == 0 ? ",time_utc" : "," + time_of(row)) + "\n";
    ++row;
  }
  const std::string file = temp_path(name + ".csv"), db = temp_path(name + ".db");
  std::ofstream(file) << out;
  std::filesystem::remove(db);
  EXPECT_EQ(run_accelcal({"db", "import", file, "--db", db, "--plan", kPlan}).status, 0);
  return db;
}

std::string in_order(int row) {
  return fmt::format("2024-01-01T09:{:02d}:{:02d}Z", row / 60, row % 60);
}

std::vector<Fault> record_faults() {
  const std::string sum = "does not match the checksum stored with it";
  return {
      {"stored-record damage", "stored plan value_ohm 500 -> 580",
       [=] {
         const auto db = damaged("fc-plan.db", "value_ohm = 500", "value_ohm = 580");
         return refused(db, issue(db), 2, "its stored plan (runs.plan_text) " + sum);
       }},
      {"stored-record damage", "stored station file retries 2 -> 3",
       [=] {
         const auto db = damaged("fc-station.db", "retries = 2", "retries = 3");
         return refused(db, issue(db), 2, "its stored station file (runs.station_text)");
       }},
      {"stored-record damage", "a digit of the stored result",
       [=] {
         const auto db =
             damaged("fc-result.db", "\"value_m_s2\":9.801486", "\"value_m_s2\":9.801487");
         return refused(db, {"db", "show", "1", "--db", db, "--json"}, 2, "its stored result");
       }},
      {"clock jumps", "readings' times going backwards",
       [] {
         const auto db = imported("fc-backwards", "", "", [](int row) {
           return row == 20 ? std::string("2023-06-01T00:00:00Z") : in_order(row);
         });
         return refused(db, issue(db), 2, "the readings' times go backwards");
       }},
      {"clock jumps", "readings dated three weeks ahead",
       [] {
         const std::string day =
             utc::date(std::chrono::system_clock::now() + std::chrono::days(21));
         const auto db = imported("fc-ahead", "", "", [&](int row) {
           return fmt::format("{}T00:{:02d}:{:02d}Z", day, row / 60, row % 60);
         });
         return refused(db, issue(db), 2, "the station's clock is ahead");
       }},
      {"overloads", "one sample at a DMM's overload value 9.9E+37",
       [] {
         const auto db = imported("fc-overload", "SN1042,1,0,-0.00001753,23.1",
                                  "SN1042,1,0,9.9E+37,23.1", in_order);
         return refused(db, issue(db), 2, "is not usable");
       }},
  };
}

std::vector<Fault> issue_faults() {
  return {
      {"concurrent issuers", "five at once on SQLite",
       [] {
         return Outcome{true, five_issuers_chain_problem(campaign_database("fc-chain.db"), kLab)};
       }},
      {"concurrent issuers", "five at once on PostgreSQL",
       [] {
         if (postgresql_server().empty()) {
           return Outcome{!postgresql_required(),
                          "no PostgreSQL server (ACCELCAL_TEST_POSTGRESQL)"};
         }
         const std::string db = fresh_postgresql_database("fault_campaign_chain");
         run_campaign_into(db, "fc-chain-pg");
         return Outcome{true, five_issuers_chain_problem(db, kLab)};
       }},
      {"output collisions", "--html X --dcc X",
       [] {
         const auto db = campaign_database("fc-collide.db");
         const std::string x = temp_path("fc-x.html");
         return refused(db, issue(db, {"--html", x, "--dcc", x}), 2, "name the same file");
       }},
      {"output collisions", "a backup named as the database's -wal",
       [] {
         const auto db = campaign_database("fc-wal.db");
         return refused(db, {"db", "backup", db + "-wal", "--db", db}, 2,
                        "is part of an input of this command");
       }},
      {"full disk during issue", "the page's disk full",
       [] {
         SmallDisk disk("fc-disk", "1m");
         if (!disk.mounted()) return Outcome{false, "cannot mount a tmpfs here: " + disk.why()};
         std::ofstream fill(disk.dir() + "/fill", std::ios::binary);
         const std::string block(4096, 'x');
         while (fill.write(block.data(), block.size())) {
         }
         const auto db = campaign_database("fc-full.db");
         return refused(db, issue(db, {"--html", disk.dir() + "/c.html"}), 2,
                        "cannot write the file");
       }},
  };
}

std::vector<Fault> web_faults() {
  return {
      {"slow HTTP clients", "eight clients sending a byte a second",
       [] {
         Served served("fc-slow");
         if (served.port <= 0) return Outcome{true, "serve did not start"};
         SlowClients slow(served.port, 8);
         const std::string answer = get(served.port, "/api/runs", 30);
         ::kill(served.serve->pid(), SIGTERM);
         const bool stopped = served.serve->wait(15.0) != -1;
         std::string wrong;
         if (answer.find("HTTP/1.1 200") == std::string::npos) wrong += "no answer; ";
         if (!stopped) wrong += "SIGTERM did not stop it within 15 s";
         return Outcome{true, wrong};
       }},
      {"foreign Host headers", "Host: evil.example",
       [] {
         Served served("fc-host");
         if (served.port <= 0) return Outcome{true, "serve did not start"};
         const int fd = connect_to(served.port, 10);
         const std::string request =
             "GET /api/runs HTTP/1.1\r\nHost: evil.example\r\nConnection: close\r\n\r\n";
         ::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
         std::string answer;
         char buf[4096];
         for (ssize_t n; (n = ::recv(fd, buf, sizeof buf, 0)) > 0;) answer.append(buf, buf + n);
         ::close(fd);
         ::kill(served.serve->pid(), SIGTERM);
         served.serve->wait(15.0);
         const bool ok = answer.find("HTTP/1.1 421") != std::string::npos &&
                         answer.find("SN1042") == std::string::npos;
         return Outcome{true, ok ? "" : "answered: " + answer.substr(0, 200)};
       }},
  };
}

TEST(FaultCampaign, NothingWrongStoredOrCertifiedThroughEveryKind) {
  std::vector<Fault> faults = record_faults();
  for (auto* more : {issue_faults, web_faults}) {
    for (auto& f : more()) faults.push_back(std::move(f));
  }
  int tried = 0, survived = 0;
  std::set<std::string> kinds;
  for (const Fault& f : faults) {
    const Outcome o = f.run();
    if (!o.tried) {
      std::cout << "[ fault campaign ] not tried: " << f.kind << ", " << f.name << " (" << o.what
                << ")\n";
      continue;
    }
    ++tried;
    kinds.insert(f.kind);
    if (o.what.empty()) {
      ++survived;
    } else {
      ADD_FAILURE() << f.kind << ", " << f.name << ": " << o.what;
    }
  }
  std::cout << "[ fault campaign ] " << tried << " faults of " << kinds.size() << " kinds tried, "
            << survived << " survived"
            << (survived == tried ? ": nothing wrong stored or certified" : "") << "\n";
  EXPECT_EQ(survived, tried);
  EXPECT_GE(kinds.size(), 6u);
}

}  // namespace
}  // namespace accelcal::testing
