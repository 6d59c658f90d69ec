#include "line_buffer.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "accelcal/instruments/instrument_error.hpp"

namespace accelcal::instruments::detail {

std::string LineReader::read_line(int fd, std::chrono::milliseconds timeout,
                                  const std::string& name) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const std::size_t at = buffer_.find(term_);
    if (at != std::string::npos) {
      std::string line = buffer_.substr(0, at);
      buffer_.erase(0, at + term_.size());
      if (!line.empty() && line.back() == '\r' && term_ == "\n") line.pop_back();
      return line;
    }
    if (buffer_.size() > max_) {
      buffer_.clear();
      throw InstrumentError(
          FaultKind::garbled, name,
          "a reply longer than " + std::to_string(max_) + " bytes without a line end");
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      throw InstrumentError(FaultKind::timeout, name,
                            "no complete reply within " + std::to_string(timeout.count()) + " ms");
    }
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(left.count()));
    if (r < 0) {
      if (errno == EINTR) continue;
      throw InstrumentError(FaultKind::disconnected, name, std::strerror(errno));
    }
    if (r == 0) continue;  // the deadline check above reports it
    char chunk[4096];
    const ssize_t got = ::read(fd, chunk, sizeof chunk);
    if (got < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      throw InstrumentError(FaultKind::disconnected, name, std::strerror(errno));
    }
    if (got == 0) throw InstrumentError(FaultKind::disconnected, name, "the link was closed");
    buffer_.append(chunk, static_cast<std::size_t>(got));
  }
}

void write_all(int fd, std::string_view data, const std::string& name, bool socket) {
  while (!data.empty()) {
    // send with MSG_NOSIGNAL: a peer that has closed gives EPIPE, not a SIGPIPE that would end
    // the program with readings unsaved.
    const ssize_t n = socket ? ::send(fd, data.data(), data.size(), MSG_NOSIGNAL)
                             : ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      throw InstrumentError(FaultKind::disconnected, name, std::strerror(errno));
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
}

}  // namespace accelcal::instruments::detail
