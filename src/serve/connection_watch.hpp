// Slow clients: the HTTP library's read timeout bounds each wait for bytes, not a whole
// request, so a client that sends one byte every few seconds holds a worker as long as it
// likes, and 24 of them made `serve` unreachable for a minute (issue 39). The watch gives each
// connection a deadline to deliver its request, counted from its accept or from its last
// answer, and shuts down the connections that miss it (not one whose whole request waits in
// the queue for a worker); on stop it shuts down all of them, so that SIGTERM is not held up
// by a slow client either.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

namespace accelcal::serve {

class ConnectionWatch {
 public:
  using Clock = std::chrono::steady_clock;

  /// Watches the connections this process has accepted on local `port`.
  ConnectionWatch(int port, std::chrono::milliseconds request_deadline);
  ~ConnectionWatch();
  ConnectionWatch(const ConnectionWatch&) = delete;
  ConnectionWatch& operator=(const ConnectionWatch&) = delete;

  /// A request from the peer has been read whole: its connection is being answered.
  void request_read(const std::string& peer_ip, int peer_port);
  /// Its answer was written: its next request is due within the deadline from now.
  void answered(const std::string& peer_ip, int peer_port);
  /// Shuts down every connection, and those accepted from now on.
  void close_all();
  /// Connections shut down for missing their deadline, so far.
  long expired() const { return expired_; }

 private:
  struct Connection {
    Clock::time_point known = Clock::now();  ///< when the watch first heard of it
    Clock::time_point since = known;         ///< the time its request is counted from
    bool answering = false;
    bool shut = false;
  };
  using Peer = std::pair<std::string, int>;

  void run();
  void scan();

  int port_;
  std::chrono::milliseconds deadline_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool closing_ = false;
  std::map<Peer, Connection> connections_;
  std::atomic<long> expired_{0};
  std::thread thread_;
};

}  // namespace accelcal::serve
