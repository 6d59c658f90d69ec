// The program is option parsing and calls (issue 46, step 5): the library renders and computes,
// so that every other front end shows the same numbers. A command file that grows past 150
// lines, or reaches into more than five of the library's modules, is doing the library's work.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

namespace accelcal {
namespace {

TEST(AppsLayout, CommandFilesAreSmallAndReachFewModules) {
  const std::filesystem::path apps =
      std::filesystem::path(ACCELCAL_SOURCE_DIR) / "apps" / "accelcal";
  const std::regex module_include(R"(^#include "accelcal/([a-z_]+)/)");
  int commands = 0;
  for (const auto& e : std::filesystem::directory_iterator(apps)) {
    const std::string name = e.path().filename().string();
    if (!name.starts_with("cmd_") || e.path().extension() != ".cpp") continue;
    ++commands;
    std::ifstream in(e.path());
    int lines = 0;
    std::set<std::string> modules;
    for (std::string line; std::getline(in, line); ++lines) {
      std::smatch m;
      if (std::regex_search(line, m, module_include)) modules.insert(m[1]);
    }
    EXPECT_LE(lines, 150) << "apps/accelcal/" << name << " has " << lines << " lines";
    EXPECT_LE(modules.size(), 5u) << "apps/accelcal/" << name << " includes headers of "
                                  << modules.size() << " modules";
  }
  EXPECT_GE(commands, 16);  // one file or more per command
}

}  // namespace
}  // namespace accelcal
