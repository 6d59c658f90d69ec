#include "dispatch.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string_view>

#include "accelcal/core/file.hpp"

namespace accelcal::cli {

bool needs_backends(int argc, char** argv) {
  if (argc < 2) return false;
  const std::string_view command = argv[1];
  if (command == "certificate" || command == "dcc" || command == "serve") return true;
  for (int i = 1; i < argc; ++i) {
    const std::string_view word = argv[i];
    if (word == "--xlsx" || word.starts_with("--xlsx=")) return true;
    if (word.find("postgresql://") != std::string_view::npos ||
        word.find("postgres://") != std::string_view::npos) {
      return true;
    }
  }
  return false;
}

std::string full_program(std::string& tried) {
  if (const char* env = std::getenv("ACCELCAL_FULL_PROGRAM"); env != nullptr && *env != '\0') {
    if (::access(env, X_OK) == 0) return env;
    tried = env;
    return "";
  }
  return file::beside_program({"accelcal-full", std::string("../") + ACCELCAL_INSTALL_LIBEXECDIR +
                                                    "/accelcal/accelcal-full"},
                              file::Installed::program, &tried);
}

int run_full_program(char** argv) {
  // Set by the exec below: a second dispatch means ACCELCAL_FULL_PROGRAM names a program
  // without the back ends (this one, say), which would run itself for ever.
  if (std::getenv(kDispatched) != nullptr) {
    std::cerr << "accelcal: error: " << std::getenv(kDispatched)
              << " was run as accelcal-full but has no back ends (is ACCELCAL_FULL_PROGRAM "
                 "the accelcal program itself?)\n";
    return 2;
  }
  std::string tried;
  const std::string program = full_program(tried);
  if (program.empty()) {
    std::cerr << "accelcal: error: this command needs accelcal-full (the program with the "
                 "PostgreSQL, DCC, web and workbook back ends), which is not installed: looked "
                 "at "
              << tried << " (set ACCELCAL_FULL_PROGRAM to the file to use another place)\n";
    return 2;
  }
  ::setenv(kDispatched, program.c_str(), 1);
  ::execv(program.c_str(), argv);
  std::cerr << "accelcal: error: cannot run " << program << ": " << std::strerror(errno) << '\n';
  return 2;
}

}  // namespace accelcal::cli
