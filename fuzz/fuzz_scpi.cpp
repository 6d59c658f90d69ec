// libFuzzer target: every SCPI reply parser on arbitrary replies.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "accelcal/instruments/instrument_error.hpp"
#include "accelcal/instruments/scpi.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view reply(reinterpret_cast<const char*>(data), size);
  namespace in = accelcal::instruments;
  try {
    (void)in::parse_scpi_readings(reply, "fuzz");
  } catch (const in::InstrumentError&) {
  }
  try {
    (void)in::parse_scpi_error(reply, "fuzz");
  } catch (const in::InstrumentError&) {
  }
  try {
    (void)in::parse_identification(reply, "fuzz");
  } catch (const in::InstrumentError&) {
  }
  return 0;
}
