// `accelcal serve` seen from a client: a database with the example unit served on a free port,
// and plain HTTP requests on sockets of the test's own, to 127.0.0.1 only. Shared by the serve
// tests and the fault campaign.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {

// The port `serve --port 0` announced in its log.
inline int served_port(const std::string& log) {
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
inline int connect_to(int port, int timeout_s) {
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
inline std::string get(int port, const std::string& path, int timeout_s) {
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

// Clients that send a request a byte a second (each byte within the server's read timeout),
// for at most 40 s: what held every worker of `serve` before a request had a deadline.
class SlowClients {
 public:
  SlowClients(int port, int count) {
    for (int i = 0; i < count; ++i) {
      const int fd = connect_to(port, 1);
      if (fd < 0) continue;
      const std::string start = "GET /api/runs HTTP/1.1\r\nHost: 127.0.0.1\r\n";
      ::send(fd, start.data(), start.size(), MSG_NOSIGNAL);
      fds_.push_back(fd);
    }
    trickle_ = std::thread([this] {
      for (int t = 0; t < 40 && !done_; ++t) {
        for (const int fd : fds_) ::send(fd, "X", 1, MSG_NOSIGNAL);
        std::this_thread::sleep_for(std::chrono::seconds(1));
      }
    });
  }
  ~SlowClients() {
    done_ = true;
    trickle_.join();
    for (const int fd : fds_) ::close(fd);
  }
  SlowClients(const SlowClients&) = delete;
  SlowClients& operator=(const SlowClients&) = delete;
  std::size_t connected() const { return fds_.size(); }

 private:
  std::vector<int> fds_;
  std::atomic<bool> done_{false};
  std::thread trickle_;
};

}  // namespace accelcal::testing
