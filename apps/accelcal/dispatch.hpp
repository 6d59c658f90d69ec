// The front program's choice (decision 0027): accelcal links none of the optional back ends,
// so that the commands most runs are made of do not load their libraries at start-up; a
// command line that needs one is run by accelcal-full, the same command line with every back
// end this build has.
#pragma once

#include <string>

namespace accelcal::cli {

/// Whether the command line may need a back end: the commands that write or read a DCC or
/// serve (certificate, dcc, serve), a PostgreSQL database named anywhere on it, or a workbook
/// (--xlsx). Decided from the words alone, before any work, so that nothing is done twice.
bool needs_backends(int argc, char** argv);

/// Where accelcal-full is: ACCELCAL_FULL_PROGRAM when set, else beside this program (a build
/// tree), else in ../LIBEXECDIR/accelcal (installed). Empty, with `tried` listing where it was
/// looked for, when it is in none of them.
std::string full_program(std::string& tried);

/// Set to the program accelcal runs as accelcal-full, in that program's environment.
inline constexpr const char* kDispatched = "ACCELCAL_DISPATCHED_TO";

/// Runs the command line in accelcal-full in place of this program. Returns only when it
/// cannot, with the exit status 2 after saying why on standard error.
int run_full_program(char** argv);

}  // namespace accelcal::cli
