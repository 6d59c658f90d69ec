// Line-oriented links to instruments: a raw TCP socket (SCPI instruments on port 5025, dividing
// heads behind serial servers) and a serial port (termios). Every read has a deadline; a link
// that closes or cannot be opened throws InstrumentError (disconnected), a deadline that passes
// throws InstrumentError (timeout), and a line longer than the limit InstrumentError (garbled).
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace accelcal::instruments {

class Transport {
 public:
  virtual ~Transport() = default;
  /// Sends one line; the terminator is added.
  virtual void write_line(std::string_view line) = 0;
  /// The next line, without its terminator.
  virtual std::string read_line(std::chrono::milliseconds timeout) = 0;
  /// Closes and opens the link again, dropping anything buffered (after a timeout, a late
  /// reply would otherwise answer the next query).
  virtual void reconnect() = 0;
  /// E.g. "tcp 127.0.0.1:5025", for messages.
  virtual std::string name() const = 0;
};

/// The longest reply line a link accepts by default: an instrument's reply that runs on past it
/// is garbled, not something to buffer without bound. A DMM's multi-reading reply may need more
/// (about 16 bytes a reading); its link is opened with room for the plan's sample count.
inline constexpr std::size_t kMaxReplyBytes = 64 * 1024;

struct TcpOptions {
  std::string host = "127.0.0.1";
  int port = 5025;
  std::chrono::milliseconds connect_timeout{2000};
  std::string terminator = "\n";
  std::size_t max_line_bytes = kMaxReplyBytes;
  void validate() const;
};

/// Opens the connection at once (throws InstrumentError if it cannot).
std::unique_ptr<Transport> open_tcp(const TcpOptions& options);

struct SerialOptions {
  std::string device;  ///< e.g. /dev/ttyS0, /dev/ttyUSB0
  int baud = 9600;
  int data_bits = 8;           ///< 7 or 8
  char parity = 'N';           ///< N, E or O
  int stop_bits = 1;           ///< 1 or 2
  bool hardware_flow = false;  ///< RTS/CTS
  std::string terminator = "\n";
  std::size_t max_line_bytes = kMaxReplyBytes;
  void validate() const;
};

std::unique_ptr<Transport> open_serial(const SerialOptions& options);

}  // namespace accelcal::instruments
