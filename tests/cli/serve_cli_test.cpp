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

// The port `serve --port 0` announced in its log.
int served_port(const std::string& log) {
  const std::string line = wait_for_output(log, "accelcal serve: http://127.0.0.1:", 20.0);
  const auto at = line.find("http://127.0.0.1:");
  if (at == std::string::npos) return -1;
  return std::atoi(line.c_str() + at + 17);
}

// examples/long-form/sn1042.csv imported into a new database, and `serve` on it.
struct Served {
  std::string db, log;
  std::unique_ptr<Background> serve;
  int port = -1;

  explicit Served(const std::string& tag)
      : db(temp_path(tag + ".db")), log(temp_path(tag + ".log")) {
    std::filesystem::remove(db);
    const auto imported =
        run_accelcal({"db", "import", source_path("examples/long-form/sn1042.csv"), "--db", db});
    EXPECT_EQ(imported.status, 0) << imported.err;
    serve = std::make_unique<Background>(
        std::vector<std::string>{"serve", "--db", db, "--port", "0"}, log);
    port = served_port(log);
  }
};

// A connection to 127.0.0.1:port, or -1; its reads give up after `timeout_s`.
int connect_to(int port, int timeout_s) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  timeval tv{timeout_s, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// GET `path` on a fresh connection: the whole answer, or what came before `timeout_s`.
std::string get(int port, const std::string& path, int timeout_s) {
  const int fd = connect_to(port, timeout_s);
  if (fd < 0) return {};
  const std::string request =
      "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
  std::string answer;
  if (::send(fd, request.data(), request.size(), MSG_NOSIGNAL) ==
      static_cast<ssize_t>(request.size())) {
    char buf[4096];
    for (ssize_t n; (n = ::recv(fd, buf, sizeof buf, 0)) > 0;) answer.append(buf, buf + n);
  }
  ::close(fd);
  return answer;
}

// Before: 24 clients sending a request a byte a second (each byte within the read timeout) held
// every worker and the queue: serve was unreachable for over 50 s, and SIGTERM took 62 s. Now a
// request must arrive whole within 10 s of its connection, and a stop closes every connection.
TEST(CliServe, SlowClientsDoNotHoldTheServer) {
  Served served("serve-slow");
  const int port = served.port;
  ASSERT_GT(port, 0) << read_file(served.log);
  std::vector<int> slow;
  for (int i = 0; i < 24; ++i) {
    const int fd = connect_to(port, 1);
    ASSERT_GE(fd, 0);
    const std::string start = "GET /api/runs HTTP/1.1\r\nHost: 127.0.0.1\r\n";
    ::send(fd, start.data(), start.size(), MSG_NOSIGNAL);
    slow.push_back(fd);
  }
  std::atomic<bool> done{false};
  std::thread trickle([&] {  // one byte a second on each, for at most 40 s
    for (int t = 0; t < 40 && !done; ++t) {
      for (const int fd : slow) ::send(fd, "X", 1, MSG_NOSIGNAL);
      std::this_thread::sleep_for(std::chrono::seconds(1));
    }
  });
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const auto asked = std::chrono::steady_clock::now();
  const std::string answer = get(port, "/api/runs", 30);
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
  EXPECT_THAT(answer, HasSubstr("HTTP/1.1 200")) << answer;
  EXPECT_THAT(answer, HasSubstr("SN1042"));
  EXPECT_LT(waited_s, 25.0) << "a request among slow clients waited " << waited_s << " s";
  ::kill(served.serve->pid(), SIGTERM);
  const auto signalled = std::chrono::steady_clock::now();
  const int status = served.serve->wait(30.0);
  const double stop_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
  done = true;
  trickle.join();
  for (const int fd : slow) ::close(fd);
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
