// What an operator watching the station sees of the run database, as JSON (docs/serve.md): the
// runs with their progress, and one run as it goes (its current step, the time it has taken and
// will take, the chamber's soak, its last readings, its events and faults, and the fit of its
// complete tumbles, preliminary until the run is complete). Read only; the web view of
// `accelcal serve` and any LIMS read the same documents.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/core/utc.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::live {

using Json = nlohmann::ordered_json;

/// GET /api/runs: each run's id, unit, status, reason, station, plan file, readings,
/// planned_readings, started_utc and ended_utc, in the order of their ids.
Json run_list_json(const store::Store& db);

struct RunViewOptions {
  std::size_t last_readings = 80;   ///< how many of the latest samples the view carries
  std::optional<utc::Instant> now;  ///< the time elapsed and ETA count to; empty: the clock's
};

/// GET /api/runs/N without its results: the run's record and progress (steps done and planned,
/// the step now being measured, elapsed_s and eta_s), the chamber's last state during a soak, the
/// last readings, the events and the instruments. Empty for an unknown run.
std::optional<Json> run_state_json(const store::Store& db, long run_id,
                                   const calibration::Catalogue& catalogue,
                                   const RunViewOptions& options = {});

/// The results of run `record`: its fit (campaign::stored_fit) when complete, else the
/// preliminary fit of its complete tumbles; {"error": why} when there is nothing to fit yet or
/// the run cannot be fitted (never throws for a run's content).
Json run_results_json(const store::Store& db, const store::RunRecord& record,
                      const calibration::Catalogue& catalogue);

}  // namespace accelcal::live
