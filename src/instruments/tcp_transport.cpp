#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "accelcal/instruments/instrument_error.hpp"
#include "accelcal/instruments/transport.hpp"
#include "line_buffer.hpp"

namespace accelcal::instruments {

void TcpOptions::validate() const {
  if (host.empty()) throw Error("tcp: the host is empty");
  if (port < 1 || port > 65535) {
    throw Error("tcp: port must lie in 1..65535, got " + std::to_string(port));
  }
  if (connect_timeout.count() <= 0) throw Error("tcp: connect_timeout must be positive");
  if (terminator.empty()) throw Error("tcp: the line terminator is empty");
}

namespace {

class TcpTransport final : public Transport {
 public:
  explicit TcpTransport(TcpOptions o)
      : options_(std::move(o)),
        name_("tcp " + options_.host + ":" + std::to_string(options_.port)),
        reader_(options_.terminator, options_.max_line_bytes) {
    connect();
  }
  ~TcpTransport() override { close_fd(); }

  void write_line(std::string_view line) override {
    std::string data(line);
    data += options_.terminator;
    detail::write_all(fd_, data, name_, true);
  }
  std::string read_line(std::chrono::milliseconds timeout) override {
    return reader_.read_line(fd_, timeout, name_);
  }
  void reconnect() override {
    close_fd();
    reader_.clear();
    connect();
  }
  std::string name() const override { return name_; }

 private:
  void close_fd() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

  void connect() {
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* found = nullptr;
    const int gai =
        ::getaddrinfo(options_.host.c_str(), std::to_string(options_.port).c_str(), &hints, &found);
    if (gai != 0) {
      throw InstrumentError(FaultKind::disconnected, name_,
                            std::string("cannot resolve the host: ") + ::gai_strerror(gai));
    }
    std::string last_error = "no address";
    for (addrinfo* a = found; a != nullptr; a = a->ai_next) {
      const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
      if (fd < 0) continue;
      // Non-blocking connect with a deadline, then back to blocking for the line reads (which
      // poll with their own deadlines).
      const int flags = ::fcntl(fd, F_GETFL, 0);
      ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
      int rc = ::connect(fd, a->ai_addr, a->ai_addrlen);
      if (rc < 0 && errno == EINPROGRESS) {
        pollfd p{fd, POLLOUT, 0};
        rc = ::poll(&p, 1, static_cast<int>(options_.connect_timeout.count()));
        if (rc == 0) {
          last_error =
              "no answer within " + std::to_string(options_.connect_timeout.count()) + " ms";
          ::close(fd);
          continue;
        }
        int err = 0;
        socklen_t len = sizeof err;
        ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
        rc = err == 0 ? 0 : -1;
        errno = err;
      }
      if (rc != 0) {
        last_error = std::strerror(errno);
        ::close(fd);
        continue;
      }
      ::fcntl(fd, F_SETFL, flags);
      const int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      fd_ = fd;
      ::freeaddrinfo(found);
      return;
    }
    ::freeaddrinfo(found);
    throw InstrumentError(FaultKind::disconnected, name_, "cannot connect: " + last_error);
  }

  TcpOptions options_;
  std::string name_;
  detail::LineReader reader_;
  int fd_ = -1;
};

}  // namespace

std::unique_ptr<Transport> open_tcp(const TcpOptions& options) {
  options.validate();
  return std::make_unique<TcpTransport>(options);
}

}  // namespace accelcal::instruments
