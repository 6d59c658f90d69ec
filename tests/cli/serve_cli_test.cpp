// `accelcal serve` as a process: a signal sent the moment it says it serves stops it cleanly
// (exit status 0). It did not always: the address was printed before the signals were taken
// (a SIGTERM then killed it), and a stop asked before the serving thread listened was lost (the
// process then served on and never exited).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "postgresql_db.hpp"
#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;

TEST(CliServe, StopsOnASignalSentAsSoonAsItServes) {
  const std::string db = temp_path("serve-signal.db");
  const auto imported =
      run_accelcal({"db", "import", source_path("examples/long-form/sn1042.csv"), "--db", db});
  ASSERT_EQ(imported.status, 0) << imported.err;
  for (int i = 0; i < 10; ++i) {
    SCOPED_TRACE(i);
    const int signal = i % 2 == 0 ? SIGTERM : SIGINT;
    const std::string log = temp_path("serve-signal-" + std::to_string(i) + ".log");
    Background serve({"serve", "--db", db, "--port", "0"}, log);
    ASSERT_THAT(wait_for_output(log, "accelcal serve: http://127.0.0.1:", 20.0),
                HasSubstr("accelcal serve: http://127.0.0.1:"));
    ::kill(serve.pid(), signal);
    const int status = serve.wait(20.0);
    ASSERT_NE(status, -1) << "still serving 20 s after the signal";
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_file(log);
    EXPECT_THAT(read_file(log),
                HasSubstr("accelcal serve: stopped (signal " + std::to_string(signal) + ")"));
  }
}

// Issue 39: the start line named the database as given, a PostgreSQL URL with its password.
TEST(CliServe, TheStartLineShowsNoPassword) {
  ACCELCAL_NEED_POSTGRESQL_PASSWORD_ROLE();
  const std::string url = postgresql_password_url(), password = postgresql_password();
  const std::string with_password =
      "postgresql://accelcal_pw:" + password + "@" + url.substr(url.find('@') + 1);
  const auto imported = run_accelcal({"db", "import", source_path("examples/long-form/sn1042.csv"),
                                      "--db", with_password, "--again"});
  ASSERT_EQ(imported.status, 0) << imported.err;
  const std::string log = temp_path("serve-password.log");
  Background serve({"serve", "--db", with_password, "--port", "0"}, log);
  ASSERT_THAT(wait_for_output(log, "accelcal serve: http://127.0.0.1:", 20.0),
              HasSubstr("(database postgresql://accelcal_pw@"));
  ::kill(serve.pid(), SIGTERM);
  EXPECT_NE(serve.wait(20.0), -1);
  EXPECT_THAT(read_file(log), ::testing::Not(HasSubstr(password)));
}

}  // namespace
}  // namespace accelcal::testing
