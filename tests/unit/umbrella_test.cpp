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

// JSON only in *_json.hpp headers (issue 46): a program that uses the typed results alone does
// not compile nlohmann/json. Two lists, so that a header that breaks the rule is named.
TEST(Umbrella, JsonOnlyInJsonHeaders) {
  const std::filesystem::path include = std::filesystem::path(ACCELCAL_SOURCE_DIR) / "include";
  int json_headers = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(include / "accelcal")) {
    const std::string file = e.path().filename().string();
    if (e.path().extension() != ".hpp" || file == "accelcal.hpp") continue;
    const bool json_header = file.size() > 9 && file.ends_with("_json.hpp");
    json_headers += json_header;
    if (json_header) continue;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string name = std::filesystem::relative(e.path(), include).generic_string();
    EXPECT_EQ(text.str().find("nlohmann"), std::string::npos) << name << " names nlohmann/json";
    EXPECT_EQ(text.str().find("_json.hpp\""), std::string::npos)
        << name << " includes a JSON header";
  }
  EXPECT_GE(json_headers, 19);
}

}  // namespace
}  // namespace accelcal
