// The bad-input corpus (tests/cli/bad/cases.tsv): every file with the exit status and message it
// must produce. None may crash, and every rejection names the file it is about.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "scratch.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;

struct Case {
  int status = 0;
  std::string file;
  std::string message;
  std::vector<std::string> args;
  int line = 0;
};

std::vector<Case> read_cases() {
  std::ifstream in(source_path("tests/cli/bad/cases.tsv"));
  std::vector<Case> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cols;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, '\t');) cols.push_back(c);
    EXPECT_EQ(cols.size(), 4u) << "cases.tsv line " << n;
    if (cols.size() != 4) continue;
    Case c{std::stoi(cols[0]), cols[1], cols[2], {}, n};
    std::stringstream words(cols[3]);
    for (std::string w; words >> w;) {
      if (w == "{}") {
        w = source_path("tests/cli/bad/" + c.file);
      } else if (w.rfind("{scratch}", 0) == 0) {
        w = scratch_dir().string() + w.substr(9);
      } else if (w.rfind("examples/", 0) == 0) {
        w = source_path(w);
      }
      c.args.push_back(w);
    }
    out.push_back(c);
  }
  return out;
}

TEST(BadInputCorpus, EveryCaseGivesItsStatusAndMessage) {
  const auto cases = read_cases();
  std::cout << "[ corpus ] " << cases.size() << " cases\n";
  EXPECT_GE(cases.size(), 40u);
  for (const auto& c : cases) {
    SCOPED_TRACE("cases.tsv line " + std::to_string(c.line) + ": " + c.file);
    const auto r = run_accelcal(c.args);
    EXPECT_EQ(r.status, c.status) << r.err;
    const std::string first =
        (c.status == 0 ? r.out : r.err).substr(0, (c.status == 0 ? r.out : r.err).find('\n'));
    EXPECT_THAT(first, HasSubstr(c.message));
    if (c.status == 2) {
      const std::string name = c.file.substr(c.file.rfind('/') + 1);
      EXPECT_THAT(first, HasSubstr(name)) << "the message does not name the file";
      EXPECT_EQ(first.rfind("accelcal: error: ", 0), 0u);
    }
  }
}

// A 1 GiB "line" (a sparse file of zero bytes, no line end) is refused after its first MiB:
// the program neither reads it whole nor holds it.
TEST(BadInputCorpus, GigabyteLineWithoutExhaustingMemory) {
  const std::string path = scratch_path("gigabyte-line.csv");
  const int fd = ::open(path.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::ftruncate(fd, off_t{1} << 30), 0);
  ::close(fd);
  const auto r = run_accelcal({"fit", path, "--resistance-ohm", "500"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("gigabyte-line.csv:1: line is longer than 1 MiB"));
  rusage usage{};
  ::getrusage(RUSAGE_CHILDREN, &usage);
  EXPECT_LT(usage.ru_maxrss, 200 * 1024) << "KiB of the largest child";
}

}  // namespace
}  // namespace accelcal::testing
