// Every thread a Server starts before run_until_signalled has SIGTERM and SIGINT blocked: the
// connection watch's thread had them open, so that a signal the kernel gave it ended `serve` by
// its default action (CliServe.StopsOnASignalSentAsSoonAsItServes and the docs test, failing
// now and then under load; 2026-12-25, sanitizer suite).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "accelcal/serve/server.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal {
namespace {

// The blocked-signal mask of thread `tid` of this process (/proc, SigBlk in hexadecimal).
std::uint64_t blocked_of(const std::string& tid) {
  std::ifstream in("/proc/self/task/" + tid + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("SigBlk:", 0) == 0) return std::stoull(line.substr(7), nullptr, 16);
  }
  ADD_FAILURE() << "no SigBlk for thread " << tid;
  return 0;
}

TEST(ServeSignals, TheServersThreadsLeaveTheStopSignalsToTheProgram) {
  const std::string db = (std::filesystem::temp_directory_path() / "serve-signals.db").string();
  std::filesystem::remove(db);
  { store::Store s(db); }
  serve::ServeOptions o;
  o.database = db;
  o.port = 0;
  serve::Server server(o);
  const std::string self = std::to_string(::gettid());
  int others = 0;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/task")) {
    const std::string tid = e.path().filename().string();
    if (tid == self) continue;
    ++others;
    const std::uint64_t mask = blocked_of(tid);
    EXPECT_TRUE(mask & (std::uint64_t{1} << (SIGTERM - 1))) << "thread " << tid;
    EXPECT_TRUE(mask & (std::uint64_t{1} << (SIGINT - 1))) << "thread " << tid;
  }
  EXPECT_GE(others, 1);  // the connection watch's, at least
}

}  // namespace
}  // namespace accelcal
