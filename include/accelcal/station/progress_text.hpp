// A campaign's progress as text: the lines `accelcal run` shows on a terminal's bar and writes
// to a log while the station measures.
#pragma once

#include <ostream>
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

/// How a campaign's progress is shown: a bar redrawn in place (a terminal), one line per step
/// and per minute of a soak (a log), or not at all.
enum class ProgressStyle { bar, lines, none };

/// Sets the hooks' progress and soak to write step_text and soak_text to `out` in `style`: a
/// bar at most five times a second during a soak; lines of the station's clock's minutes, each
/// flushed, so that a log shows them while the campaign runs.
void show_progress(SequencerHooks& hooks, ProgressStyle style, std::ostream& out);

}  // namespace accelcal::station
