#include "connection_watch.hpp"

#include <arpa/inet.h>
#include <dirent.h>
#include <netdb.h>
#include <netinet/in.h>
#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

namespace accelcal::serve {

namespace {

constexpr std::chrono::milliseconds kScanInterval{200};

struct Socket {
  int fd = -1;
  std::pair<std::string, int> peer;
};

// The port of a socket address, or -1 for one that is not IPv4 or IPv6.
int port_of(const sockaddr_storage& a) {
  if (a.ss_family == AF_INET) return ntohs(reinterpret_cast<const sockaddr_in&>(a).sin_port);
  if (a.ss_family == AF_INET6) return ntohs(reinterpret_cast<const sockaddr_in6&>(a).sin6_port);
  return -1;
}

// The peer's address as the HTTP library writes it (numeric, getnameinfo), and its port.
std::pair<std::string, int> peer_of(const sockaddr_storage& a, socklen_t len) {
  char host[NI_MAXHOST] = "";
  getnameinfo(reinterpret_cast<const sockaddr*>(&a), len, host, sizeof host, nullptr, 0,
              NI_NUMERICHOST);
  return {host, port_of(a)};
}

// This process's connected sockets whose local port is `port`: the connections accepted on it.
std::vector<Socket> accepted_on(int port) {
  std::vector<Socket> out;
  DIR* dir = opendir("/proc/self/fd");
  if (dir == nullptr) return out;
  const int own = dirfd(dir);
  while (const dirent* e = readdir(dir)) {
    char* end = nullptr;
    const long fd = std::strtol(e->d_name, &end, 10);
    if (end == e->d_name || *end != '\0' || fd == own) continue;
    sockaddr_storage local{};
    socklen_t local_len = sizeof local;
    if (getsockname(static_cast<int>(fd), reinterpret_cast<sockaddr*>(&local), &local_len) != 0)
      continue;
    if (port_of(local) != port) continue;
    sockaddr_storage remote{};
    socklen_t remote_len = sizeof remote;
    // The listening socket has no peer.
    if (getpeername(static_cast<int>(fd), reinterpret_cast<sockaddr*>(&remote), &remote_len) != 0)
      continue;
    out.push_back({static_cast<int>(fd), peer_of(remote, remote_len)});
  }
  closedir(dir);
  return out;
}

// Whether the socket's descriptor still holds the connection seen: the server may have closed
// it since, and the number been given to another.
bool still_connected_to(const Socket& s) {
  sockaddr_storage remote{};
  socklen_t len = sizeof remote;
  if (getpeername(s.fd, reinterpret_cast<sockaddr*>(&remote), &len) != 0) return false;
  return peer_of(remote, len) == s.peer;
}

// Whether a whole request head waits unread on the connection: one that came in time but
// waits in the queue for a worker, which is not to be dropped for the queue's wait. Looked at
// without taking the bytes (MSG_PEEK); a worker reading the request has taken what came.
bool request_waiting(int fd) {
  char buf[16384];
  const ssize_t n = ::recv(fd, buf, sizeof buf, MSG_PEEK | MSG_DONTWAIT);
  if (n <= 0) return false;
  const std::string_view head(buf, static_cast<std::size_t>(n));
  return head.find("\r\n\r\n") != std::string_view::npos || n == sizeof buf;
}

// A thread started with every signal blocked. The server is made before
// run_until_signalled blocks SIGTERM and SIGINT for the program's threads; a thread started
// here with them open could be the one the kernel gives a signal to, whose default action
// then ends the process uncleanly (seen as a serve killed by the signal it was sent).
template <class F>
std::thread without_signals(F f) {
  sigset_t all, before;
  sigfillset(&all);
  pthread_sigmask(SIG_SETMASK, &all, &before);
  std::thread t(std::move(f));
  pthread_sigmask(SIG_SETMASK, &before, nullptr);
  return t;
}

}  // namespace

ConnectionWatch::ConnectionWatch(int port, std::chrono::milliseconds request_deadline)
    : port_(port), deadline_(request_deadline), thread_(without_signals([this] { run(); })) {}

ConnectionWatch::~ConnectionWatch() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void ConnectionWatch::request_read(const std::string& peer_ip, int peer_port) {
  std::lock_guard<std::mutex> lock(mutex_);
  Connection& c = connections_[{peer_ip, peer_port}];
  c.answering = true;
}

void ConnectionWatch::answered(const std::string& peer_ip, int peer_port) {
  std::lock_guard<std::mutex> lock(mutex_);
  Connection& c = connections_[{peer_ip, peer_port}];
  c.answering = false;
  c.since = Clock::now();
}

void ConnectionWatch::close_all() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  wake_.notify_all();
}

void ConnectionWatch::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    scan();
    lock.lock();
    wake_.wait_for(lock, kScanInterval, [this] { return stopping_ || closing_; });
    if (closing_) {
      lock.unlock();
      scan();
      lock.lock();
      wake_.wait_for(lock, kScanInterval, [this] { return stopping_; });
    }
  }
}

// One look at the connections: new ones start their deadline now; one that has not delivered
// its request by its deadline (or every one, once closing) is shut down, which ends the
// library's wait on it; the HTTP library closes the socket itself.
void ConnectionWatch::scan() {
  const auto now = Clock::now();
  const std::vector<Socket> open = accepted_on(port_);
  std::set<Peer> seen;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const Socket& s : open) {
    seen.insert(s.peer);
    Connection& c = connections_[s.peer];  // a new one's deadline counts from now
    if (c.shut) continue;
    const bool late = !c.answering && now - c.since > deadline_ && !request_waiting(s.fd);
    if ((closing_ || late) && still_connected_to(s)) {
      ::shutdown(s.fd, SHUT_RDWR);
      c.shut = true;
      if (late && !closing_) ++expired_;
    }
  }
  // A connection gone is forgotten (its peer's port may come back as a new connection); one
  // the server heard of after the look began is not gone.
  std::erase_if(connections_,
                [&](const auto& e) { return !seen.count(e.first) && e.second.known < now; });
}

}  // namespace accelcal::serve
