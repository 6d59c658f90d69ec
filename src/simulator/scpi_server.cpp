#include "accelcal/simulator/scpi_server.hpp"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

#include "accelcal/core/error.hpp"

namespace accelcal::simulator {

namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

std::optional<double> number(const std::string& s) {
  const std::string t = trimmed(s);
  double v = 0.0;
  const char* begin = t.data() + (!t.empty() && t[0] == '+' ? 1 : 0);
  const auto [end, ec] = std::from_chars(begin, t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

// Splits "HEADER args" and normalises the header's long forms to the short ones the emulator
// matches (CONFigure -> CONF, VOLTage -> VOLT, SENSe: dropped, ...).
std::pair<std::string, std::string> split(const std::string& line) {
  const std::string t = trimmed(line);
  const auto space = t.find(' ');
  std::string header = upper(t.substr(0, space));
  const std::string args = space == std::string::npos ? "" : trimmed(t.substr(space + 1));
  if (header.rfind("SENS:", 0) == 0) header = header.substr(5);
  if (header.rfind("SENSE:", 0) == 0) header = header.substr(6);
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"CONFIGURE", "CONF"},
                                 {"VOLTAGE", "VOLT"},
                                 {"MEASURE", "MEAS"},
                                 {"TRIGGER", "TRIG"},
                                 {"SOURCE", "SOUR"},
                                 {"SAMPLE", "SAMP"},
                                 {"COUNT", "COUN"},
                                 {"SYSTEM", "SYST"},
                                 {"ERROR", "ERR"},
                                 {"APPLY", "APPL"},
                                 {"OUTPUT", "OUTP"},
                                 {"CURRENT", "CURR"},
                                 {"INSTRUMENT", "INST"},
                                 {"SELECT", "SEL"}}) {
    for (auto at = header.find(from); at != std::string::npos; at = header.find(from)) {
      header.replace(at, from.size(), to);
    }
  }
  return {header, args};
}

}  // namespace

void DmmEmulator::push_error(std::string error) {
  // A 34401A keeps 20 errors; past that the last is replaced by -350 ([SCPI1999] Vol. 2 §21.8).
  if (errors_.size() < kErrorQueueLength) {
    errors_.push_back(std::move(error));
  } else {
    errors_.back() = "-350,\"Queue overflow\"";
  }
}

std::optional<std::string> DmmEmulator::handle(const std::string& line) {
  const auto [header, args] = split(line);
  std::lock_guard lock(mutex_);
  if (header.empty()) return std::nullopt;
  if (header == "*IDN?") return station_.dmm().identity;
  if (header == "*RST") {
    range_V_ = 10.0;
    nplc_ = 10.0;
    samples_ = 1;
    trigger_ = "IMM";
    return std::nullopt;
  }
  if (header == "*CLS") {
    errors_.clear();
    return std::nullopt;
  }
  if (header == "SYST:ERR?") {
    if (errors_.empty()) return "+0,\"No error\"";
    std::string e = errors_.front();
    errors_.erase(errors_.begin());
    return e;
  }
  // The configuration read back, in a 34401A's reply formats.
  if (header == "CONF?") return fmt::format("\"VOLT {:+.6E},{:+.6E}\"", range_V_, range_V_ * 3e-6);
  if (header == "VOLT:DC:RANG?" || header == "VOLT:RANG?") return fmt::format("{:+.6E}", range_V_);
  if (header == "VOLT:DC:NPLC?" || header == "VOLT:NPLC?") return fmt::format("{:+.6E}", nplc_);
  if (header == "SAMP:COUN?") return fmt::format("{:+d}", samples_);
  if (header == "TRIG:SOUR?") return trigger_;
  if (header == "CONF:VOLT:DC" || header == "CONF:VOLT") {
    const std::string first = args.substr(0, args.find(','));
    if (upper(first) == "AUTO" || first.empty()) {
      range_V_ = 10.0;
    } else if (const auto r = number(first); r && *r > 0.0) {
      range_V_ = station_.dmm_range_for(*r);
    } else {
      push_error("-222,\"Data out of range\"");
    }
    samples_ = 1;
    return std::nullopt;
  }
  if (header == "VOLT:DC:NPLC" || header == "VOLT:NPLC") {
    const auto n = number(args);
    if (n && *n >= 0.02 && *n <= 100.0) {
      nplc_ = *n;
    } else {
      push_error("-222,\"Data out of range\"");
    }
    return std::nullopt;
  }
  if (header == "TRIG:SOUR") {
    const std::string a = upper(args);
    if (a == "IMM" || a == "IMMEDIATE") {
      trigger_ = "IMM";
    } else if (a == "BUS") {
      trigger_ = "BUS";
    } else if (a == "EXT" || a == "EXTERNAL") {
      trigger_ = "EXT";
    } else {
      push_error("-224,\"Illegal parameter value\"");
    }
    return std::nullopt;
  }
  if (header == "SAMP:COUN") {
    const auto n = number(args);
    if (n && *n >= 1 && *n <= 50000 && *n == std::floor(*n)) {
      samples_ = static_cast<int>(*n);
    } else {
      push_error("-222,\"Data out of range\"");
    }
    return std::nullopt;
  }
  if (header == "READ?" || header == "MEAS:VOLT:DC?") {
    // The readings take their integration time, on the station's clock, one after another:
    // each sample is of the middle of its own integration.
    const int count = header == "READ?" ? samples_ : 1;
    const double integration_s = nplc_ / 50.0;
    const double start_s = station_.now_s();
    std::this_thread::sleep_for(
        std::chrono::duration<double>(count * integration_s / station_.options().time_scale));
    std::string reply;
    for (int i = 0; i < count; ++i) {
      const double at_s = start_s + (i + 0.5) * integration_s;
      reply += (i ? "," : "") + fmt::format("{:+.8E}", station_.dmm_read_V(range_V_, nplc_, at_s));
    }
    // A clock that moves by commands moves by the integrations: the next command comes after
    // them, however long the host took to send it.
    if (station_.options().manual_clock) station_.set_time_s(start_s + count * integration_s);
    return reply;
  }
  push_error("-113,\"Undefined header\"");
  return std::nullopt;
}

SupplyEmulator::SupplyEmulator(StationSim& station)
    : station_(station),
      outputs_{{"P6V", {6.18, 5.15}}, {"P25V", {25.75, 1.03}}, {"N25V", {25.75, 1.03}}} {}

bool SupplyEmulator::handles(const std::string& header) {
  for (const char* h : {"APPL", "APPL?", "OUTP", "OUTP?", "MEAS:VOLT?", "MEAS:CURR?", "SYST:ERR?",
                        "*CLS", "*RST", "INST:SEL", "INST"}) {
    if (header == h) return true;
  }
  return false;
}

void SupplyEmulator::push_error(std::string error) {
  if (errors_.size() < kErrorQueueLength) {
    errors_.push_back(std::move(error));
  } else {
    errors_.back() = "-350,\"Queue overflow\"";
  }
}

SupplyEmulator::Output* SupplyEmulator::output_named(const std::string& name) {
  for (auto& [n, o] : outputs_) {
    if (n == upper(trimmed(name))) return &o;
  }
  return nullptr;
}

std::optional<std::string> SupplyEmulator::handle(const std::string& line) {
  const auto [header, args] = split(line);
  std::lock_guard lock(mutex_);
  if (header == "SYST:ERR?") {
    if (errors_.empty()) return "+0,\"No error\"";
    std::string e = errors_.front();
    errors_.erase(errors_.begin());
    return e;
  }
  if (header == "*CLS") {
    errors_.clear();
    return std::nullopt;
  }
  if (header == "*RST") {
    for (auto& [n, o] : outputs_) o.set_V = o.limit_A = 0.0;
    station_.supply_output(false);
    return std::nullopt;
  }
  if (header == "INST:SEL" || header == "INST") {
    if (output_named(args) == nullptr) {
      push_error("-224,\"Illegal parameter value\"");
    } else {
      selected_ = upper(trimmed(args));
    }
    return std::nullopt;
  }
  if (header == "OUTP") {
    const std::string a = upper(trimmed(args));
    if (a == "ON" || a == "1") {
      station_.supply_output(true);
    } else if (a == "OFF" || a == "0") {
      station_.supply_output(false);
    } else {
      push_error("-224,\"Illegal parameter value\"");
    }
    return std::nullopt;
  }
  if (header == "OUTP?") return station_.supply_output_on() ? "1" : "0";
  if (header == "APPL" || header == "APPL?") {
    const std::string name = args.substr(0, args.find(','));
    Output* o = output_named(name);
    if (o == nullptr) {
      push_error("-224,\"Illegal parameter value\"");
      return header == "APPL?" ? std::optional<std::string>("\"+0.000000,+0.000000\"")
                               : std::nullopt;
    }
    if (header == "APPL?") return fmt::format("\"{:+.6f},{:+.6f}\"", o->set_V, o->limit_A);
    std::vector<double> values;
    for (auto at = args.find(','); at != std::string::npos; at = args.find(',', at + 1)) {
      const auto next = args.find(',', at + 1);
      const auto v = number(args.substr(at + 1, next == std::string::npos ? next : next - at - 1));
      if (!v) {
        push_error("-224,\"Illegal parameter value\"");
        return std::nullopt;
      }
      values.push_back(*v);
    }
    const bool negative = upper(trimmed(name)) == "N25V";
    const double volts = values.empty() ? o->set_V : values[0];
    const double amps = values.size() < 2 ? o->limit_A : values[1];
    const bool volts_ok =
        negative ? volts <= 0.0 && -volts <= o->max_V : volts >= 0.0 && volts <= o->max_V;
    if (values.size() > 2 || !volts_ok || amps < 0.0 || amps > o->max_A) {
      push_error("-222,\"Data out of range\"");
      return std::nullopt;
    }
    o->set_V = volts;
    o->limit_A = amps;
    return std::nullopt;
  }
  if (header == "MEAS:VOLT?" || header == "MEAS:CURR?") {
    const std::string name = trimmed(args).empty() ? selected_ : args;
    const Output* o = output_named(name);
    if (o == nullptr) {
      push_error("-224,\"Illegal parameter value\"");
      return "+0.000000E+00";
    }
    const bool on = station_.supply_output_on();
    if (header == "MEAS:VOLT?") return fmt::format("{:+.6E}", on ? o->set_V : 0.0);
    const double drawn = station_.supply_current_A();
    return fmt::format("{:+.6E}", on ? std::min(drawn, o->limit_A) : 0.0);
  }
  push_error("-113,\"Undefined header\"");
  return std::nullopt;
}

// The station's clock, in simulated seconds since its start: read with SIM:TIME?, and, where it
// moves by commands ([simulator] clock = "commands"), moved to a later time with SIM:TIME t
// (an earlier one leaves it where it is, so that a command repeated on a reconnect moves it
// once). Printed to 17 digits: a client computing the next time from a reply reaches the
// same double the station holds. A command that cannot be done (a clock with the wall
// clock's, a time that is not a number) leaves the clock and sends nothing, as a command
// with no reply must: the client reads the clock back.
std::optional<std::string> HeadEmulator::clock(const std::string& header, const std::string& args) {
  if (header == "SIM:TIME?") return fmt::format("{:.17g}", station_.now_s());
  const auto t = number(args);
  if (station_.options().manual_clock && t && *t >= 0.0) station_.set_time_s(*t);
  return std::nullopt;
}

std::optional<std::string> HeadEmulator::handle(const std::string& line) {
  const auto [header, args] = split(line);
  if (SupplyEmulator::handles(header)) return supply_.handle(line);
  if (header == "MOVE") {
    if (const auto a = number(args)) {  // finite only: MOVE nan is refused
      station_.head_move(*a);
      return std::nullopt;
    }
    return "ERR bad angle '" + args + "'";
  }
  if (header == "POS?") return fmt::format("POS {:.7f}", station_.head_position_deg());
  if (header == "STAT?") return station_.head_settled() ? "READY" : "BUSY";
  if (header == "*IDN?") return "ACCELCAL,SIMULATED-HEAD,0,1";
  if (header == "SIM:TIME?" || header == "SIM:TIME") return clock(header, args);
  // The level and the chamber share the head's controller on the simulated station.
  if (header == "TILT?") return fmt::format("{:+.4E}", station_.level_rad() * 1e6);  // urad
  if (header == "TEMP?") return fmt::format("{:+.4f}", station_.chamber_C());
  if (header == "TEMP:SET") {
    if (const auto c = number(args)) {
      station_.chamber_set_C(*c);
      return std::nullopt;
    }
    return "ERR bad temperature '" + args + "'";
  }
  return "ERR unknown command '" + trimmed(line) + "'";
}

SimServer::SimServer(StationSim& station, int dmm_port, int head_port, FaultPlan dmm_faults,
                     FaultPlan head_faults)
    : dmm_emulator_(station), head_emulator_(station) {
  dmm_.faults = dmm_faults;
  head_.faults = head_faults;
  listen_on(dmm_, dmm_port);
  try {
    listen_on(head_, head_port);
  } catch (...) {
    ::close(dmm_.fd);
    throw;
  }
  dmm_.thread = std::thread([this] { accept_loop(dmm_, true); });
  head_.thread = std::thread([this] { accept_loop(head_, false); });
}

SimServer::~SimServer() {
  stop();
}

void SimServer::listen_on(Listener& l, int port) {
  l.fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (l.fd < 0) throw Error(std::string("sim-server: socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(l.fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // 127.0.0.1 only
  if (::bind(l.fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(l.fd, 8) != 0) {
    const std::string why = std::strerror(errno);
    ::close(l.fd);
    throw Error("sim-server: cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + why);
  }
  socklen_t len = sizeof a;
  ::getsockname(l.fd, reinterpret_cast<sockaddr*>(&a), &len);
  l.port = ntohs(a.sin_port);
}

void SimServer::reap_finished() {
  std::lock_guard lock(connections_mutex_);
  for (auto it = connections_.begin(); it != connections_.end();) {
    if (it->done->load()) {
      it->thread.join();
      it = connections_.erase(it);
    } else {
      ++it;
    }
  }
}

void SimServer::accept_loop(Listener& l, bool dmm) {
  while (!stopping_) {
    pollfd p{l.fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const int fd = ::accept4(l.fd, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    // Threads of connections that have ended are joined here, so that a client that connects
    // again and again does not grow the server without bound.
    reap_finished();
    std::lock_guard lock(connections_mutex_);
    if (connections_.size() >= kMaxClients) {
      ::close(fd);  // more clients than an instrument serves at once: refused
      continue;
    }
    auto done = std::make_shared<std::atomic<bool>>(false);
    connections_.push_back({std::thread([this, fd, &l, dmm, done] {
                              serve(fd, l, dmm);
                              ::close(fd);
                              *done = true;
                            }),
                            done});
  }
}

bool SimServer::send_all(int fd, const std::string& data) {
  // A client that does not read fills the socket's buffer; the wait for room is polled so that
  // stop() is never held up by it.
  std::size_t sent = 0;
  while (sent < data.size()) {
    if (stopping_) return false;
    pollfd p{fd, POLLOUT, 0};
    const int r = ::poll(&p, 1, 100);
    if (r < 0 && errno != EINTR) return false;
    if (r <= 0) continue;
    const ssize_t n =
        ::send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) continue;
      return false;
    }
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

void SimServer::serve(int fd, Listener& l, bool dmm) {
  std::string buffer;
  while (!stopping_) {
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, 100);
    if (r == 0) continue;
    if (r < 0) return;
    char chunk[4096];
    const ssize_t got = ::read(fd, chunk, sizeof chunk);
    if (got <= 0) return;
    buffer.append(chunk, static_cast<std::size_t>(got));
    for (auto nl = buffer.find('\n'); nl != std::string::npos; nl = buffer.find('\n')) {
      const std::string line = buffer.substr(0, nl);
      buffer.erase(0, nl + 1);
      const auto reply = dmm ? dmm_emulator_.handle(line) : head_emulator_.handle(line);
      if (!reply) continue;
      const std::size_t n = ++l.replies;
      if (n == l.faults.drop_at) return;
      if (n == l.faults.stall_at) std::this_thread::sleep_for(l.faults.stall);
      const std::string out =
          (n == l.faults.garbage_at ? std::string("#\x01?garbage") : *reply) + "\n";
      if (!send_all(fd, out)) return;
    }
    // No command is this long: a client that sends on without a line end is cut off rather
    // than buffered without bound.
    if (buffer.size() > kMaxLineBytes) return;
  }
}

void SimServer::serve_until(const std::atomic<bool>& stop_flag, double duration_s) {
  // The conversion of a larger number to the clock's ticks would overflow into the past.
  constexpr double kForever_s = 3.2e9;
  const auto until = duration_s < kForever_s
                         ? std::chrono::steady_clock::now() +
                               std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(duration_s))
                         : std::chrono::steady_clock::time_point::max();
  while (!stop_flag && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  stop();
}

void SimServer::stop() {
  if (stopping_.exchange(true)) return;
  for (Listener* l : {&dmm_, &head_}) {
    if (l->thread.joinable()) l->thread.join();
    if (l->fd >= 0) ::close(l->fd);
    l->fd = -1;
  }
  std::lock_guard lock(connections_mutex_);
  for (auto& c : connections_) {
    if (c.thread.joinable()) c.thread.join();
  }
  connections_.clear();
}

std::size_t SimServer::connections() {
  reap_finished();
  std::lock_guard lock(connections_mutex_);
  return connections_.size();
}

}  // namespace accelcal::simulator
