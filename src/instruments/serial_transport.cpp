#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "accelcal/instruments/instrument_error.hpp"
#include "accelcal/instruments/transport.hpp"
#include "line_buffer.hpp"

namespace accelcal::instruments {

namespace {

speed_t speed_of(int baud) {
  switch (baud) {
    case 1200:
      return B1200;
    case 2400:
      return B2400;
    case 4800:
      return B4800;
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
  }
  return B0;
}

}  // namespace

void SerialOptions::validate() const {
  if (device.empty()) throw Error("serial: the device is empty (e.g. /dev/ttyS0)");
  if (speed_of(baud) == B0) {
    throw Error(
        "serial: baud must be one of 1200, 2400, 4800, 9600, 19200, 38400, 57600, "
        "115200; got " +
        std::to_string(baud));
  }
  if (data_bits != 7 && data_bits != 8) throw Error("serial: data_bits must be 7 or 8");
  if (parity != 'N' && parity != 'E' && parity != 'O')
    throw Error("serial: parity must be N, E or O");
  if (stop_bits != 1 && stop_bits != 2) throw Error("serial: stop_bits must be 1 or 2");
  if (terminator.empty()) throw Error("serial: the line terminator is empty");
}

namespace {

class SerialTransport final : public Transport {
 public:
  explicit SerialTransport(SerialOptions o)
      : options_(std::move(o)),
        name_("serial " + options_.device),
        reader_(options_.terminator, options_.max_line_bytes) {
    open_port();
  }
  ~SerialTransport() override {
    if (fd_ >= 0) ::close(fd_);
  }
  void write_line(std::string_view line) override {
    std::string data(line);
    data += options_.terminator;
    detail::write_all(fd_, data, name_, false);
  }
  std::string read_line(std::chrono::milliseconds timeout) override {
    return reader_.read_line(fd_, timeout, name_);
  }
  void reconnect() override {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    reader_.clear();
    open_port();
  }
  std::string name() const override { return name_; }

 private:
  void open_port() {
    fd_ = ::open(options_.device.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) {
      throw InstrumentError(FaultKind::disconnected, name_,
                            std::string("cannot open: ") + std::strerror(errno));
    }
    termios t{};
    if (::tcgetattr(fd_, &t) != 0) {
      const std::string why = std::strerror(errno);
      ::close(fd_);
      fd_ = -1;
      throw InstrumentError(FaultKind::disconnected, name_, "not a serial port: " + why);
    }
    ::cfmakeraw(&t);
    ::cfsetispeed(&t, speed_of(options_.baud));
    ::cfsetospeed(&t, speed_of(options_.baud));
    t.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | PARODD | CSTOPB | CRTSCTS);
    t.c_cflag |= CLOCAL | CREAD | (options_.data_bits == 7 ? CS7 : CS8);
    if (options_.parity != 'N') t.c_cflag |= PARENB | (options_.parity == 'O' ? PARODD : 0);
    if (options_.stop_bits == 2) t.c_cflag |= CSTOPB;
    if (options_.hardware_flow) t.c_cflag |= CRTSCTS;
    t.c_cc[VMIN] = 0;
    t.c_cc[VTIME] = 0;
    ::tcsetattr(fd_, TCSANOW, &t);
    ::tcflush(fd_, TCIOFLUSH);
  }

  SerialOptions options_;
  std::string name_;
  detail::LineReader reader_;
  int fd_ = -1;
};

}  // namespace

std::unique_ptr<Transport> open_serial(const SerialOptions& options) {
  options.validate();
  return std::make_unique<SerialTransport>(options);
}

}  // namespace accelcal::instruments
