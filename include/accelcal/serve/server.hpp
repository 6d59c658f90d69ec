// `accelcal serve`: the run database in a browser while the station measures (docs/serve.md).
// A small HTTP server (cpp-httplib, decision 0016) over the pages and JSON documents of
// accelcal/live: read-only (the database is opened so, and only GET and HEAD are answered),
// on 127.0.0.1 unless told otherwise, with an access token checked on every request when one is
// given (and required for any other address), and bounded in what it accepts: the request line
// and each header line (8 KiB, the library's), the number of headers, the body, the connections
// served at once and queued, and the time a client may take.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace accelcal::serve {

struct ServeOptions {
  std::string database;   ///< a file or a postgresql:// URL, opened read-only
  std::string catalogue;  ///< the instrument catalogue's directory (the stored plans name it)
  std::string bind = "127.0.0.1";
  int port = 8080;               ///< 0: any free port (Server::port says which)
  std::string token;             ///< empty: none (allowed on a loopback address only)
  int threads = 4;               ///< connections served at once
  int queued = 16;               ///< connections waiting beyond those; more are answered 503
  std::size_t max_headers = 64;  ///< a request with more is answered 431
  std::size_t max_body = 0;      ///< bytes; a GET needs none (413 beyond)
  int timeout_s = 5;             ///< to read a request and to write a response
  int poll_ms = 2000;            ///< how often the pages ask for news
  /// Host names (or addresses) requests may name in their Host header beside the loopback
  /// names and the bound address: a page of another site that a DNS name rebound to this host
  /// is answered 421, not with the run database.
  std::vector<std::string> allowed_hosts;
  /// Throws accelcal::Error naming the option: a port outside 0..65535, a non-loopback address
  /// without a token, a token shorter than 16 characters or with spaces, counts below 1.
  void validate() const;
};

/// 127.0.0.0/8, ::1 and "localhost".
bool is_loopback(const std::string& address);

/// Whether a request's Host header (with or without its port, IPv6 in brackets) names this
/// server: a loopback name, the address it is bound to, or one of options.allowed_hosts,
/// compared without regard to case. An absent Host (HTTP/1.0) is allowed.
bool host_allowed(const std::string& host_header, const ServeOptions& options);

/// The token of a token file: its first line without the line end. Throws accelcal::Error naming
/// the file when it cannot be read or the token is empty.
std::string read_token_file(const std::string& path);

class Server {
 public:
  /// Opens the database read-only and binds the address; throws accelcal::Error saying which of
  /// the two failed and why (the address in use, say).
  explicit Server(ServeOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  int port() const;
  /// "http://ADDRESS:PORT/".
  std::string url() const;
  /// Serves until stop() (from any thread, or a signal by run_until_signalled).
  void run();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Serves until SIGTERM or SIGINT (blocked in the calling thread and the server's, and taken by
/// the calling thread), then stops cleanly: connections in hand are answered, none is cut off
/// mid-response. `ready` (e.g. printing the address) is called once the signals are blocked and
/// the server is starting, so that a signal sent on its word stops the server cleanly. Call
/// before starting any other thread. Returns the signal.
int run_until_signalled(Server& server, const std::function<void()>& ready = {});

}  // namespace accelcal::serve
