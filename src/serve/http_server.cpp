// The web view's HTTP server (cpp-httplib, decision 0016), the back end accelcal::serve_http
// (serve_module.hpp): the routes, the bounds on what a request may be, the answers.
#include "accelcal/core/version.hpp"
#include "connection_watch.hpp"
#include "serve_module.hpp"

#include <fmt/format.h>
#include <openssl/crypto.h>
#include <sys/stat.h>

#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "accelcal/analysis/calibration_json.hpp"
#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/campaign/stored_report_json.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/history/history_json.hpp"
#include "accelcal/history/unit_history.hpp"
#include "accelcal/live/pages_json.hpp"
#include "accelcal/live/run_view_json.hpp"
#include "accelcal/report/page.hpp"
#include "accelcal/report/page_json.hpp"
#include "accelcal/store/store.hpp"

// Last: through <resolv.h> it defines the macro _res, a parameter name in Eigen's headers.
#include <httplib.h>  // NOLINT(llvm-include-order)

namespace accelcal::serve {

namespace {

using live::Json;

// Set on the accepting thread while it answers a connection the pool has no room for.
thread_local bool refusing = false;

// The library's thread pool with a bound on the connections waiting for a thread: beyond it, a
// connection is answered at once with 503 on the accepting thread (which then accepts nothing
// else until that answer is written, within the time limit), so that a flood of connections
// costs a bounded number of sockets and threads, not one each.
class BoundedPool : public httplib::TaskQueue {
 public:
  BoundedPool(int threads, int queued) : max_queued_(static_cast<std::size_t>(queued)) {
    for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
  }

  void enqueue(std::function<void()> fn) override {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (jobs_.size() < max_queued_) {
        jobs_.push_back(std::move(fn));
        cond_.notify_one();
        return;
      }
    }
    refusing = true;
    fn();
    refusing = false;
  }

  void shutdown() override {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    cond_.notify_all();
    for (auto& t : workers_) t.join();
  }

 private:
  void work() {
    for (;;) {
      std::function<void()> fn;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cond_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
        if (stopping_ && jobs_.empty()) return;
        fn = std::move(jobs_.front());
        jobs_.pop_front();
      }
      fn();
    }
  }

  std::size_t max_queued_;
  std::vector<std::thread> workers_;
  std::deque<std::function<void()>> jobs_;
  std::mutex mutex_;
  std::condition_variable cond_;
  bool stopping_ = false;
};

bool same_secret(const std::string& given, const std::string& token) {
  return given.size() == token.size() &&
         CRYPTO_memcmp(given.data(), token.data(), token.size()) == 0;
}

// The token a request carries: "Authorization: Bearer TOKEN", or ?token=TOKEN (a browser's link).
std::string token_of(const httplib::Request& req) {
  const std::string auth = req.get_header_value("Authorization");
  const std::string bearer = "Bearer ";
  if (auth.rfind(bearer, 0) == 0) return auth.substr(bearer.size());
  return req.get_param_value("token");
}

std::string query_encoded(const std::string& s) {
  std::string out;
  for (const unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += fmt::format("%{:02X}", c);
    }
  }
  return out;
}

const char* status_text(int status) {
  switch (status) {
    case 401:
      return "Unauthorized";
    case 404:
      return "Not Found";
    case 405:
      return "Method Not Allowed";
    case 409:
      return "Conflict";
    case 413:
      return "Payload Too Large";
    case 414:
      return "URI Too Long";
    case 422:
      return "Unprocessable Content";
    case 431:
      return "Request Header Fields Too Large";
    case 503:
      return "Service Unavailable";
    case 500:
      return "Internal Server Error";
    default:
      return "Error";
  }
}

// The body a request says it has, bytes (the largest size for a length that is not a number).
std::size_t declared_length(const httplib::Request& req) {
  const std::string length = req.get_header_value("Content-Length");
  if (length.empty()) return 0;
  try {
    return std::stoull(length);
  } catch (const std::exception&) {
    return std::numeric_limits<std::size_t>::max();
  }
}

bool is_api(const httplib::Request& req) {
  return req.path.rfind("/api/", 0) == 0;
}

void answer_error(const httplib::Request& req, httplib::Response& res, int status,
                  const std::string& message) {
  res.status = status;
  if (is_api(req)) {
    res.set_content(Json{{"error", message}, {"status", status}}.dump() + "\n", "application/json");
  } else {
    res.set_content(live::message_page(status, status_text(status), message),
                    "text/html; charset=utf-8");
  }
}

std::optional<long> run_id_of(const httplib::Request& req) {
  try {
    return std::stol(req.matches[1].str());
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

struct HttpServer {
  ServeOptions options;
  store::Store db;
  calibration::Catalogue catalogue;
  httplib::Server http;
  int port = 0;
  std::unique_ptr<ConnectionWatch> watch;  // made once the port is bound
  std::mutex db_mutex;  // one connection to the database, one request at a time on it
  // A run's results, made again only when its readings or status change.
  struct Cached {
    long readings = -1;
    std::string status;
    Json results;
  };
  std::map<long, Cached> results;
  std::map<long, std::string> reports;  // of complete runs, which no longer change

  explicit HttpServer(ServeOptions o)
      : options(std::move(o)),
        db(options.database, store::Access::read_only),
        catalogue(options.catalogue),
        opened(identity_of(options.database)) {}

  // The database file as it was opened (device and inode), to tell when it is deleted or
  // replaced under the server: the open connection would go on reading the old file, or
  // misread a new one as damaged. Nothing for a PostgreSQL database.
  struct FileIdentity {
    bool file = false;
    dev_t device = 0;
    ino_t inode = 0;
  };
  FileIdentity opened;

  static FileIdentity identity_of(const std::string& database) {
    struct stat st {};
    if (database.rfind("postgresql://", 0) == 0 || database.rfind("postgres://", 0) == 0 ||
        ::stat(database.c_str(), &st) != 0) {
      return {};
    }
    return {true, st.st_dev, st.st_ino};
  }

  // What became of the database file since it was opened: empty when it is still there.
  std::string database_moved() const {
    if (!opened.file) return {};
    struct stat st {};
    if (::stat(options.database.c_str(), &st) != 0) {
      return "the database " + options.database +
             " was deleted or moved away while this server was running: it is gone from there, "
             "so nothing here is current; start accelcal serve again on the database";
    }
    if (st.st_dev != opened.device || st.st_ino != opened.inode) {
      return "the database " + options.database +
             " was replaced by another file while this server was running (restored from a "
             "backup or copied over, say): start accelcal serve again to show the new one";
    }
    return {};
  }

  live::PageOptions page_options(const httplib::Request& req) const {
    live::PageOptions p;
    p.poll_ms = options.poll_ms;
    if (!options.token.empty() && req.has_param("token")) {
      p.query = "?token=" + query_encoded(req.get_param_value("token"));
    }
    return p;
  }

  // The run's document as GET /api/runs/N gives it, or empty for an unknown run.
  std::optional<Json> run_document(long id) {
    std::lock_guard<std::mutex> lock(db_mutex);
    std::optional<Json> state = live::run_state_json(db, id, catalogue);
    if (!state) return std::nullopt;
    // Fitted again only when the readings or the status changed since the last request.
    const long readings = (*state)["readings"].get<long>();
    const std::string status = (*state)["status"].get<std::string>();
    Cached& c = results[id];
    if (c.readings != readings || c.status != status) {
      c = {readings, status, live::run_results_json(db, *db.run(id), catalogue)};
    }
    (*state)["results"] = c.results;
    return state;
  }

  // The report of a complete run (its HTML and JSON document), made once.
  std::optional<std::string> report_html(long id, int& status, std::string& why) {
    std::lock_guard<std::mutex> lock(db_mutex);
    const auto cached = reports.find(id);
    if (cached != reports.end()) return cached->second;
    const std::optional<store::RunRecord> record = db.run(id);
    if (!record) {
      status = 404;
      why = fmt::format("there is no run {} in the database", id);
      return std::nullopt;
    }
    if (record->status != store::RunStatus::complete) {
      status = 409;
      why = fmt::format(
          "run {} is {}: its report is made when it is complete; its page shows "
          "the preliminary results",
          id, store::to_string(record->status));
      return std::nullopt;
    }
    try {
      analysis::ReportParts parts = campaign::stored_report_parts(db, id, catalogue, {});
      std::string html =
          report::report_html(analysis::report_document(std::move(parts), version_line()));
      return reports[id] = std::move(html);
    } catch (const Error& e) {
      status = 422;
      why = e.what();
      return std::nullopt;
    }
  }

  void routes() {
    http.Get("/", [this](const httplib::Request& req, httplib::Response& res) {
      Json runs;
      {
        std::lock_guard<std::mutex> lock(db_mutex);
        runs = live::run_list_json(db);
      }
      res.set_content(live::run_list_page(runs, page_options(req)), "text/html; charset=utf-8");
    });
    http.Get("/api/runs", [this](const httplib::Request&, httplib::Response& res) {
      std::lock_guard<std::mutex> lock(db_mutex);
      res.set_content(live::run_list_json(db).dump() + "\n", "application/json");
    });
    http.Get(R"(/runs/(\d{1,15}))", [this](const httplib::Request& req, httplib::Response& res) {
      const auto id = run_id_of(req);
      const std::optional<Json> run = id ? run_document(*id) : std::nullopt;
      if (!run) return answer_error(req, res, 404, "there is no such run in the database");
      res.set_content(live::run_page(*run, page_options(req)), "text/html; charset=utf-8");
    });
    http.Get(R"(/api/runs/(\d{1,15}))",
             [this](const httplib::Request& req, httplib::Response& res) {
               const auto id = run_id_of(req);
               const std::optional<Json> run = id ? run_document(*id) : std::nullopt;
               if (!run) return answer_error(req, res, 404, "there is no such run in the database");
               res.set_content(run->dump() + "\n", "application/json");
             });
    http.Get(R"(/runs/(\d{1,15})/report)",
             [this](const httplib::Request& req, httplib::Response& res) {
               int status = 500;
               std::string why;
               const auto id = run_id_of(req);
               const auto html = id ? report_html(*id, status, why) : std::nullopt;
               if (!html) return answer_error(req, res, id ? status : 404, why);
               res.set_content(*html, "text/html; charset=utf-8");
             });
    http.Get(R"(/units/(.{1,200})/history)",
             [this](const httplib::Request& req, httplib::Response& res) {
               history_route(req, res, false);
             });
    http.Get(R"(/api/units/(.{1,200})/history)",
             [this](const httplib::Request& req, httplib::Response& res) {
               history_route(req, res, true);
             });
  }

  void history_route(const httplib::Request& req, httplib::Response& res, bool json) {
    const std::string serial = req.matches[1].str();
    const history::HistoryOptions o;
    std::lock_guard<std::mutex> lock(db_mutex);
    try {
      const history::UnitHistory h = history::unit_history(db, serial, catalogue, o);
      if (json) {
        res.set_content(history::history_json(h, o).dump() + "\n", "application/json");
      } else {
        res.set_content(history::history_html(h, o), "text/html; charset=utf-8");
      }
    } catch (const Error& e) {
      answer_error(req, res, 404, e.what());
    }
  }

  // Before any route: the overload answer, the methods, the bounds and the token.
  httplib::Server::HandlerResponse screen(const httplib::Request& req, httplib::Response& res) {
    using R = httplib::Server::HandlerResponse;
    if (refusing) {
      res.set_header("Connection", "close");
      res.set_header("Retry-After", "2");
      answer_error(req, res, 503, "the server is busy: try again in a moment");
      return R::Handled;
    }
    if (!host_allowed(req.get_header_value("Host"), options)) {
      res.set_header("Connection", "close");
      answer_error(req, res, 421,
                   "this server answers for localhost, its loopback addresses, the address it "
                   "listens on and the names given with --allowed-host, not for '" +
                       req.get_header_value("Host") +
                       "': a page of another site must not read the run database");
      return R::Handled;
    }
    if (const std::string moved = database_moved(); !moved.empty()) {
      answer_error(req, res, 503, moved);
      return R::Handled;
    }
    if (req.method != "GET" && req.method != "HEAD") {
      res.set_header("Allow", "GET, HEAD");
      answer_error(req, res, 405, "the database is read-only here: only GET and HEAD are answered");
      return R::Handled;
    }
    if (req.headers.size() > options.max_headers) {
      res.set_header("Connection", "close");
      answer_error(req, res, 431,
                   fmt::format("{} header fields: at most {} are accepted", req.headers.size(),
                               options.max_headers));
      return R::Handled;
    }
    if (req.has_header("Transfer-Encoding") || declared_length(req) > options.max_body ||
        req.body.size() > options.max_body) {
      res.set_header("Connection", "close");
      answer_error(req, res, 413, "a request here has no body");
      return R::Handled;
    }
    if (!options.token.empty() && !same_secret(token_of(req), options.token)) {
      res.set_header("WWW-Authenticate", "Bearer realm=\"accelcal\"");
      answer_error(req, res, 401,
                   "an access token is needed: send it as \"Authorization: Bearer TOKEN\", or "
                   "open the page with ?token=TOKEN");
      return R::Handled;
    }
    return R::Unhandled;
  }

  void configure() {
    http.new_task_queue = [this] { return new BoundedPool(options.threads, options.queued); };
    http.set_payload_max_length(options.max_body);
    http.set_read_timeout(options.timeout_s, 0);
    http.set_write_timeout(options.timeout_s, 0);
    http.set_keep_alive_timeout(options.timeout_s);
    http.set_keep_alive_max_count(100);
    http.set_default_headers({
        {"Cache-Control", "no-store"},
        {"X-Content-Type-Options", "nosniff"},
        {"Referrer-Policy", "no-referrer"},
        {"X-Frame-Options", "DENY"},
        {"Content-Security-Policy",
         "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; "
         "img-src data:; connect-src 'self'; base-uri 'none'; form-action 'none'; "
         "frame-ancestors 'none'"},
    });
    http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      if (watch) watch->request_read(req.remote_addr, req.remote_port);
      return screen(req, res);
    });
    http.set_logger([this](const httplib::Request& req, const httplib::Response&) {
      if (watch) watch->answered(req.remote_addr, req.remote_port);
    });
    http.set_exception_handler(
        [](const httplib::Request& req, httplib::Response& res, std::exception_ptr ep) {
          std::string what = "unknown error";
          try {
            std::rethrow_exception(ep);
          } catch (const std::exception& e) {
            what = e.what();
          } catch (...) {
          }
          answer_error(req, res, 500, "the request could not be answered: " + what);
        });
    http.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
      if (!res.body.empty()) return;
      const std::string message =
          res.status == 404   ? "there is no such page: the runs are at /, their JSON at /api/runs"
          : res.status == 413 ? "a request here has no body"
          : res.status == 414 ? "the request's address is too long"
                              : "the request was refused";
      answer_error(req, res, res.status, message);
    });
  }

  // Binds the address: the given port, or any free one for port 0.
  void bind() {
    const ServeOptions& o = options;
    if (o.port == 0) {
      port = http.bind_to_any_port(o.bind);
    } else {
      port = http.bind_to_port(o.bind, o.port) ? o.port : -1;
    }
    if (port <= 0) {
      throw Error(
          fmt::format("cannot listen on {} port {}: {} (is another server using the port, "
                      "or is the address not one of this host's?)",
                      o.bind, o.port, std::strerror(errno)));
    }
    // A whole request within twice the per-read timeout of its connection or its last answer
    // (the second for the wait in the queue when every worker is busy).
    watch = std::make_unique<ConnectionWatch>(port, std::chrono::seconds(2 * o.timeout_s));
  }
};

}  // namespace

}  // namespace accelcal::serve

namespace {

using accelcal::serve::HttpServer;

void* open_server(const accelcal::serve::ServeOptions& options) {
  auto server = std::make_unique<HttpServer>(options);
  server->configure();
  server->routes();
  server->bind();
  return server.release();
}
void close_server(void* s) {
  delete static_cast<HttpServer*>(s);
}
int server_port(void* s) {
  return static_cast<HttpServer*>(s)->port;
}
void run_server(void* s) {
  static_cast<HttpServer*>(s)->http.listen_after_bind();
}
void stop_server(void* s) {
  auto* server = static_cast<HttpServer*>(s);
  server->http.stop();
  if (server->watch) server->watch->close_all();
}

constexpr accelcal::serve::detail::ServeModule kModule{open_server, close_server, server_port,
                                                       run_server, stop_server};

}  // namespace

extern "C" const accelcal::serve::detail::ServeModule* accelcal_serve_http_module() {
  return &kModule;
}
