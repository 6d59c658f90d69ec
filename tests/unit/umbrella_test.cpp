// The public face (issue 46): one header includes every public header, and accelcal::accelcal
// links every module. This file includes the umbrella alone, so that it compiles is the first
// check; the test checks that no public header is missing from it.
#include "accelcal/accelcal.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace accelcal {
namespace {

TEST(Umbrella, IncludesEveryPublicHeader) {
  const std::filesystem::path include = std::filesystem::path(ACCELCAL_SOURCE_DIR) / "include";
  std::ifstream in(include / "accelcal" / "accelcal.hpp");
  std::stringstream umbrella;
  umbrella << in.rdbuf();
  int headers = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(include / "accelcal")) {
    if (e.path().extension() != ".hpp" || e.path().filename() == "accelcal.hpp") continue;
    ++headers;
    const std::string name = std::filesystem::relative(e.path(), include).generic_string();
    EXPECT_NE(umbrella.str().find("#include \"" + name + "\""), std::string::npos)
        << name << " is not in include/accelcal/accelcal.hpp";
  }
  EXPECT_GT(headers, 90);
  // A name from the lowest and one from the highest layer, through the one header.
  EXPECT_EQ(model::info(model::Coefficient::k1).symbol, std::string_view("K1"));
  EXPECT_FALSE(version_line().empty());
}

}  // namespace
}  // namespace accelcal
