// The version of accelcal a program was built as: one number, set once (the project's CMake
// version), and the commit of the checkout it was built from, so that a result can name the
// exact software that produced it ([ISO17025] §7.11).
#pragma once

#include <string>

namespace accelcal {

/// The release version, e.g. "0.1.0".
const char* version();
/// The commit built from (12 hex digits, "+" when the checkout had changes), or "" when built
/// from a source tree without git.
const char* commit();
/// "0.1.0 (commit 0123456789ab)", or "0.1.0" without a commit: what --version prints after the
/// program's name, and what runs and documents are stamped with.
std::string version_line();

}  // namespace accelcal
