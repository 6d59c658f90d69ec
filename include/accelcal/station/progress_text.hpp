// A campaign's progress as text: the lines `accelcal run` shows on a terminal's bar and writes
// to a log while the station measures.
#pragma once

#include <string>

#include "accelcal/station/sequencer.hpp"

namespace accelcal::station {

/// Seconds as H:MM:SS, rounded to the second: 3725.4 -> "1:02:05".
std::string clock_text(double seconds);

/// "step 12/96  run 2  90 deg  elapsed 0:03:10  ETA 0:22:40".
std::string step_text(const Progress& p);

/// "soaking at 60 °C: chamber 59.87 °C (-0.13 °C), 0:05:00 of 0:30:00 held, 0:25:00 left", or
/// the time still to hold once within the tolerance.
std::string soak_text(const SoakProgress& s);

}  // namespace accelcal::station
