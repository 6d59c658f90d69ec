// A run on the station from start to stop: the run opened (a new record with the plan's text, or
// a stored run resumed), the station leased, its instruments connected and identified, and the
// sequence driven with every reading committed as it is taken. `accelcal run` and any other
// front end (a live view) share it.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/calibration/sequence.hpp"
#include "accelcal/station/sequencer.hpp"
#include "accelcal/station/station_file.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::station {

struct CampaignOptions {
  std::string plan_path;       ///< a new run: its plan file
  std::optional<long> resume;  ///< or the stored run to continue
  /// The station file; on a resume empty means the one the run started with.
  std::string station_path;
  /// A resume on another station file than the run's (an address that changed) is refused
  /// unless this is set; it is then an event of the run.
  bool station_changed = false;
};

/// What a resume on another station file was refused for (the front end says how to allow it).
class StationChangedError : public Error {
 public:
  using Error::Error;
};

struct Campaign {
  store::RunRecord run;            ///< its id is the run's in the database
  calibration::Sequence sequence;  ///< always the plan the run started with
  StationFile station;
  bool resumed = false;
  /// Where the station departs from what the plan's budget assumed (plan_check.hpp), found
  /// before anything is sent to an instrument; each is also an event of the run.
  std::vector<std::string> warnings;
};

/// Opens the run and leases it and its station to this process (one process per run, one run
/// per station). Throws accelcal::Error naming the database or file for a run that is not
/// there, one that is complete, a plan or station file that does not read, and
/// StationChangedError as above.
Campaign open_campaign(store::Store& db, const CampaignOptions& request);

/// Connects the station's instruments (the faults each link rides through and the DMM's
/// identity are events of the run) and runs the sequence with `hooks` (whose heartbeat, when
/// empty, renews this Store's leases).
RunResult drive_campaign(store::Store& db, const Campaign& c, SequencerHooks hooks);

/// drive_campaign, with a link that could not be opened at all (nothing was measured this
/// time) or the database lost before the sequencer's own handling (a server that went away)
/// stopping the run as interrupted and resumable, like any lasting fault: the fault is recorded
/// where the database still answers. Bad input is not a fault of the run and is thrown.
RunResult drive_campaign_to_stop(store::Store& db, const Campaign& c, SequencerHooks hooks);

}  // namespace accelcal::station
