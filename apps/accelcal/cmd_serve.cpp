// `accelcal serve`: the run database in a browser while the station measures (docs/serve.md).
#include <fmt/format.h>

#include "accelcal/serve/server.hpp"
#include "accelcal/store/store.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct ServeArgs {
  serve::ServeOptions options;
  std::string token_file;
};

int serve_command(ServeArgs a) {
  if (!a.token_file.empty()) a.options.token = serve::read_token_file(a.token_file);
  a.options.catalogue = catalogue_directory(a.options.catalogue);
  serve::Server server(a.options);
  const int signal = serve::run_until_signalled(server, [&] {
    std::cout << fmt::format(
                     "accelcal serve: {} (database {}, read-only{}); SIGTERM or Ctrl-C stops",
                     server.url(), store::redacted_location(a.options.database),
                     a.options.token.empty() ? "" : "; every request needs the access token")
              << std::endl;
  });
  std::cout << "accelcal serve: stopped" << (signal > 0 ? fmt::format(" (signal {})", signal) : "")
            << std::endl;
  return 0;
}

}  // namespace

void add_serve_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<ServeArgs>();
  args->options.database = "accelcal.db";
  CLI::App* cmd = app.add_subcommand(
      "serve", "The run database in a browser: runs, a run live, preliminary fits, reports");
  cmd->add_option("--db", args->options.database,
                  "Run database: an SQLite file (default accelcal.db) or a postgresql:// URL; "
                  "opened read-only");
  cmd->add_option("--port", args->options.port, "TCP port (default 8080; 0: any free one)");
  cmd->add_option("--bind", args->options.bind,
                  "Address to listen on (default 127.0.0.1; any other needs --token-file)");
  cmd->add_option("--token-file", args->token_file,
                  "File whose first line is the access token every request must carry")
      ->check(CLI::ExistingFile);
  cmd->add_option("--allowed-host", args->options.allowed_hosts,
                  "A host name the pages are reached by, beside the loopback names and the bound "
                  "address (repeatable): requests naming any other Host are answered 421");
  add_catalogue_option(cmd, args->options.catalogue);
  cmd->add_option("--poll-ms", args->options.poll_ms,
                  "How often the pages ask for news, ms (default 2000)");
  cmd->footer(
      "Examples:\n"
      "  accelcal serve --db lab.db\n"
      "  accelcal serve --db lab.db --bind 0.0.0.0 --port 8080 --token-file /etc/accelcal/token");
  cmd->callback([args, &action] { action = [args] { return serve_command(*args); }; });
}

}  // namespace accelcal::cli
