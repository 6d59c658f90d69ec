// libFuzzer target: a Digital Calibration Certificate from another lab (untrusted XML), read
// and validated against the DCC schema, and verified as a certificate file.
#include <cstddef>
#include <cstdint>
#include <string>

#include "accelcal/certificate/dcc.hpp"
#include "accelcal/certificate/dcc_json.hpp"
#include "accelcal/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)accelcal::certificate::dcc_json(accelcal::certificate::read_dcc(text, "fuzz.xml"));
  } catch (const accelcal::Error&) {
  }
  (void)accelcal::certificate::verify_dcc(text);
  return 0;
}
