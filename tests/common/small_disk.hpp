// A tmpfs of a few megabytes mounted on a scratch directory (root only), for what a full or
// read-only disk does to the program; unmounted when the test ends.
#pragma once

#include <gtest/gtest.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "scratch.hpp"

namespace accelcal::testing {

class SmallDisk {
 public:
  /// `size` as mount(8) takes it, e.g. "4m"; mounted() says whether it worked.
  SmallDisk(const std::string& name, const std::string& size)
      : dir_(scratch_path(name)), size_(size) {
    std::filesystem::create_directories(dir_);
    mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, ("size=" + size_).c_str()) == 0;
    if (!mounted_) why_ = std::strerror(errno);
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;

  bool mounted() const { return mounted_; }
  /// Why it could not be mounted.
  const std::string& why() const { return why_; }
  std::string path(const std::string& file) const { return dir_ + "/" + file; }
  const std::string& dir() const { return dir_; }
  /// Makes the file system read-only; false if that failed.
  bool make_read_only() {
    return ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY,
                   ("size=" + size_).c_str()) == 0;
  }

 private:
  std::string dir_, size_, why_;
  bool mounted_ = false;
};

}  // namespace accelcal::testing
