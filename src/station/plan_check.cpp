#include "accelcal/station/plan_check.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/units/unit.hpp"
#include "toml_reader.hpp"

namespace accelcal::station {

namespace {

bool same(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

}  // namespace

std::vector<std::string> dmm_departures(const StationFile& station, const std::string& plan_text,
                                        const std::string& plan_file) {
  detail::TomlReader rd(plan_file);
  const toml::table root = rd.parse(plan_text);
  const toml::node* n = root.get("dmm");
  if (n == nullptr || !n->is_table()) return {};
  const toml::table& dmm = *n->as_table();
  if (dmm.contains("function") && rd.string(dmm, "function", "dmm") != "dcv") return {};
  std::vector<std::string> out;
  if (dmm.contains("range")) {
    const std::string range = rd.string(dmm, "range", "dmm");
    double plan_V = 0.0;
    try {
      plan_V = units::value_in(range, "V", "[dmm] range");
    } catch (const Error& e) {
      rd.fail(*dmm.get("range"), "dmm.range", e.message());
    }
    if (!same(plan_V, station.dmm.range_V)) {
      out.push_back(fmt::format(
          "the station's DMM measures on its {:g} V range ({} [dmm] range_V) where the plan's "
          "budget is for the {} range ({} [dmm] range): the uncertainty the plan evaluates is "
          "not these readings'; set range_V = {:g} in the station file, or budget the range "
          "used in the plan",
          station.dmm.range_V, station.file, range, plan_file, plan_V));
    }
  }
  if (dmm.contains("nplc")) {
    const double plan_nplc = rd.positive(dmm, "nplc", "dmm");
    if (!same(plan_nplc, station.dmm.nplc)) {
      out.push_back(fmt::format(
          "the station's DMM integrates over {:g} power-line cycles ({} [dmm] nplc) where the "
          "plan's budget assumes {:g} ({} [dmm] nplc): set nplc = {:g} in the station file, or "
          "state in the plan the NPLC used",
          station.dmm.nplc, station.file, plan_nplc, plan_file, plan_nplc));
    }
  }
  return out;
}

}  // namespace accelcal::station
