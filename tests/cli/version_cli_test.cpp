// One version, everywhere a result goes (issue 24): --version with the commit, the JSON of
// fit, uncertainty, report and design, and every stored run.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

// The version the program says it is: "0.1.0" or "0.1.0 (commit 0123456789ab)".
std::string program_version() {
  const auto r = run_accelcal({"--version"});
  EXPECT_EQ(r.status, 0);
  const std::string line = r.out.substr(0, r.out.find('\n'));
  EXPECT_TRUE(
      std::regex_match(line, std::regex(R"(accelcal \d+\.\d+\.\d+( \(commit [0-9a-f]{12}\+?\))?)")))
      << line;
  return line.substr(std::string("accelcal ").size());
}

TEST(CliVersion, EveryDocumentAndRunCarriesIt) {
  const std::string version = program_version();
  // The version set once in CMakeLists.txt.
  const std::string cmake = read_file(source_path("CMakeLists.txt"));
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(cmake, m, std::regex(R"(project\(accelcal VERSION (\d+\.\d+\.\d+))")));
  EXPECT_EQ(version.substr(0, m[1].length()), m[1].str());
  const std::string table = source_path("examples/yu-xiong-2018/table1.csv");
  const std::string plan = source_path("examples/yu-xiong-2018/plan.toml");
  const std::vector<std::vector<std::string>> commands{
      {"fit", table, "--resistance-ohm", "500", "--json"},
      {"uncertainty", source_path("examples/uncertainty/gum-h1-end-gauge.toml"), "--json"},
      {"report", "--data", table, "--plan", plan, "--html", temp_path("version-report.html"),
       "--force", "--json"},
      {"budget", plan, "--json"},
      {"design", source_path("examples/design/k3-kip.toml"), "--json"}};
  for (const auto& c : commands) {
    const auto r = run_accelcal(c);
    ASSERT_EQ(r.status, 0) << c[0] << ": " << r.err;
    EXPECT_EQ(json_of(r)["accelcal_version"], version) << c[0];
  }
  // A run stored by this program says so.
  const std::string db = temp_path("version.db");
  std::filesystem::remove(db);
  ASSERT_EQ(run_accelcal({"db", "import", source_path("examples/long-form/sn1042.csv"), "--db", db})
                .status,
            0);
  const auto list = json_of(run_accelcal({"db", "list", "--db", db, "--json"}));
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0]["accelcal_version"], version);
}

}  // namespace
}  // namespace accelcal::testing
