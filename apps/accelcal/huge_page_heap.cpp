#include "huge_page_heap.hpp"

#include <cstdlib>
#include <cstring>

#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

namespace accelcal::cli {

void use_huge_page_heap(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (std::getenv("GLIBC_TUNABLES") != nullptr) return;
  if (const char* off = std::getenv("ACCELCAL_MALLOC_HUGE_PAGES");
      off != nullptr && std::strcmp(off, "0") == 0)
    return;
  // The tunable itself marks the second run: it is set there, so this returns.
  if (::setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 0) != 0) return;
  ::execv("/proc/self/exe", argv);
  ::unsetenv("GLIBC_TUNABLES");  // exec failed: run on without it
#else
  (void)argv;
#endif
}

}  // namespace accelcal::cli
