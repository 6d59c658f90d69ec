// Asks glibc's malloc for transparent huge pages by re-executing the program once with the
// tunable glibc.malloc.hugetlb=1 (docs/decisions/0006-malloc-huge-pages.md): on the virtual
// machines accelcal runs on, the first touch of each small page costs more than the work done
// with it (a 240 000-row fit spends half its time in page faults).
#pragma once

#include <string_view>
#include <vector>

namespace accelcal {

/// Re-executes argv with the tunable set when its command (its first word that is not an
/// option) is one of `commands`, those whose heap grows with their input, unless GLIBC_TUNABLES
/// is already set (the user's choice is kept) or ACCELCAL_MALLOC_HUGE_PAGES=0. Returns only if
/// it does not re-execute or the exec fails, in which case the program simply runs on as it
/// is. Does nothing where the C library is not glibc on Linux.
void use_huge_page_heap(int argc, char** argv, const std::vector<std::string_view>& commands);

}  // namespace accelcal
