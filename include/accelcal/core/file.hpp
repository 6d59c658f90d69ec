// Input and output files. One place says what is wrong with a path that cannot be read
// (missing, a directory, unreadable), naming it, so that no reader meets a stream error later;
// and one place writes outputs so that they never destroy an input or leave half a file.
#pragma once

#include <fstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace accelcal::file {

/// Opens `path` for reading in binary mode; throws accelcal::Error naming the file if it does
/// not exist, is a directory or another thing that is not a regular file, or cannot be opened.
std::ifstream open_for_reading(const std::string& path);

/// The whole content of `path` (the same checks).
std::string read_text(const std::string& path);

/// The SHA-256 of `data` ([FIPS180]), as 64 lower-case hexadecimal digits: what identifies a
/// file's content (an imported data file, say).
std::string sha256_hex(std::string_view data);

/// How an output file may be written.
struct OutputOptions {
  bool force = false;  ///< replace an existing file (never one of `inputs`)
  /// Files the command reads (its data, plan, station, the database): an output that is one of
  /// them, by name, link or hard link, is refused even with force. A database's -wal, -shm and
  /// -journal companions count as the database.
  std::vector<std::string> inputs;
};

/// Throws accelcal::Error naming `path` when write_output would refuse it (an input, an
/// existing file without force, a directory): for a command to check before its work.
void check_output(const std::string& path, const OutputOptions& options);

/// Throws accelcal::Error when two of a command's outputs, given as (option, path), name one
/// file (by name, or by link where it exists): each would overwrite the other.
void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

/// Writes `content` to `path` whole or not at all: into a new file of a name no other
/// process can predict, created exclusively in the same directory (O_EXCL, never through a
/// symbolic link), flushed to disk, then renamed over `path`. Throws accelcal::Error naming
/// `path` when it is an input, exists without `force`, is a directory, or cannot be written
/// (and then leaves nothing behind).
void write_output(const std::string& path, std::string_view content, const OutputOptions& options);

/// An output written whole and flushed to its temporary beside `path` (as write_output does),
/// put in place only by commit(): for files that must be on disk before something else is
/// committed (a certificate's number). Never committed, the temporary is removed. Throws
/// accelcal::Error as write_output does.
class StagedOutput {
 public:
  StagedOutput(std::string path, std::string_view content, const OutputOptions& options);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  /// Renames the temporary over the path. Throws accelcal::Error naming the path on failure.
  void commit();

 private:
  std::string path_, tmp_;
};

/// What a file installed with the program is: a directory (the instrument catalogue) or a
/// program (accelcal-full).
enum class Installed { directory, program };

/// The first of `relative` (paths from the running program's directory: "catalogue" in a build
/// tree, "../share/accelcal/catalogue" when installed) that is a `kind`. Empty when none is,
/// with `tried` (when given) listing the paths looked at, or saying that the program's own path
/// cannot be read. Linux: the program is /proc/self/exe.
std::string beside_program(const std::vector<std::string>& relative, Installed kind,
                           std::string* tried = nullptr);

}  // namespace accelcal::file
