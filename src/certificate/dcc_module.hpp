// The Digital Calibration Certificate's writer and reader as a module of their own,
// libaccelcal_certificate_dcc.so, loaded the first time a DCC is written or read (decision
// 0020): libxml2 brings ICU and liblzma, whose loading cost every run of the program 2 ms of
// start-up, DCC or not. Its undefined symbols (the labels, Base64, the units, accelcal::Error)
// are the program's, which exports them.
#pragma once

#include <string>
#include <string_view>

#include "accelcal/certificate/content_json.hpp"
#include "accelcal/certificate/dcc.hpp"

namespace accelcal::certificate::detail {

/// What the module hands the program; `version` is the project version it was built with.
struct DccModule {
  const char* version;
  std::string (*write)(const Json& document, const std::string& html);
  Dcc (*read)(std::string_view xml, const std::string& file, const std::string& language);
};

}  // namespace accelcal::certificate::detail

/// The module's one entry point, found by name with dlsym.
extern "C" const accelcal::certificate::detail::DccModule* accelcal_certificate_dcc_module();
