// The serial link over a pseudo-terminal: the test holds the master side and plays the
// instrument; the driver opens the slave as it would /dev/ttyS0.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "accelcal/instruments/instrument_error.hpp"
#include "accelcal/instruments/scpi_client.hpp"
#include "accelcal/instruments/transport.hpp"

namespace accelcal::instruments {
namespace {

using namespace std::chrono_literals;

struct Pty {
  int master = -1;
  std::string slave;
  Pty() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master >= 0 && ::grantpt(master) == 0 && ::unlockpt(master) == 0) slave = ::ptsname(master);
  }
  ~Pty() {
    if (master >= 0) ::close(master);
  }
};

// Answers *IDN? on the master side until stopped; answers nothing to anything else.
void instrument(int fd, const std::atomic<bool>& stop) {
  std::string buffer;
  while (!stop) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 20) <= 0) continue;
    char c[256];
    const ssize_t n = ::read(fd, c, sizeof c);
    if (n <= 0) continue;
    buffer.append(c, static_cast<std::size_t>(n));
    for (auto nl = buffer.find('\n'); nl != std::string::npos; nl = buffer.find('\n')) {
      const std::string line = buffer.substr(0, nl);
      buffer.erase(0, nl + 1);
      if (line == "*IDN?") {
        const std::string reply = "HEWLETT-PACKARD,34401A,0,11-5-2\r\n";
        (void)!::write(fd, reply.data(), reply.size());
      }
    }
  }
}

TEST(Serial, QueryAndTimeoutOverAPseudoTerminal) {
  Pty pty;
  ASSERT_FALSE(pty.slave.empty());
  std::atomic<bool> stop{false};
  std::thread dev(instrument, pty.master, std::cref(stop));
  SerialOptions o;
  o.device = pty.slave;
  o.baud = 9600;
  o.stop_bits = 2;
  auto link = open_serial(o);
  ScpiClient client(*link, "DMM serial", {300ms, 0});
  EXPECT_EQ(client.identify().model, "34401A");  // CR LF taken as the line end
  try {
    client.query("SYST:ERR?");  // the fake instrument never answers it
    FAIL();
  } catch (const InstrumentError& e) {
    EXPECT_EQ(e.kind(), FaultKind::timeout);
    EXPECT_NE(std::string(e.what()).find("serial " + pty.slave), std::string::npos) << e.what();
  }
  stop = true;
  dev.join();
}

TEST(Serial, BadOptionsAndMissingDevice) {
  SerialOptions o;
  o.device = "/dev/accelcal-no-such-port";
  try {
    open_serial(o);
    FAIL();
  } catch (const InstrumentError& e) {
    EXPECT_EQ(e.kind(), FaultKind::disconnected);
  }
  o.baud = 12345;
  EXPECT_THROW(open_serial(o), Error);
  o.baud = 9600;
  o.parity = 'X';
  EXPECT_THROW(open_serial(o), Error);
}

}  // namespace
}  // namespace accelcal::instruments
