#include "accelcal/core/file.hpp"

#include <fcntl.h>
#include <openssl/evp.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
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

std::string sha256_hex(std::string_view data) {
  // OpenSSL's EVP interface (decision 0010): a maintained, validated implementation.
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (::EVP_Digest(data.data(), data.size(), digest, &length, ::EVP_sha256(), nullptr) != 1) {
    throw Error("SHA-256 could not be computed (OpenSSL EVP_Digest failed)");
  }
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < length; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 0xf];
  }
  return out;
}

namespace {

// The same file as `other`: one inode, whatever the names and links.
bool same_file(const struct stat& a, const std::string& other) {
  struct stat b {};
  return ::stat(other.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

std::string directory_of(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

// A path as one name, whether it exists or not: absolute, without "." and "..".
static std::string one_name(const std::string& path) {
  std::error_code ec;
  const auto p = std::filesystem::weakly_canonical(std::filesystem::absolute(path), ec);
  return ec ? std::filesystem::absolute(path).lexically_normal().string() : p.string();
}

void check_output(const std::string& path, const OutputOptions& options) {
  const SourceLocation where{path, 0, 0, ""};
  // By name first: a database's -wal or -shm that does not exist yet is still the database's
  // (SQLite would take a file of that name for its journal).
  for (const std::string& input : options.inputs) {
    if (input.empty()) continue;
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
      if (one_name(path) == one_name(input + suffix)) {
        throw Error("is " + (std::string(suffix).empty() ? "" : std::string("part of ")) +
                        "an input of this command (" + input +
                        "): an output never replaces it; name another file",
                    where);
      }
    }
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return;  // a new file (a dangling link is replaced, not followed)
    throw Error(std::string("cannot write the file: ") + std::strerror(errno), where);
  }
  if (S_ISDIR(st.st_mode)) throw Error("is a directory: name a file to write", where);
  for (const std::string& input : options.inputs) {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
      if (same_file(st, input + suffix)) {
        throw Error("is " + (std::string(suffix).empty() ? "" : std::string("part of ")) +
                        "an input of this command (" + input +
                        "): an output never replaces it; name another file",
                    where);
      }
    }
  }
  if (!options.force) {
    throw Error("exists already: give --force to replace it, or name another file", where);
  }
}

void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    for (std::size_t j = i + 1; j < outputs.size(); ++j) {
      const auto& [a, pa] = outputs[i];
      const auto& [b, pb] = outputs[j];
      if (pa.empty() || pb.empty() || one_name(pa) != one_name(pb)) continue;
      throw Error(a + " and " + b + " name the same file: give each output a file of its own",
                  SourceLocation{pa, 0, 0, ""});
    }
  }
}

namespace {

[[noreturn]] void cannot_write(int err, const std::string& path) {
  throw Error(std::string("cannot write the file: ") + std::strerror(err) +
                  (err == ENOSPC ? " (free space, then write it again)" : ""),
              SourceLocation{path, 0, 0, ""});
}

// `content` in a new temporary beside `path`, flushed: its name. Nothing is left on failure.
std::string write_temporary(const std::string& path, std::string_view content,
                            const OutputOptions& options) {
  const SourceLocation where{path, 0, 0, ""};
  if (path.empty() || path.back() == '/') throw Error("name a file to write", where);
  check_output(path, options);
  // mkstemp: a random name, created with O_EXCL (a file or link planted there is never
  // followed or truncated), in the target's directory so that the rename stays on one disk.
  std::string tmp = directory_of(path) + "/." + path.substr(path.rfind('/') + 1) + ".XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw Error(std::string("cannot write the file: ") + std::strerror(errno), where);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  int err = 0;  // the first failure's errno
  for (std::string_view rest = content; !rest.empty();) {
    const ssize_t n = ::write(fd, rest.data(), rest.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      err = n < 0 ? errno : ENOSPC;
      break;
    }
    rest.remove_prefix(static_cast<std::size_t>(n));
  }
  if (err == 0 && ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());
    cannot_write(err, path);
  }
  return tmp;
}

}  // namespace

void write_output(const std::string& path, std::string_view content, const OutputOptions& options) {
  StagedOutput(path, content, options).commit();
}

StagedOutput::StagedOutput(std::string path, std::string_view content, const OutputOptions& options)
    : path_(std::move(path)), tmp_(write_temporary(path_, content, options)) {}

StagedOutput::~StagedOutput() {
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
}

void StagedOutput::commit() {
  if (::rename(tmp_.c_str(), path_.c_str()) != 0) cannot_write(errno, path_);
  tmp_.clear();
}

std::string beside_program(const std::vector<std::string>& relative, Installed kind,
                           std::string* tried) {
  std::error_code ec;
  const auto program = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    if (tried != nullptr) *tried = "(the program's own path, /proc/self/exe, cannot be read)";
    return "";
  }
  for (const std::string& path : relative) {
    const std::filesystem::path candidate = (program.parent_path() / path).lexically_normal();
    const bool found = kind == Installed::directory
                           ? std::filesystem::is_directory(candidate, ec)
                           : std::filesystem::is_regular_file(candidate, ec) &&
                                 ::access(candidate.c_str(), X_OK) == 0;
    if (found) return candidate.string();
    if (tried != nullptr) *tried += (tried->empty() ? "" : ", ") + candidate.string();
  }
  return "";
}

}  // namespace accelcal::file
