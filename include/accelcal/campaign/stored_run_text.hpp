// Stored runs as text for a terminal: what `accelcal db list` and `db show` print (their JSON:
// accelcal/campaign/stored_run_json.hpp).
#pragma once

#include <ostream>

#include "accelcal/store/store.hpp"

namespace accelcal::campaign {

/// One line a run (id, unit, status, readings taken of those planned, start, reason), then the
/// units whose names differ only by case, width or white space.
void print_run_list(std::ostream& out, const store::Store& db);

/// A run's record and its events, one a line.
void print_stored_run(std::ostream& out, const store::Store& db, const store::RunRecord& run);

}  // namespace accelcal::campaign
