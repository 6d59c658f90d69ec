// Stored runs as `accelcal db list|show --json` and the report's identification write them
// (docs/json.md).
#pragma once

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/campaign/stored_run.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::campaign {

using analysis::Json;

/// A run's record as `accelcal db list --json` gives it (docs/json.md).
Json run_record_json(const store::Store& db, const store::RunRecord& r);
/// Every run's record, each with the units whose names differ from its own only by case,
/// width or white space (`possible_duplicate_of`): `accelcal db list --json`.
Json run_list_json(const store::Store& db);
/// The record with its events and stored results, as `accelcal db show --json` gives it.
Json stored_run_json(const store::Store& db, const store::RunRecord& r);
/// The report's identification of a stored run: station, plan, status, times, the instruments
/// as they answered *IDN?, and the faults the run rode through (counted from its events).
Json stored_identification(const store::Store& db, const store::RunRecord& run);

}  // namespace accelcal::campaign
