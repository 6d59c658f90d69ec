// The entry point of the DCC back end (dcc_module.hpp).
#include "dcc_module.hpp"

#include "dcc_parts.hpp"

extern "C" const accelcal::certificate::detail::DccModule* accelcal_certificate_dcc_module() {
  static const accelcal::certificate::detail::DccModule m{&accelcal::certificate::dcc_detail::write,
                                                          &accelcal::certificate::dcc_detail::read};
  return &m;
}
