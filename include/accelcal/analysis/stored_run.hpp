// A stored run as tumble data with the plan it was measured under, so that every command
// analyses a database run as it analyses a CSV file and its plan.
#pragma once

#include <optional>
#include <string>

#include "accelcal/calibration/plan.hpp"

#include "accelcal/io/tumble_data.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::analysis {

/// The readings of run `run_id`, averaged per (run number, angle, direction, mounting) as the
/// long-form reader does; outputs in V. Throws accelcal::Error for an unknown run or one without
/// readings.
io::TumbleData tumble_data_of_run(const store::Store& db, long run_id);

/// A stored run, its readings as tumble data, and its plan: the one stored with it, or
/// `override_plan` when given (read from that file; plan_overridden then says so).
struct StoredRun {
  store::RunRecord record;
  io::TumbleData data;
  std::optional<calibration::Plan> plan;  ///< absent for an imported run without its plan
  bool plan_overridden = false;
};

/// Throws accelcal::Error for an unknown run, one without readings, or a stored plan that no
/// longer reads (naming the run and the plan's field).
StoredRun load_stored_run(const store::Store& db, long run_id,
                          const calibration::Catalogue& catalogue,
                          const std::string& override_plan = "");

/// The plan of a stored run, or an error saying the run has none and how to give it.
const calibration::Plan& plan_of(const StoredRun& run, const std::string& db_path);

/// The long-form CSV of a run's readings, one row per sample (docs/formats.md).
std::string run_csv(const store::Store& db, long run_id);

}  // namespace accelcal::analysis
