// The Allan analysis of a static record (read from CSV or raw float64): its deviations at the
// chosen taus and its noise terms, as `accelcal allan` and the report's Allan section show them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/stats/allan.hpp"

namespace accelcal::analysis {

struct AllanFileOptions {
  std::string file;
  double rate_hz = 0.0;
  std::string column;  ///< CSV column; empty: the first that is not time (t, time, time_s, ...)
  std::string kind = "oadev";
  std::string taus = "octave";
  std::string format = "auto";
  std::optional<int> noise_alpha;
  std::string unit;  ///< the record's unit, for the noise terms (empty: "(record unit)")
};

struct AllanFileResult {
  std::size_t samples = 0;
  std::vector<stats::AllanPoint> points;
  std::vector<stats::NoiseTerm> terms;  ///< from the overlapping ADEV
  std::string column;                   ///< the CSV column read; empty for a raw record
  std::vector<std::string> notes;       ///< e.g. the time column found and what was read instead
};

/// Throws accelcal::Error naming the file for a record that cannot be read or analysed.
AllanFileResult analyse_allan(const AllanFileOptions& r);

}  // namespace accelcal::analysis
