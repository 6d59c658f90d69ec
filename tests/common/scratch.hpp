// A scratch directory of this test process's own (CTest runs tests in parallel processes),
// removed with everything in it when the process ends.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace accelcal::testing {

inline const std::filesystem::path& scratch_dir() {
  struct Dir {
    std::filesystem::path path;
    Dir()
        : path(std::filesystem::path(::testing::TempDir()) /
               ("accelcal_test_" + std::to_string(::getpid()))) {
      std::filesystem::create_directories(path);
    }
    ~Dir() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Dir dir;
  return dir.path;
}

/// A path in the scratch directory.
inline std::string scratch_path(const std::string& name) {
  return (scratch_dir() / name).string();
}

}  // namespace accelcal::testing
