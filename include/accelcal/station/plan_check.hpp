// What the station will do against what the plan's uncertainty budget assumed, said before the
// first reading: the budget is computed for one DMM range (the plan's [dmm] range, whose
// accuracy it takes from the catalogue) and, when the plan states it, one integration time.
#pragma once

#include <string>
#include <vector>

#include "accelcal/station/station_file.hpp"

namespace accelcal::station {

/// One sentence per departure of the station's DMM settings ([dmm] range_V, nplc) from the
/// plan's [dmm] range and nplc, naming both files, both values and what would make them agree;
/// empty when they agree, or when the plan has no [dmm] table or budgets another function than
/// DC volts. Throws accelcal::Error naming the plan's line when its range is not a voltage.
std::vector<std::string> dmm_departures(const StationFile& station, const std::string& plan_text,
                                        const std::string& plan_file);

}  // namespace accelcal::station
