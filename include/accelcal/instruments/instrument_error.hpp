// Faults of instruments and their links, told apart so that a sequencer can retry what may pass
// (a timeout, a dropped connection, a garbled reply) and stop on what will not.
#pragma once

#include <string>

#include "accelcal/core/error.hpp"

namespace accelcal::instruments {

enum class FaultKind {
  timeout,       ///< no (complete) reply within the time allowed
  disconnected,  ///< the link closed or could not be opened
  garbled,       ///< a reply that does not parse as what was asked for
  out_of_range,  ///< an overload or a value outside the instrument's range
  instrument,    ///< the instrument reported an error (SCPI error queue, vendor error reply)
};

const char* to_string(FaultKind kind);

/// Whether retrying the same operation may succeed (timeouts, links, garbled replies).
bool is_transient(FaultKind kind);

class InstrumentError : public Error {
 public:
  InstrumentError(FaultKind kind, const std::string& instrument, const std::string& message);
  FaultKind kind() const noexcept { return kind_; }
  const std::string& instrument() const noexcept { return instrument_; }

 private:
  FaultKind kind_;
  std::string instrument_;
};

}  // namespace accelcal::instruments
