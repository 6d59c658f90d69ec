// A DCC read, as text for a terminal: what `accelcal dcc read` prints (its JSON:
// accelcal/certificate/dcc_json.hpp).
#pragma once

#include <ostream>

#include "accelcal/certificate/dcc.hpp"

namespace accelcal::certificate {

/// Its identification (number, schema, laboratory, customer, items, dates, what it replaces,
/// the software), then every result with its value, unit, U, k and p.
void print_dcc(std::ostream& out, const Dcc& dcc);

}  // namespace accelcal::certificate
