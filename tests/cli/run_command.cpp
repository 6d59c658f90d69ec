#include "run_command.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "scratch.hpp"

namespace accelcal::testing {

namespace {

std::string shell_quote(const std::string& s) {
  std::string q;
  q.reserve(s.size() + 2);
  q.push_back('\'');
  for (char c : s) {
    if (c == '\'') {
      q.append("'\\''");
    } else {
      q.push_back(c);
    }
  }
  q.push_back('\'');
  return q;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

CommandResult run_accelcal(const std::vector<std::string>& args) {
  static std::atomic<int> counter{0};
  const std::string base = scratch_path("run_" + std::to_string(counter++));
  std::string cmd = shell_quote(ACCELCAL_BINARY);
  for (const auto& a : args) {
    cmd.push_back(' ');
    cmd.append(shell_quote(a));
  }
  // `timeout` bounds every run: a hung program fails the test instead of the suite.
  cmd = "timeout 60 " + cmd + " > " + shell_quote(base + ".out") + " 2> " +
        shell_quote(base + ".err") + " < /dev/null";
  const int raw = std::system(cmd.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

std::string temp_path(const std::string& name) {
  return scratch_path(name);
}

std::string source_path(const std::string& relative) {
  return std::string(ACCELCAL_SOURCE_DIR) + "/" + relative;
}

}  // namespace accelcal::testing
