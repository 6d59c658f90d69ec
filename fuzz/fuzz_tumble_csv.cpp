// libFuzzer target: the tumble-data reader (long and wide form) on arbitrary bytes. Bad input
// must end in accelcal::Error, never in a crash, a hang or undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "accelcal/core/error.hpp"
#include "accelcal/io/tumble_data.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)accelcal::io::read_tumble_csv(in, "fuzz.csv");
  } catch (const accelcal::Error&) {
  }
  return 0;
}
