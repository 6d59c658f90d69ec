// Where the program finds its instrument catalogue (commands.hpp).
#include <cstdlib>
#include <filesystem>
#include <string>

#include "commands.hpp"

namespace accelcal::cli {

std::string catalogue_directory(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* env = std::getenv("ACCELCAL_CATALOGUE")) return env;
  // Beside the program (a build tree), else where it is installed (bin/../share/accelcal, or
  // libexec/accelcal/../../share/accelcal for accelcal-full).
  std::error_code ec;
  const auto program = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (const auto& candidate :
         {program.parent_path() / "catalogue",
          program.parent_path().parent_path() / "share" / "accelcal" / "catalogue",
          program.parent_path().parent_path().parent_path() / "share" / "accelcal" / "catalogue"}) {
      if (std::filesystem::is_directory(candidate, ec)) return candidate.string();
    }
  }
  return "catalogue";  // the working directory's, as a last resort (named in any error)
}

}  // namespace accelcal::cli
