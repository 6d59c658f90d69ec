// Users, roles and the audit trail (issue 40): a lab's first user is its administrator; once a
// database has users every recorded action needs one whose role allows it; each action is in
// the audit trail, whose check names an entry changed behind the program's back.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <stdlib.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kLab = source_path("examples/lab/lab.toml");

std::string password_file(const std::string& name, const std::string& password) {
  const std::string path = temp_path(name);
  std::ofstream(path) << password << '\n';
  return path;
}

// The command run with ACCELCAL_PASSWORD_FILE naming `password` (empty: unset).
CommandResult as(const std::string& password, const std::vector<std::string>& args) {
  if (password.empty()) {
    ::unsetenv("ACCELCAL_PASSWORD_FILE");
  } else {
    ::setenv("ACCELCAL_PASSWORD_FILE", password.c_str(), 1);
  }
  CommandResult r = run_accelcal(args);
  ::unsetenv("ACCELCAL_PASSWORD_FILE");
  return r;
}

void sqlite_exec(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sql;
  sqlite3_close(db);
}

TEST(CliUsers, RolesDecideWhoMayActAndTheTrailRecordsIt) {
  const std::string db = campaign_database("users.db");  // run 1, before any user
  const std::string admin = password_file("admin.pw", "admin-secret-1");
  const std::string tech = password_file("tech.pw", "tech-secret-1");
  const std::string approver = password_file("approver.pw", "approver-secret-1");
  const std::string wrong = password_file("wrong.pw", "not-the-password");
  const std::string data = source_path("examples/long-form/sn1042.csv");

  // The first user is the administrator; no --user is possible before it.
  auto r = as("", {"user", "add", "zhao", "--full-name", "Zhao Min", "--role", "technician", "--db",
                   db, "--password-file", admin});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("the first user of a database is its administrator"));
  r = as("", {"user", "add", "zhao", "--full-name", "Zhao Min", "--role", "administrator", "--db",
              db, "--password-file", password_file("short.pw", "short")});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("at least 8 characters"));
  r = as("", {"user", "add", "zhao", "--full-name", "Zhao Min", "--role", "administrator", "--db",
              db, "--password-file", admin});
  ASSERT_EQ(r.status, 0) << r.err;
  // Later users only by a signed-in administrator.
  r = as("", {"user", "add", "wang", "--full-name", "Wang Li", "--role", "technician", "--db", db,
              "--password-file", tech});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("say who you are with --user NAME"));
  r = as(admin, {"user", "add", "wang", "--full-name", "Wang Li", "--role", "technician", "--db",
                 db, "--password-file", tech, "--user", "zhao"});
  ASSERT_EQ(r.status, 0) << r.err;
  r = as(admin, {"user", "add", "li", "--full-name", "Li Na", "--role", "reviewer,approver", "--db",
                 db, "--password-file", approver, "--user", "zhao"});
  ASSERT_EQ(r.status, 0) << r.err;
  r = as(tech, {"user", "add", "sun", "--full-name", "Sun Yi", "--role", "approver", "--db", db,
                "--password-file", tech, "--user", "wang"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("may not manage users: that needs the role administrator"));

  // The list never shows a password or its hash.
  r = as("", {"user", "list", "--db", db, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto users = nlohmann::json::parse(r.out)["users"];
  ASSERT_EQ(users.size(), 3u);
  EXPECT_EQ(users[0]["name"], "li");
  EXPECT_EQ(users[0]["roles"], nlohmann::json::array({"reviewer", "approver"}));
  EXPECT_THAT(r.out, Not(HasSubstr("argon2")));

  // Importing needs a technician with the right password.
  const std::vector<std::string> import = {"db", "import", data,        "--db",
                                           db,   "--date", "2026-03-01"};
  auto with = [](std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  r = as("", import);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("this database has users"));
  r = as(approver, with(import, {"--user", "li"}));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("may not import readings: that needs the role technician"));
  r = as(wrong, with(import, {"--user", "wang"}));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("the password given do not match"));
  r = as(wrong, with(import, {"--user", "nobody"}));
  EXPECT_THAT(r.err, HasSubstr("the password given do not match"));  // the same for no user
  r = as(tech, with(import, {"--user", "wang"}));
  ASSERT_EQ(r.status, 0) << r.err;

  // Issuing needs an approver.
  const std::vector<std::string> issue = {"certificate", "issue", "--run", "1", "--db", db,
                                          "--lab",       kLab,    "--json"};
  r = as(tech, with(issue, {"--user", "wang"}));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("may not issue a certificate: that needs the role approver"));
  r = as(approver, with(issue, {"--user", "li"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto certificate = nlohmann::json::parse(r.out);
  const std::string number = certificate["number"];

  // A disabled user signs in no more; the last administrator is never disabled.
  r = as(admin, {"user", "disable", "wang", "--db", db, "--user", "zhao"});
  ASSERT_EQ(r.status, 0) << r.err;
  r = as(tech, with(import, {"--user", "wang", "--again"}));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("user wang is disabled"));
  r = as(admin, {"user", "disable", "zhao", "--db", db, "--user", "zhao"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("the last active administrator"));
  // One's own password, signed in with the old one.
  r = as(approver, {"user", "passwd", "li", "--db", db, "--user", "li", "--password-file", tech});
  ASSERT_EQ(r.status, 0) << r.err;
  r = as(approver, with(issue, {"--user", "li"}));
  EXPECT_THAT(r.err, HasSubstr("the password given do not match"));

  // The trail: who did each, in order, the certificate's entry with its page's hash.
  r = as("", {"audit", "--db", db, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto trail = nlohmann::json::parse(r.out)["audit"];
  std::vector<std::string> actions;
  for (const auto& e : trail)
    actions.push_back(e["user"].get<std::string>() + " " + e["action"].get<std::string>());
  ASSERT_GE(actions.size(), 9u);
  EXPECT_THAT(actions[0], HasSubstr("run.start"));
  EXPECT_THAT(actions[0], HasSubstr("os:"));
  const std::vector<std::string> tail(actions.end() - 6, actions.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"zhao user.add", "zhao user.add", "wang run.import",
                                            "li certificate.issue", "zhao user.disable",
                                            "li user.passwd"}));
  EXPECT_THAT(actions[actions.size() - 7], HasSubstr("user.add"));  // the first, by the OS account
  EXPECT_EQ(actions[actions.size() - 7].rfind("os:", 0), 0u);
  r = as("", {"audit", "--db", db, "--certificate", number, "--json"});
  const auto issued = nlohmann::json::parse(r.out)["audit"];
  ASSERT_EQ(issued.size(), 1u);
  EXPECT_EQ(issued[0]["content_sha256"], certificate["sha256"]);
  r = as("", {"audit", "verify", "--db", db});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("intact"));

  // Changed with sqlite3 behind the program's back: the check names the entry.
  const long changed = trail[3]["id"];
  sqlite_exec(db, "DROP TRIGGER audit_refused; UPDATE audit SET user_name = 'someone' WHERE id = " +
                      std::to_string(changed));
  r = as("", {"audit", "verify", "--db", db, "--json"});
  EXPECT_EQ(r.status, 1);
  const auto check = nlohmann::json::parse(r.out);
  EXPECT_EQ(check["ok"], false);
  EXPECT_EQ(check["first_bad_entry"]["id"], changed);
}

// A certificate withdrawn without a replacement (ISO/IEC 17025 §7.8.8): before, verify of its
// page answered "intact" with exit 0 and nothing could withdraw it. Now it stays, not in force:
// verify says when, by whom and why, exit 1; a second withdrawal and a blank reason are refused;
// the trail records it.
TEST(CliUsers, WithdrawnCertificateIsNoLongerInForce) {
  const std::string db = campaign_database("withdrawn.db");
  const std::string page = temp_path("withdrawn.html");
  std::remove(page.c_str());
  auto r = run_accelcal(
      {"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--html", page, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string number = nlohmann::json::parse(r.out)["number"];
  r = run_accelcal({"certificate", "withdraw", number, "--reason", "  ", "--db", db});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("say why it is withdrawn"));
  r = run_accelcal({"certificate", "withdraw", "ACC-1999-0001", "--reason", "x", "--db", db});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("was never issued here"));
  r = run_accelcal(
      {"certificate", "withdraw", number, "--reason", "the unit's serial was misread", "--db", db});
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_accelcal({"certificate", "withdraw", number, "--reason", "again", "--db", db});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("withdrawn on"));
  r = run_accelcal({"certificate", "verify", page, "--db", db});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("NOT in force: withdrawn"));
  EXPECT_THAT(r.out, HasSubstr("the unit's serial was misread"));
  r = run_accelcal({"certificate", "verify", page, "--db", db, "--json"});
  EXPECT_EQ(r.status, 1);
  const auto v = nlohmann::json::parse(r.out);
  EXPECT_EQ(v["intact"], true);
  EXPECT_EQ(v["in_force"], false);
  EXPECT_EQ(v["withdrawn"]["reason"], "the unit's serial was misread");
  EXPECT_EQ(v["withdrawn"]["user"].get<std::string>().rfind("os:", 0), 0u);
  r = run_accelcal({"certificate", "verify", page});  // the file alone cannot know
  EXPECT_EQ(r.status, 0);
  r = run_accelcal({"audit", "--db", db, "--certificate", number, "--json"});
  const auto trail = nlohmann::json::parse(r.out)["audit"];
  ASSERT_EQ(trail.size(), 2u);
  EXPECT_EQ(trail[1]["action"], "certificate.withdraw");
  EXPECT_EQ(trail[1]["detail"], "the unit's serial was misread");
  EXPECT_EQ(run_accelcal({"audit", "verify", "--db", db}).status, 0);
}

// A wrong run could not be taken out of a unit's history (issue 40): `run void N --reason`
// keeps its readings and takes it out of the history and of certification, saying why.
TEST(CliUsers, VoidRunLeavesHistoryAndCertification) {
  const std::string db = temp_path("void.db");
  std::remove(db.c_str());
  const std::string data = source_path("examples/long-form/sn1042.csv");
  const std::string plan = source_path("examples/yu-xiong-2018/plan.toml");
  for (const char* date : {"2026-03-01", "2026-04-01"}) {
    const auto r =
        run_accelcal({"db", "import", data, "--db", db, "--plan", plan, "--date", date, "--again"});
    ASSERT_EQ(r.status, 0) << r.err;
  }
  auto r = run_accelcal({"run", "void", "2", "--reason", "", "--db", db});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("say why it is void"));
  r = run_accelcal({"run", "void", "2", "--reason", "mounted upside down", "--db", db});
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_accelcal({"run", "void", "2", "--reason", "again", "--db", db});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("already"));
  r = run_accelcal({"history", "SN1042", "--db", db, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto h = nlohmann::json::parse(r.out);
  ASSERT_EQ(h["calibrations"].size(), 1u);
  EXPECT_THAT(h["notes"].dump(), HasSubstr("run 2 is void (mounted upside down)"));
  r = run_accelcal({"certificate", "issue", "--run", "2", "--db", db, "--lab", kLab});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("a void run is never certified"));
  r = run_accelcal({"db", "show", "--run", "2", "--db", db, "--json"});
  const auto shown = nlohmann::json::parse(r.out);
  EXPECT_EQ(shown["void"]["reason"], "mounted upside down");
  EXPECT_EQ(shown["readings"], 36);  // kept
  r = run_accelcal({"db", "list", "--db", db});
  EXPECT_THAT(r.out, HasSubstr("complete, void"));
  r = run_accelcal({"audit", "--db", db, "--run", "2", "--json"});
  const auto trail = nlohmann::json::parse(r.out)["audit"];
  ASSERT_EQ(trail.size(), 2u);
  EXPECT_EQ(trail[1]["action"], "run.void");
}

}  // namespace
}  // namespace accelcal::testing
