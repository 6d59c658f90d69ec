// The shared part of the file-descriptor links: reading lines with a deadline.
#pragma once

#include <chrono>
#include <string>
#include <string_view>
#include <utility>

namespace accelcal::instruments::detail {

/// Reads from fd until `terminator`; keeps what follows for the next call. Throws
/// InstrumentError (timeout, disconnected, garbled) naming `name`.
class LineReader {
 public:
  LineReader(std::string terminator, std::size_t max_line)
      : term_(std::move(terminator)), max_(max_line) {}
  std::string read_line(int fd, std::chrono::milliseconds timeout, const std::string& name);
  void clear() { buffer_.clear(); }

 private:
  std::string term_;
  std::size_t max_;
  std::string buffer_;
};

/// Writes all of `data` to fd (throws InstrumentError disconnected).
void write_all(int fd, std::string_view data, const std::string& name, bool socket);

}  // namespace accelcal::instruments::detail
