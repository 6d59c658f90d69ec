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

/// A scratch file of this test process's own (CTest runs tests in parallel processes).
std::string temp_path(const std::string& name);

/// Path of a file in the source tree.
std::string source_path(const std::string& relative);

}  // namespace accelcal::testing
