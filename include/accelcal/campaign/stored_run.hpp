// A stored run as tumble data with the plan it was measured under, so that every command
// analyses a database run as it analyses a CSV file and its plan.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/calibration/plan.hpp"
#include "accelcal/io/csv.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::campaign {

/// The record of run `run_id`; throws accelcal::Error naming the database when it has no such
/// run.
store::RunRecord existing_run(const store::Store& db, long run_id);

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
  /// Where the plan's own [gravity] is used over the station's [site] gravity, the note saying so.
  std::string gravity_note;
};

/// Throws accelcal::Error for an unknown run, one without readings, or a stored plan that no
/// longer reads (naming the run and the plan's field).
StoredRun load_stored_run(const store::Store& db, long run_id,
                          const calibration::Catalogue& catalogue,
                          const std::string& override_plan = "");

/// The tumbles of a run still being measured (or interrupted) that are complete: each unit's
/// runs with as many positions as its fullest run, the others left out and named in `left_out`
/// ("unit 001 run 4: 2 of 4 positions"). Throws accelcal::Error when no tumble is complete.
struct CompleteTumbles {
  io::TumbleData data;
  std::vector<std::string> left_out;
};
CompleteTumbles complete_tumbles(const io::TumbleData& data);

/// The plan of a stored run, or an error saying the run has none and how to give it.
const calibration::Plan& plan_of(const StoredRun& run, const std::string& db_path);

/// A long-form CSV (its text, already UTF-8, checked by the tumble reader) as one database run per
/// unit of the file, its runs the run's repeats, marked complete: the readings as they were, one
/// row per sample, with their temperature when the file has one. `sha256` identifies the file;
/// `dialect` is the one the file was checked with (its separator and decimal comma). A reading's
/// time is its `time_utc` cell (ISO 8601 with Z or an offset, or a date), else `date_utc`
/// (utc::format) when given, else the time of the import; a cell that is not such a time is an
/// error at its row and column.
std::vector<store::ImportedRun> imported_runs(const std::string& file, const std::string& text,
                                              const std::string& sha256,
                                              const io::CsvDialect& dialect = {},
                                              const std::string& date_utc = "");

/// The plan the imported readings were measured under (`plan_text`, read from `plan_file`),
/// checked against `catalogue` and stored with each run, so that they have their uncertainty
/// like measured runs. Throws accelcal::Error naming the plan's file, line and key.
void attach_plan(std::vector<store::ImportedRun>& runs, const std::string& plan_file,
                 const std::string& plan_text, const calibration::Catalogue& catalogue);

/// A long-form CSV file to import as runs (`accelcal db import`, or any front end).
struct ImportOptions {
  std::string file;
  io::CsvDialect dialect;  ///< how the file is written, its encoding too
  std::string date_utc;    ///< the readings' date where the file has no time_utc (utc::format)
  std::string plan;        ///< the plan file the readings were measured under; empty: none
};

/// A file read for import, checked whole before any database is opened: its bytes read once
/// (their SHA-256 identifies the file, their text is parsed), the runs as imported_runs makes
/// them with the plan attached, and the reader's notes.
struct CheckedImport {
  std::string file;
  std::string sha256;
  std::vector<store::ImportedRun> runs;
  std::vector<std::string> notes;
};
/// Throws accelcal::Error at the file's line and column for what the reader refuses, and for a
/// file that is not the long form with voltage outputs; as attach_plan for its plan.
CheckedImport check_import(const ImportOptions& request, const calibration::Catalogue& catalogue);

/// Stores the checked runs, returning their ids. A file whose content was imported before is
/// refused, naming that run, unless `again`; nothing is stored then.
std::vector<long> store_import(store::Store& db, const CheckedImport& checked, bool again);

/// The long-form CSV of a run's readings, one row per sample (docs/formats.md).
std::string run_csv(const store::Store& db, long run_id);

}  // namespace accelcal::campaign
