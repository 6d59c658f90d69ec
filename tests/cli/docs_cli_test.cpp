// The documentation's examples run as written (issue 17): every `$ accelcal ...` line of
// README.md and every example in a command's --help, so that the documentation cannot drift
// from the program. Each runs in a scratch directory of its own: paths into examples/ and tests/
// point at the source tree, files the examples write land in the scratch directory, and the
// simulated station is served on free ports of 127.0.0.1 (the only change to an example).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;

struct Example {
  std::string where;  ///< README.md:LINE or "accelcal fit --help"
  std::vector<std::string> words;
};

// Words of a shell line as the examples write them: double quotes, a comment from '#', a
// trailing '&' (served in the background), '> FILE' (the output is captured instead).
std::vector<std::string> words_of(const std::string& line) {
  std::vector<std::string> words;
  std::string word;
  bool quoted = false, any = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
      any = true;
    } else if (!quoted && (c == ' ' || c == '\t')) {
      if (any) words.push_back(word);
      word.clear();
      any = false;
    } else if (!quoted && c == '#' && !any) {
      break;
    } else {
      word += c;
      any = true;
    }
  }
  if (any) words.push_back(word);
  if (!words.empty() && words.back() == "&") words.pop_back();
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (words[i] == ">") {
      words.resize(i);
      break;
    }
  }
  return words;
}

std::vector<Example> readme_examples() {
  std::ifstream in(source_path("README.md"));
  std::vector<Example> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("$ accelcal ", 0) == 0) {
      out.push_back({"README.md:" + std::to_string(n), words_of(line.substr(2))});
    }
  }
  return out;
}

// The examples of `accelcal ARGS --help`: the lines after "Example:" that start "accelcal ".
std::vector<Example> help_examples(const std::vector<std::string>& command) {
  std::vector<std::string> args = command;
  args.push_back("--help");
  const auto r = run_accelcal(args);
  EXPECT_EQ(r.status, 0) << r.err;
  std::vector<Example> out;
  std::istringstream in(r.out);
  std::string line;
  bool examples = false;
  std::string name = "accelcal";
  for (const auto& w : command) name += " " + w;
  while (std::getline(in, line)) {
    if (line.rfind("Example", 0) == 0) examples = true;
    const auto first = line.find_first_not_of(' ');
    if (examples && first != std::string::npos && line.compare(first, 9, "accelcal ") == 0) {
      out.push_back({name + " --help", words_of(line.substr(first))});
    }
  }
  EXPECT_FALSE(out.empty()) << name << " --help has no example";
  return out;
}

class Docs {
 public:
  explicit Docs(SimStation& station) : station_(station) {}

  // The example's words as run here: source paths, scratch outputs, the served station.
  std::vector<std::string> arguments(const Example& e) const {
    std::vector<std::string> args(e.words.begin() + 1, e.words.end());  // without "accelcal"
    for (std::size_t i = 0; i < args.size(); ++i) {
      std::string& a = args[i];
      const bool after_station = i > 0 && args[i - 1] == "--station";
      if (after_station) {
        a = station_.station_file;
      } else if (a.rfind("examples/", 0) == 0 || a.rfind("tests/", 0) == 0) {
        a = source_path(a);
      } else if (a.rfind('-', 0) != 0 && a.find("://") == std::string::npos &&
                 (a.ends_with(".db") || a.ends_with(".html") || a.ends_with(".json") ||
                  a.ends_with(".csv") || a.ends_with(".pdf") || a.ends_with(".xlsx") ||
                  a.ends_with(".toml") || a.ends_with(".xml"))) {
        a = temp_path("docs-" + a);
      }
    }
    return args;
  }

 private:
  SimStation& station_;
};

bool needs_remote_database(const Example& e) {
  for (const auto& w : e.words) {
    if (w.find("postgresql://") != std::string::npos) return true;
  }
  return false;
}

// What an example must do: exit 0, unless the documentation shows it failing.
void run_example(const Docs& docs, const Example& e, std::set<std::string>& seen) {
  std::string text;
  for (const auto& w : e.words) text += (text.empty() ? "" : " ") + w;
  SCOPED_TRACE(e.where + ": " + text);
  if (!seen.insert(text).second) return;
  if (needs_remote_database(e)) {
    std::cout << "[ docs ] not run (a remote database; CliReport.StoredRunOnPostgresql runs it "
                 "on a local server): "
              << text << '\n';
    return;
  }
  std::vector<std::string> args = docs.arguments(e);
  if (args.at(0) == "sim-server") {
    // A server: it must start and serve; it is stopped after two seconds, on a free port.
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == "--port") args[i + 1] = "0";
      if (args[i] == "--duration-s") args[i + 1] = "2";
    }
    const std::string log = temp_path("docs-sim-server.log");
    Background server(args, log);
    EXPECT_THAT(wait_for_output(log, "DMM on", 5.0), HasSubstr("DMM on"));
    return;
  }
  if (args.at(0) == "serve") {
    // A server too: on a free port of 127.0.0.1 (whatever address the example binds), with a
    // token of the test's for the example's token file; it must start, then stop on SIGTERM.
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == "--port") args[i + 1] = "0";
      if (args[i] == "--bind") args[i + 1] = "127.0.0.1";
      if (args[i] == "--token-file") {
        args[i + 1] = temp_path("docs-token");
        std::ofstream(args[i + 1]) << "0123456789abcdef0123456789abcdef\n";
      }
    }
    if (std::find(args.begin(), args.end(), "--port") == args.end()) {
      args.insert(args.end(), {"--port", "0"});
    }
    const std::string log = temp_path("docs-serve.log");
    std::remove(log.c_str());  // not the previous example's line
    Background server(args, log);
    EXPECT_THAT(wait_for_output(log, "accelcal serve: http://127.0.0.1:", 10.0),
                HasSubstr("accelcal serve: http://127.0.0.1:"));
    const int status = server.kill(SIGTERM);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << read_file(log) << read_file(log + ".err");
    return;
  }
  const auto r = run_accelcal(args);
  if (text.find("tests/cli/bad/") != std::string::npos) {
    EXPECT_EQ(r.status, 2) << r.out << r.err;  // README shows this one's error
    EXPECT_THAT(r.err, HasSubstr("accelcal: error: "));
  } else if (text.find("run --resume") != std::string::npos) {
    // Resuming after an interruption; the documented run completed, which it says.
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    EXPECT_THAT(r.err, HasSubstr("is complete: nothing to resume"));
  } else {
    EXPECT_EQ(r.status, 0) << r.out.substr(0, 2000) << r.err;
  }
}

TEST(Docs, EveryExampleRunsAsWritten) {
  SimStation station("001", "docs");
  ASSERT_TRUE(station.server) << "the simulated station did not start";
  const Docs docs(station);
  std::set<std::string> seen;
  // README first: its station example makes the database the later examples read.
  std::vector<Example> all = readme_examples();
  EXPECT_GE(all.size(), 20u);
  const std::vector<std::vector<std::string>> commands{{"fit"},
                                                       {"demo"},
                                                       {"uncertainty"},
                                                       {"budget"},
                                                       {"curvefit"},
                                                       {"tempco"},
                                                       {"allan"},
                                                       {"sim-server"},
                                                       {"run"},
                                                       {"report"},
                                                       {"db", "list"},
                                                       {"db", "show"},
                                                       {"db", "export"},
                                                       {"db", "import"},
                                                       {"db", "check"},
                                                       {"db", "backup"},
                                                       {"certificate", "issue"},
                                                       {"certificate", "list"},
                                                       {"certificate", "show"},
                                                       {"certificate", "verify"},
                                                       {"dcc", "read"},
                                                       {"audit"},
                                                       {"audit", "verify"},
                                                       {"user", "list"},
                                                       {"serve"}};
  for (const auto& c : commands) {
    const auto h = help_examples(c);
    all.insert(all.end(), h.begin(), h.end());
  }
  std::cout << "[ docs ] " << all.size() << " examples\n";
  for (const auto& e : all) {
    // The station examples after README's own run of the campaign, which starts the server.
    if (e.words.size() > 1 && e.words[1] == "sim-server" && e.where.rfind("README", 0) == 0) {
      continue;  // the station above is that server
    }
    run_example(docs, e, seen);
  }
}

}  // namespace
}  // namespace accelcal::testing
