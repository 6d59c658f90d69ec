// A stored run as tumble data, so that `fit`, `budget` and `run` analyse database runs with the
// same code as CSV files.
#pragma once

#include <string>

#include "accelcal/io/tumble_data.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::cli {

/// The readings of run `run_id`, averaged per (run number, angle, direction, mounting) as the
/// long-form reader does; outputs in V. Throws accelcal::Error for an unknown run or one without
/// readings.
io::TumbleData tumble_data_of_run(const store::Store& db, long run_id);

/// The long-form CSV of a run's readings, one row per sample (docs/formats.md).
std::string run_csv(const store::Store& db, long run_id);

}  // namespace accelcal::cli
