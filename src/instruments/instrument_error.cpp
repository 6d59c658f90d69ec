#include "accelcal/instruments/instrument_error.hpp"

namespace accelcal::instruments {

const char* to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::timeout:
      return "timeout";
    case FaultKind::disconnected:
      return "disconnected";
    case FaultKind::garbled:
      return "garbled reply";
    case FaultKind::out_of_range:
      return "out of range";
    case FaultKind::instrument:
      return "instrument error";
  }
  return "fault";
}

bool is_transient(FaultKind kind) {
  return kind == FaultKind::timeout || kind == FaultKind::disconnected ||
         kind == FaultKind::garbled;
}

InstrumentError::InstrumentError(FaultKind kind, const std::string& instrument,
                                 const std::string& message)
    : Error(instrument + ": " + to_string(kind) + ": " + message),
      kind_(kind),
      instrument_(instrument) {}

}  // namespace accelcal::instruments
