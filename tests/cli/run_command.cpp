#include "run_command.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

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
  return run_program(ACCELCAL_BINARY, args);
}

CommandResult run_program(const std::string& program, const std::vector<std::string>& args) {
  static std::atomic<int> counter{0};
  const std::string base = scratch_path("run_" + std::to_string(counter++));
  std::string cmd = shell_quote(program);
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

Background::Background(const std::vector<std::string>& args, const std::string& output_file)
    : Background(ACCELCAL_BINARY, args, output_file) {}

Background::Background(const std::string& program, const std::vector<std::string>& args,
                       const std::string& output_file) {
  std::vector<std::string> argv_s{program};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::fflush(nullptr);  // the child must not write the parent's buffered output again
  pid_ = ::fork();
  if (pid_ == 0) {
    std::freopen(output_file.c_str(), "w", stdout);
    std::freopen((output_file + ".err").c_str(), "w", stderr);
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execvp(argv_s[0].c_str(), argv.data());
    ::_exit(127);
  }
}

Background::~Background() {
  if (pid_ > 0) kill();
}

int Background::kill(int signal) {
  if (pid_ <= 0) return -1;
  ::kill(pid_, signal);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  return status;
}

int Background::wait(double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (pid_ > 0 && std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return status;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return -1;
}

std::string wait_for_output(const std::string& file, const std::string& text, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::string content;
  while (std::chrono::steady_clock::now() < deadline) {
    content = slurp(file);
    if (content.find(text) != std::string::npos) return content;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return content;
}

}  // namespace accelcal::testing
