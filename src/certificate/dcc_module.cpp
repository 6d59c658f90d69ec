// The entry point of the DCC module (dcc_module.hpp): the only symbol it exports.
#include "dcc_module.hpp"

#include "dcc_parts.hpp"

extern "C" __attribute__((visibility("default"))) const accelcal::certificate::detail::DccModule*
accelcal_certificate_dcc_module() {
  static const accelcal::certificate::detail::DccModule m{ACCELCAL_VERSION,
                                                          &accelcal::certificate::dcc_detail::write,
                                                          &accelcal::certificate::dcc_detail::read};
  return &m;
}
