// `accelcal serve` as a process: a signal sent the moment it says it serves stops it cleanly
// (exit status 0). It did not always: the address was printed before the signals were taken
// (a SIGTERM then killed it), and a stop asked before the serving thread listened was lost (the
// process then served on and never exited).
#include <arpa/inet.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "postgresql_db.hpp"
#include "run_command.hpp"
#include "serve_probe.hpp"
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

// Before: 24 clients sending a request a byte a second (each byte within the read timeout) held
// every worker and the queue: serve was unreachable for over 50 s, and SIGTERM took 62 s. Now a
// request must arrive whole within 10 s of its connection, and a stop closes every connection.
TEST(CliServe, SlowClientsDoNotHoldTheServer) {
  Served served("serve-slow");
  const int port = served.port;
  ASSERT_GT(port, 0) << read_file(served.log);
  auto slow = std::make_unique<SlowClients>(port, 24);
  ASSERT_EQ(slow->connected(), 24u);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  // A client as browsers and scripts are: a 503 "busy" with its Retry-After (the queue full of
  // slow clients, for at most their 10 s) is asked again 2 s later, within the same bound.
  const auto asked = std::chrono::steady_clock::now();
  const auto since = [&asked] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
  };
  std::string answer = get(port, "/api/runs", 30);
  while (answer.find("HTTP/1.1 503") != std::string::npos && since() < 22.0) {
    std::this_thread::sleep_for(std::chrono::seconds(2));
    answer = get(port, "/api/runs", 30);
  }
  const double waited_s = since();
  EXPECT_THAT(answer, HasSubstr("HTTP/1.1 200")) << answer;
  EXPECT_THAT(answer, HasSubstr("SN1042"));
  EXPECT_LT(waited_s, 25.0) << "a request among slow clients waited " << waited_s << " s";
  ::kill(served.serve->pid(), SIGTERM);
  const auto signalled = std::chrono::steady_clock::now();
  const int status = served.serve->wait(30.0);
  const double stop_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
  slow.reset();
  ASSERT_NE(status, -1) << "still serving 30 s after SIGTERM";
  EXPECT_LT(stop_s, 10.0) << "SIGTERM took " << stop_s << " s";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_file(served.log);
}

// Before: a database restored over the served file, or deleted, was shown stale, or as
// "damaged, restore it from a backup". Now each request is answered 503 saying which.
TEST(CliServe, ADatabaseReplacedOrGoneIsSaidSo) {
  Served served("serve-moved");
  const std::string& db = served.db;
  const std::string copy = temp_path("serve-moved-copy.db");
  const int port = served.port;
  ASSERT_GT(port, 0) << read_file(served.log);
  EXPECT_THAT(get(port, "/api/runs", 10), HasSubstr("HTTP/1.1 200"));
  std::filesystem::copy_file(db, copy, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::rename(copy, db);
  const std::string replaced = get(port, "/api/runs", 10);
  EXPECT_THAT(replaced, HasSubstr("HTTP/1.1 503"));
  EXPECT_THAT(replaced, HasSubstr("was replaced by another file while this server was running"));
  std::filesystem::remove(db);
  const std::string gone = get(port, "/runs/1", 10);
  EXPECT_THAT(gone, HasSubstr("HTTP/1.1 503"));
  EXPECT_THAT(gone, HasSubstr("was deleted or moved away while this server was running"));
  ::kill(served.serve->pid(), SIGTERM);
  EXPECT_NE(served.serve->wait(20.0), -1);
}

}  // namespace
}  // namespace accelcal::testing
