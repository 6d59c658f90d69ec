// Runs the accelcal program as a user would and captures what it printed and its exit status.
#pragma once

#include <string>
#include <vector>

namespace accelcal::testing {

struct CommandResult {
  int status = -1;  ///< exit status, or -1 if the program did not exit normally
  std::string out;
  std::string err;
};

/// Runs ACCELCAL_BINARY with the arguments (each quoted for the shell).
CommandResult run_accelcal(const std::vector<std::string>& args);

/// Runs another program the same way (found on PATH), bounded to 60 s.
CommandResult run_program(const std::string& program, const std::vector<std::string>& args);

/// The program running in the background (a server, or a run to be killed). Killed (SIGKILL)
/// and reaped on destruction if still running.
class Background {
 public:
  Background(const std::vector<std::string>& args, const std::string& output_file);
  /// Another program (found on PATH), e.g. python3 with a test script.
  Background(const std::string& program, const std::vector<std::string>& args,
             const std::string& output_file);
  ~Background();
  Background(const Background&) = delete;
  Background& operator=(const Background&) = delete;
  /// Sends the signal (SIGKILL by default) and waits for the process; returns its wait status.
  int kill(int signal = 9);
  /// Waits for the process to end by itself, at most `seconds`; -1 if it did not.
  int wait(double seconds);
  int pid() const { return pid_; }

 private:
  int pid_ = -1;
};

/// Waits (at most `seconds`) until `file` contains `text`; returns the file's content then, or
/// what it holds at the deadline.
std::string wait_for_output(const std::string& file, const std::string& text, double seconds);

/// A scratch file of this test process's own (CTest runs tests in parallel processes).
std::string temp_path(const std::string& name);

/// Path of a file in the source tree.
std::string source_path(const std::string& relative);

}  // namespace accelcal::testing
