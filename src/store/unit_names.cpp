#include "accelcal/store/unit_names.hpp"

#include <algorithm>
#include <map>

#include "accelcal/core/text.hpp"

namespace accelcal::store {

std::vector<LookalikeUnits> lookalike_units(const std::vector<RunRecord>& runs) {
  std::vector<LookalikeUnits> groups;
  std::map<std::string, std::size_t> group_of_key;
  for (const auto& r : runs) {
    const std::string key = text::name_key(r.unit);
    if (key.empty()) continue;
    auto [it, added] = group_of_key.try_emplace(key, groups.size());
    if (added) groups.emplace_back();
    std::vector<UnitSpelling>& spellings = groups[it->second].spellings;
    auto same = std::find_if(spellings.begin(), spellings.end(),
                             [&](const UnitSpelling& s) { return s.unit == r.unit; });
    if (same == spellings.end()) {
      spellings.push_back({r.unit, {}});
      same = spellings.end() - 1;
    }
    same->runs.push_back(r.id);
  }
  std::erase_if(groups, [](const LookalikeUnits& g) { return g.spellings.size() < 2; });
  return groups;
}

std::vector<std::string> other_spellings(const std::vector<LookalikeUnits>& groups,
                                         const std::string& unit) {
  std::vector<std::string> out;
  for (const auto& g : groups) {
    const auto& s = g.spellings;
    if (std::none_of(s.begin(), s.end(), [&](const UnitSpelling& u) { return u.unit == unit; }))
      continue;
    for (const auto& u : s) {
      if (u.unit != unit) out.push_back(u.unit);
    }
  }
  return out;
}

std::string describe(const LookalikeUnits& group) {
  std::string out;
  for (std::size_t i = 0; i < group.spellings.size(); ++i) {
    const UnitSpelling& s = group.spellings[i];
    if (i > 0) out += i + 1 == group.spellings.size() ? " and " : ", ";
    out += "'" + text::printable(s.unit) + "' (run" + (s.runs.size() > 1 ? "s " : " ");
    for (std::size_t k = 0; k < s.runs.size(); ++k) {
      out += (k > 0 ? ", " : "") + std::to_string(s.runs[k]);
    }
    out += ")";
  }
  return out;
}

}  // namespace accelcal::store
