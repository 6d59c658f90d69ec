// Opening input files: one place says what is wrong with a path that cannot be read (missing,
// a directory, unreadable), naming it, so that no reader meets a stream error later.
#pragma once

#include <fstream>
#include <string>

namespace accelcal::file {

/// Opens `path` for reading in binary mode; throws accelcal::Error naming the file if it does
/// not exist, is a directory or another thing that is not a regular file, or cannot be opened.
std::ifstream open_for_reading(const std::string& path);

/// The whole content of `path` (the same checks).
std::string read_text(const std::string& path);

}  // namespace accelcal::file
