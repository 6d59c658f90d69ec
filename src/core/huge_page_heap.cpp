#include "accelcal/core/huge_page_heap.hpp"

#include <cstdlib>
#include <cstring>
#include <string_view>

#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

namespace accelcal {

#if defined(__linux__) && defined(__GLIBC__)
namespace {

bool heap_grows_with_input(int argc, char** argv, const std::vector<std::string_view>& commands) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] == '-') continue;  // an option before the command
    for (std::string_view c : commands) {
      if (c == argv[i]) return true;
    }
    return false;
  }
  return false;
}

}  // namespace
#endif

void use_huge_page_heap(int argc, char** argv, const std::vector<std::string_view>& commands) {
#if defined(__linux__) && defined(__GLIBC__)
  if (!heap_grows_with_input(argc, argv, commands)) return;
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
  (void)commands;
#endif
}

}  // namespace accelcal
