// `accelcal serve`'s options and the server's face: the HTTP server itself is the back end
// accelcal::serve_http (serve_module.hpp).
#include "accelcal/serve/server.hpp"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <thread>
#include <utility>

#include "accelcal/core/error.hpp"
#include "backend.hpp"
#include "serve_module.hpp"

namespace accelcal::serve {

namespace {

const detail::ServeModule& module() {
  if (accelcal_serve_http_module == nullptr) {
    throw Error(accelcal::detail::missing_backend("web view's HTTP server", "serve_http",
                                                  "ACCELCAL_WITH_HTTP"));
  }
  return *accelcal_serve_http_module();
}

// The name of a Host header without its port: "[::1]:8080" -> "::1", "Lab-PC:80" -> "lab-pc".
std::string host_name(std::string h) {
  for (auto& c : h) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!h.empty() && h.front() == '[') {
    const auto close = h.find(']');
    return close == std::string::npos ? h : h.substr(1, close - 1);
  }
  const auto colon = h.find(':');
  if (colon != std::string::npos && h.find(':', colon + 1) == std::string::npos) h.resize(colon);
  if (!h.empty() && h.back() == '.') h.pop_back();  // "localhost." is localhost
  return h;
}

}  // namespace

bool host_allowed(const std::string& host_header, const ServeOptions& options) {
  if (host_header.empty()) return true;
  const std::string name = host_name(host_header);
  if (is_loopback(name) || name == host_name(options.bind)) return true;
  for (const auto& a : options.allowed_hosts) {
    if (name == host_name(a)) return true;
  }
  return false;
}

void ServeOptions::validate() const {
  if (port < 0 || port > 65535) {
    throw Error(fmt::format("--port {}: a TCP port is 0 (any free one) to 65535", port));
  }
  if (!is_loopback(bind) && token.empty()) {
    throw Error(fmt::format(
        "--bind {}: other hosts could read the run database; give --token-file FILE with an "
        "access token (16 characters or more), or bind 127.0.0.1",
        bind));
  }
  if (!token.empty() && token.size() < 16) {
    throw Error(
        fmt::format("the access token has {} characters: give one of 16 or more (e.g. "
                    "from openssl rand -hex 16)",
                    token.size()));
  }
  for (const char c : token) {
    if (static_cast<unsigned char>(c) <= ' ' || c == 0x7f) {
      throw Error("the access token holds a space or a control character: give one without");
    }
  }
  if (threads < 1 || queued < 1 || max_headers < 1 || timeout_s < 1 || poll_ms < 100) {
    throw Error("threads, queued, max_headers and timeout_s must be at least 1, poll_ms 100");
  }
}

bool is_loopback(const std::string& address) {
  if (address == "localhost" || address == "::1") return true;
  in_addr a{};
  if (::inet_pton(AF_INET, address.c_str(), &a) != 1) return false;
  return (ntohl(a.s_addr) >> 24) == 127;
}

std::string read_token_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw Error(std::string("cannot read the token file: ") + std::strerror(errno),
                SourceLocation{path, 0, 0, ""});
  }
  std::string token;
  std::getline(in, token);
  if (!token.empty() && token.back() == '\r') token.pop_back();
  if (token.empty()) {
    throw Error("the token file's first line is empty: write the access token there",
                SourceLocation{path, 1, 0, ""});
  }
  return token;
}

struct Server::Impl {
  const detail::ServeModule* module = nullptr;
  void* server = nullptr;
  ServeOptions options;
  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (server != nullptr) module->close(server);
  }
};

Server::Server(ServeOptions options) {
  options.validate();
  impl_ = std::make_unique<Impl>();
  impl_->module = &module();
  impl_->options = std::move(options);
  impl_->server = impl_->module->open(impl_->options);
}

Server::~Server() = default;

int Server::port() const {
  return impl_->module->port(impl_->server);
}

std::string Server::url() const {
  const std::string& host = impl_->options.bind;
  return host.find(':') != std::string::npos ? fmt::format("http://[{}]:{}/", host, port())
                                             : fmt::format("http://{}:{}/", host, port());
}

void Server::run() {
  impl_->module->run(impl_->server);
}

void Server::stop() {
  impl_->module->stop(impl_->server);
}

int run_until_signalled(Server& server, const std::function<void()>& ready) {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::atomic<bool> ended{false};
  std::thread serving([&] {
    server.run();
    ended = true;
  });
  // Only now, with the signals taken by this thread, is the server announced: a signal sent on
  // seeing the announcement can no longer end the process uncleanly.
  if (ready) ready();
  int signal = 0;
  while (!ended && signal <= 0) {
    const timespec wait{0, 200'000'000};
    signal = sigtimedwait(&signals, nullptr, &wait);
  }
  // A stop before the serving thread has begun to listen is lost (the library stops a server
  // that runs): asked again until it has ended.
  while (!ended) {
    server.stop();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  serving.join();
  return std::max(signal, 0);
}

}  // namespace accelcal::serve
