#include "huge_page_heap.hpp"

#include <array>
#include <cstdlib>
#include <cstring>
#include <string_view>

#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

namespace accelcal::cli {

namespace {

// The commands whose ordinary heap grows with their input: tables of readings, runs from the
// database, the documents made of them. The others (allan, uncertainty, budget, run, ...) keep
// their large arrays in accelcal::HugeArray or never grow large, and would pay the second
// start-up for nothing.
bool heap_grows_with_input(int argc, char** argv) {
  constexpr std::array<std::string_view, 6> kCommands = {"fit",    "curvefit", "tempco",
                                                         "report", "history",  "db"};
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] == '-') continue;  // an option before the command
    for (std::string_view c : kCommands) {
      if (c == argv[i]) return true;
    }
    return false;
  }
  return false;
}

}  // namespace

void use_huge_page_heap(int argc, char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (!heap_grows_with_input(argc, argv)) return;
  if (std::getenv("GLIBC_TUNABLES") != nullptr) return;
  if (const char* off = std::getenv("ACCELCAL_MALLOC_HUGE_PAGES");
      off != nullptr && std::strcmp(off, "0") == 0)
    return;
  // The tunable itself marks the second run: it is set there, so this returns.
  if (::setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 0) != 0) return;
  ::execv("/proc/self/exe", argv);
  ::unsetenv("GLIBC_TUNABLES");  // exec failed: run on without it
#else
  (void)argc;
  (void)argv;
#endif
}

}  // namespace accelcal::cli
