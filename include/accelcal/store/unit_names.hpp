// Units whose stored names differ only by case, width or white space (text::name_key): one
// unit entered twice, which would split its history, or two units a reader would confuse.
#pragma once

#include <string>
#include <vector>

#include "accelcal/store/store.hpp"

namespace accelcal::store {

/// One spelling of a unit's name and the runs stored under it.
struct UnitSpelling {
  std::string unit;
  std::vector<long> runs;
};

/// Spellings that share one text::name_key, two or more of them.
struct LookalikeUnits {
  std::vector<UnitSpelling> spellings;
};

/// The groups of lookalike unit names among `runs`, in the order of their first run.
std::vector<LookalikeUnits> lookalike_units(const std::vector<RunRecord>& runs);

/// The other spellings of `unit` in `groups`, or none.
std::vector<std::string> other_spellings(const std::vector<LookalikeUnits>& groups,
                                         const std::string& unit);

/// "'SN-001' (runs 1, 2) and 'sn-001' (run 5)".
std::string describe(const LookalikeUnits& group);

}  // namespace accelcal::store
