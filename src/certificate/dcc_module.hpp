// The Digital Calibration Certificate's writer and reader, the back end
// accelcal::certificate_dcc (decision 0027): libxml2 brings ICU and liblzma, which a program
// that never writes or reads a DCC need not load.
#pragma once

#include <string>
#include <string_view>

#include "accelcal/certificate/content_json.hpp"
#include "accelcal/certificate/dcc.hpp"

namespace accelcal::certificate::detail {

/// What the back end hands the certificate module.
struct DccModule {
  std::string (*write)(const Json& document, const std::string& html);
  Dcc (*read)(std::string_view xml, const std::string& file, const std::string& language);
};

}  // namespace accelcal::certificate::detail

/// The back end's one entry point: weak, null in a program without the back end.
extern "C" [[gnu::weak]] const accelcal::certificate::detail::DccModule*
accelcal_certificate_dcc_module();
