#include "accelcal/core/file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <sstream>

#include "accelcal/core/error.hpp"

namespace accelcal::file {

std::ifstream open_for_reading(const std::string& path) {
  const SourceLocation where{path, 0, 0, ""};
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    throw Error(std::string("cannot open file for reading: ") + std::strerror(errno), where);
  }
  if (S_ISDIR(st.st_mode)) throw Error("is a directory, not a file", where);
  // A named pipe or a character device (e.g. /dev/stdin) streams as a file does; a socket or
  // a block device is no input of ours.
  if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode) && !S_ISCHR(st.st_mode)) {
    throw Error("is not a regular file", where);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(std::string("cannot open file for reading: ") + std::strerror(errno), where);
  return in;
}

std::string read_text(const std::string& path) {
  std::ifstream in = open_for_reading(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error("cannot read the file", SourceLocation{path, 0, 0, ""});
  return ss.str();
}

}  // namespace accelcal::file
